#!/usr/bin/env bash
# A newcomer's path: clone the repository, type the README's first command, get the first plot.
set -u
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
git clone -q "$src" "$work/beamrider" || { echo "0 passed, 1 failed"; exit 1; }
cd "$work/beamrider"
# the first command of the README's first code block, as written
first=$(awk '/^```/ { if (inblock) exit; inblock = 1; next } inblock && NF { sub(/ *#.*/, ""); print; exit }' README.md)
echo "README's first command: $first"
pass=0 fail=0
check() { if eval "$1"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $2"; fi; }
bash -c "$first" > "$work/log" 2>&1
check '[ $? -eq 0 ]' "the first command succeeds"
check '[ -s fig18/simulation.png ] && [ -s fig18/pos_data ] && [ -s fig18/vel_data ] && [ -s fig18/simulation.csv ]' "it leaves the Figure-18 plot and data in fig18/"
second=$(awk '/^```/ { if (inblock) exit; inblock = 1; next } inblock && NF { n++; if (n == 2) { sub(/ *#.*/, ""); print; exit } }' README.md)
check '[ "$second" = "ctest --test-dir build --output-on-failure" ]' "the second command runs the suite through CTest"
[ "$fail" -eq 0 ] || tail -20 "$work/log"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
