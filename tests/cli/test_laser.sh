#!/usr/bin/env bash
# The built-in light sail (laser-gaussian) through simulate, linearize and domain: free flight
# is reported with its acceleration, the cone rides the Gaussian beam (bounded, neutrally
# stable), and a map along x shows the basin's edge inside the free-flight bounds. The example
# directory holds the same case.
set -u
br=$1
examples=$2
. "$(dirname "$0")/../check.sh"

"$br" simulate --case laser-gaussian --no-plot --out "$work/sim" > "$work/sim.txt" 2>&1
check '[ $? -eq 0 ]' "simulate --case laser-gaussian runs"
check "grep -q 'free flight: a0 = 1.2579' '$work/sim.txt'" "a0 = 2 P cos^2(alpha) (1 - e^-2) / (c m) = 1.2579 m/s^2 is reported"
check "grep -q 'bounded for the whole 100 s' '$work/sim.txt'" "started 2 cm, 1 cm off the axis it rides the beam for 100 s"
# the lateral motion stays within its start's reach: x and y of the reflector CM within 2.5 cm
check "awk -F, 'NR > 1 && (\$2 > 0.025 || \$2 < -0.025 || \$3 > 0.025 || \$3 < -0.025) { bad = 1 } END { exit bad }' '$work/sim/simulation.csv'" "no lateral growth: |x|, |y| < 2.5 cm over 100 s (no damping, no forcing)"

"$br" linearize --case laser-gaussian --out "$work/lin" > "$work/lin.txt" 2>&1
check '[ $? -eq 0 ]' "linearize --case laser-gaussian runs"
check "grep -q '^verdict: neutrally stable' '$work/lin.txt'" "the cone is neutrally stable on a Gaussian beam of w = a"

# along x at rest: bounded near the axis; the basin's edge lies between 0.1 and 0.14 m
"$br" domain --case laser-gaussian --fast --axis x0=0:0.3:0.02 --axis y0=0:0:1 --quiet --no-plot \
  --threads 2 --out "$work/dom" > "$work/dom.txt" 2>&1
check '[ $? -eq 0 ]' "domain --case laser-gaussian --fast runs"
check "awk -F, 'NR > 1 && \$1 <= 0.1 && \$3 != 1 { bad = 1 } END { exit bad }' '$work/dom/domain.csv'" "every start up to 0.1 m off the axis stays bounded"
check "awk -F, 'NR > 1 && \$1 >= 0.14 && \$3 == 1 { bad = 1 } END { exit bad }' '$work/dom/domain.csv'" "no start from 0.14 m out stays bounded (the cone falls over)"

# the example directory is the built-in case written by init
"$br" init "$work/ex" --case laser-gaussian > /dev/null 2>&1
for f in param_inputs param_sim param_ic; do
  check "cmp -s '$work/ex/$f' '$examples/laser-gaussian/$f'" "examples/laser-gaussian/$f is what init writes"
done

check_summary
