#!/usr/bin/env bash
# beamrider reproduce --quick: every study's figure and the report, with the memo's numbers
set -u
br=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
check() { if eval "$1"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $2"; fi; }
"$br" reproduce --quick --out "$work/r" > "$work/out.txt" 2>&1
check '[ $? -eq 0 ]' "reproduce --quick exits 0"
r="$work/r/report.md"
check "[ -s '$r' ]" "report.md written"
# every figure the report shows exists
missing=0
for png in $(grep -o '([^)]*\.png)' "$r" | tr -d '()'); do [ -s "$work/r/$png" ] || { echo "missing $png"; missing=1; }; done
check '[ $missing -eq 0 ]' "every figure of the report exists"
check "[ \$(grep -c '\.png)' '$r') -ge 18 ]" "18 figures: shapes, 11 sweeps, 2 boundary overlays, 4 simulations"
for section in "Reflector shapes" "Linear stability" "Domain of stability" "Time simulations" "Convergence"; do
  check "grep -q '$section' '$r'" "section: $section"
done
check "grep -q 'the memo reports: 0.211 to 0.227 m and 0.283 to 0.285 m' '$r'" "the memo's span ranges beside ours"
check "grep -q '| memo grid N = 25 (1961) | 309.64 | 1.1646 | 3.1848 | 6.4548 |' '$r' || grep -q '| memo grid N = 25 (1961) | 309.64 | 1.1646 | 3.1848 | 6.4547 |' '$r'" "convergence table: the memo grid's 34 cm eigenvalues"
check "grep -q 'Alone: .beamrider ' '$r'" "figures name the command that makes them"
check "grep -q 'took' '$r'" "the run reports its time"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
