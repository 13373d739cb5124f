#!/usr/bin/env bash
# The acceleration run from the command line: a sail to a speed, relativistically and
# classically, with the law the rows must follow whatever a0 is (from rest, t / tau =
# (u^3 + 3u - 4) / (3 (u^2 - 1)), u = sqrt((1 + beta)/(1 - beta))); a temperature limit ends
# the run overheated (status 3, rows kept); bad ends are refused with status 2, nothing written.
# The laser going off (the sail coasting after, a speed out of reach when it was the only end)
# and the power ramp, against the 1-D calculator (--axial) and the classical closed form; the
# 1-D sweep (--axial --sweep), whose rows are the single --axial runs, and its bad ranges.
set -u
br=$1
. "$(dirname "$0")/../check.sh"
cd "$work" || exit 1

run=(--case laser-gaussian --set power=100GW --set x0=0 --set y0=0 --quiet)

"$br" accelerate "${run[@]}" --to-beta 0.005 --out rel > rel.txt 2>&1
rc=$?
check "[ $rc -eq 0 ] && [ -s rel/flight.csv ] && [ -s rel/flight.png ] && [ -s rel/run.json ]" \
  "to 0.005c: status 0 ($rc), flight.csv, flight.png, run.json"
check "awk -F, 'NF != 15 { exit 1 }' rel/flight.csv" "flight.csv: 15 columns in every row"
check "grep -q 'end reached: beta' rel.txt && grep -q 'stayed on the beam' rel.txt" \
  "the summary: the end reached, on the beam"
# the last row at the end asked (the step's end found by bisection, 1e-12), and the law
# between lab and proper time (1e-8: the integrator's tolerance 1e-10 per step over the run)
check "awk -F, 'END { b = \$3; u = sqrt((1 + b) / (1 - b)); want = (u^3 + 3*u - 4) / (3 * (u^2 - 1));
  got = \$1 / \$2; exit !(b > 0.005 * (1 - 1e-12) && b < 0.005 * (1 + 1e-12) &&
  got / want - 1 < 1e-8 && want / got - 1 < 1e-8) }' rel/flight.csv" \
  "last row: beta = 0.005, t / tau = (u^3 + 3u - 4) / (3 (u^2 - 1))"
check "grep -q '\"outcome\": \"end reached\"' rel/run.json && grep -q '\"relativity\": 1' rel/run.json" \
  "run.json: the outcome, relativistic"

# the 1-D run (--axial) of the same sail held on the axis: in a collimated beam the same flight
# (1e-8: each run's integrator tolerance over its steps)
"$br" accelerate "${run[@]}" --axial --to-beta 0.005 --no-plot --out ax > ax.txt 2>&1
rc=$?
check "[ $rc -eq 0 ] && awk -F, 'NR == FNR { t = \$1; next } END { exit !(\$1 / t - 1 < 1e-8 && t / \$1 - 1 < 1e-8) }' rel/flight.csv ax/flight.csv" \
  "--axial: status 0 ($rc), the same time to 0.005c as the 3-D run"
"$br" accelerate "${run[@]}" --axial --array-size 1e4 --wavelength 1.064e-6 --to-distance 1e10 \
  --no-plot --out cap > cap.txt 2>&1
check "[ \$? -eq 0 ] && grep -q 'at L0 = ' cap.txt" "--axial --array-size: the capture model, L0 passed"

"$br" accelerate "${run[@]}" --set relativity=0 --to-beta 0.005 --no-plot --out cl > cl.txt 2>&1
rc=$?
check "[ $rc -eq 0 ] && [ ! -e cl/flight.png ] && grep -q classical cl.txt" \
  "classical: status 0 ($rc), no figure with --no-plot"
check "awk -F, 'NR > 1 && (\$4 != 1 || \$1 != \$2) { exit 1 }' cl/flight.csv" \
  "classical: gamma 1 and tau = t in every row"

"$br" accelerate "${run[@]}" --set reflectivity=0.99 --set emissivity_front=0.1 \
  --set emissivity_back=0.1 --set max_temperature=300 --to-beta 0.005 --out hot > hot.txt 2>&1
rc=$?
check "[ $rc -eq 3 ] && grep -q 'overheated' hot.txt && [ -s hot/flight.csv ]" \
  "max_temperature 300 K: status 3 ($rc), overheated, the rows written"
check "awk -F, 'NR == 2 { exit !(\$11 > 300) }' hot/flight.csv" \
  "the first row is hotter than the limit"

# the hottest element in simulation.csv's last column: at the start the same as the acceleration
# run's (the same sail, state and light; relativity at rest changes nothing), 1e-9 (flight.csv
# prints 10 digits)
"$br" simulate "${run[@]}" --set frame=free --set reflectivity=0.99 \
  --set emissivity_front=0.1 --set emissivity_back=0.1 --set final_time=0.01 --no-plot \
  --out sim > /dev/null 2>&1
check "awk -F, 'NR == FNR { if (FNR == 2) t = \$11; next } FNR == 2 { exit !(t > 1000 && \$38 / t - 1 < 1e-9 && t / \$38 - 1 < 1e-9) }' hot/flight.csv sim/simulation.csv" \
  "simulation.csv's temperature_K at the start = the acceleration run's"
check "head -1 sim/simulation.csv | grep -q ',temperature_K$'" "simulation.csv: temperature_K, the last column"

# a beam that spreads (the capture model, L0 near 900 m): 0.5c is out of reach, and the run says
# so instead of coasting for ever: status 3, the last speed below the end, short of the speed the
# whole push would give (v^2 = 4 a0 L0 from rest within L0)
"$br" accelerate --case laser-gaussian --set beam=capture --set array_diameter=0.01 \
  --set wavelength=1um --set x0=0 --set y0=0 --set power=100GW --set distance=1 --to-beta 0.5 \
  --no-plot --out reach > reach.txt 2>&1
rc=$?
check "[ $rc -eq 3 ] && grep -q 'speed out of reach' reach.txt" \
  "an end out of reach: status 3 ($rc), 'speed out of reach'"
check "awk -F, 'END { exit !(\$3 > 0 && \$3 < 0.5) }' reach/flight.csv" \
  "out of reach: the last row's speed below the end"

for bad in "--to-beta 1.5" "--to-beta abc" "--to-distance -3" "--every 0"; do
  rm -rf bad
  "$br" accelerate "${run[@]}" $bad --out bad > bad.txt 2>&1
  rc=$?
  check "[ $rc -eq 2 ] && [ ! -e bad ]" "accelerate $bad: status 2 ($rc), nothing written"
done
check "grep -q -- '--to-beta' <(\"$br\" accelerate \"\${run[@]}\" --to-beta 1.5 --out bad 2>&1)" \
  "--to-beta 1.5: the error names the option"

# the laser off at a speed, on to a lab time: the summary says where, the rows after it keep
# that speed exactly (nothing pushes: the rapidity's derivative is 0) with no thrust, and the
# distance grows as beta c dt (1e-9: flight.csv prints 12 digits)
"$br" accelerate "${run[@]}" --laser-off-at-beta 2e-5 --to-time 0.2 --no-plot --out off > off.txt 2>&1
rc=$?
check "[ $rc -eq 0 ] && grep -q 'laser off after' off.txt && grep -q '\"laser_off\": 1' off/run.json" \
  "--laser-off-at-beta: status 0 ($rc), the laser off said"
check "awk -F, 'NR > 1 && \$6 == 0 { if (!n++) { t0 = \$1; x0 = \$5; b = \$3 } else if (\$3 != b || (\$5 - x0 - b * 299792458 * (\$1 - t0)) / \$5 > 1e-9 || (\$5 - x0 - b * 299792458 * (\$1 - t0)) / \$5 < -1e-9) bad = 1 }
  END { exit !(n > 100 && !bad && b > 2e-5 * (1 - 1e-12) && b < 2e-5 * (1 + 1e-12)) }' off/flight.csv" \
  "after the laser is off: no thrust, beta 2e-5 constant, distance + beta c dt"
# the only end a speed above the laser's last: out of reach at once, status 3
"$br" accelerate "${run[@]}" --laser-off-at-time 0.05 --to-beta 0.005 --no-plot --out short > short.txt 2>&1
rc=$?
check "[ $rc -eq 3 ] && grep -q 'speed out of reach' short.txt && awk -F, 'END { exit !(\$1 > 0.05 * (1 - 1e-12) && \$1 < 0.05 * (1 + 1e-12)) }' short/flight.csv" \
  "off at 0.05 s below the only end, 0.005c: status 3 ($rc), out of reach, the last row at 0.05 s"
# --axial with the same laser: the 1-D calculator's time, distance and speed at the end as the
# 3-D run's (1e-9: both runs' tolerances; measured near 1e-12)
"$br" accelerate "${run[@]}" --axial --laser-off-at-beta 2e-5 --to-time 0.2 --no-plot --out offax > offax.txt 2>&1
rc=$?
check "[ $rc -eq 0 ] && grep -q 'laser off after' offax.txt && awk -F, 'NR == FNR { x = \$5; b = \$3; next } END { exit !((\$5 / x - 1)^2 < 1e-18 && (\$3 / b - 1)^2 < 1e-18) }' off/flight.csv offax/flight.csv" \
  "--axial with the laser off at 2e-5c: the 3-D run's distance and speed at 0.2 s"
# a ramp of 0.1 s: classically v(T) = a0 T / 2 and on at a0 after, so that to 0.2 s the speed is
# a0 (0.2 - 0.05) / c: the last row's, as the 1-D calculator's (1e-9)
"$br" accelerate "${run[@]}" --ramp 0.1 --to-time 0.2 --no-plot --out ramp > ramp.txt 2>&1
rc=$?
"$br" accelerate "${run[@]}" --axial --ramp 0.1 --to-time 0.2 --no-plot --out rampax > /dev/null 2>&1
check "[ $rc -eq 0 ] && awk -F, 'NR == FNR { b = \$3; next } END { exit !((\$3 / b - 1)^2 < 1e-18) }' ramp/flight.csv rampax/flight.csv" \
  "--ramp 0.1: the 3-D run's speed at 0.2 s as the 1-D calculator's"
# classically the closed form: v = a0 (t - T/2) past the ramp (1e-6: a0 printed to six digits)
"$br" accelerate "${run[@]}" --set relativity=0 --ramp 0.1 --to-time 0.2 --no-plot --out rampcl > rampcl.txt 2>&1
a0=$(grep -o 'a0 = [0-9.e+]*' rampcl.txt | head -1 | cut -d' ' -f3)
check "awk -F, -v a0=$a0 'END { w = a0 * 0.15 / 299792458; exit !((\$3 / w - 1)^2 < 1e-12) }' rampcl/flight.csv" \
  "--ramp 0.1, classically: beta at 0.2 s = a0 (0.2 - 0.1/2) / c"

# the 1-D sweep: a row per design, each equal to the single --axial run at that value (the same
# calculation: to its 12 printed digits)
"$br" accelerate "${run[@]}" --axial --array-size 1e4 --wavelength 1.064e-6 --payload 1e-3 \
  --sweep power=50GW:150GW:50GW --to-distance 1e10 --out sw > sw.txt 2>&1
rc=$?
check "[ $rc -eq 0 ] && [ -s sw/mission_sweep.csv ] && [ -s sw/mission_sweep.png ] && [ \$(wc -l < sw/mission_sweep.csv) -eq 4 ] && grep -q '\"designs\": 3' sw/run.json" \
  "--sweep power: status 0 ($rc), mission_sweep.csv with 3 designs, mission_sweep.png, run.json"
for pw in 50 100 150; do
  "$br" accelerate "${run[@]}" --set power=${pw}GW --axial --array-size 1e4 --wavelength 1.064e-6 \
    --payload 1e-3 --to-distance 1e10 --no-plot --out one$pw > /dev/null 2>&1
  check "awk -F, -v p=${pw}000 'NR == FNR { if (\$1 == p) { t = \$8; b = \$11; b0 = \$13 } next }
    END { exit !(t > 0 && \$1 == t && \$3 == b) }' sw/mission_sweep.csv one$pw/flight.csv" \
    "--sweep power: the ${pw} GW row is the single --axial run (time and speed at 1e10 m)"
done
"$br" accelerate "${run[@]}" --axial --sweep payload=0:2e-3:1e-3 --laser-off-at-time 20 \
  --to-beta 0.5 --no-plot --out swp > swp.txt 2>&1
rc=$?
check "[ $rc -eq 0 ] && [ ! -e swp/mission_sweep.png ] && awk -F, 'NR > 1 && \$16 != \"short\" { exit 1 } NR > 1 && !(\$14 == 20) { exit 1 }' swp/mission_sweep.csv" \
  "--sweep payload with the laser off at 20 s below 0.5c: every design short, off at 20 s"
"$br" accelerate "${run[@]}" --axial --payload 2e-3 --laser-off-at-time 20 --to-beta 0.5 \
  --no-plot --out onep > /dev/null 2>&1
check "awk -F, 'NR == FNR { if (FNR == 4) b = \$11; next } END { exit !(\$3 == b) }' swp/mission_sweep.csv onep/flight.csv" \
  "--sweep payload: the 2 g row's final speed is the single run's"
for bad in "--sweep mass=1:2:1" "--sweep power=1:2" "--sweep power=2:1:1" "--sweep power=1:2:0" \
           "--sweep payload=a:b:c"; do
  rm -rf bad
  "$br" accelerate "${run[@]}" --axial $bad --out bad > bad.txt 2>&1
  rc=$?
  check "[ $rc -eq 2 ] && [ ! -e bad ] && grep -q -- '--sweep' bad.txt" \
    "accelerate --axial $bad: status 2 ($rc), nothing written, --sweep named"
done
rm -rf bad
"$br" accelerate "${run[@]}" --sweep power=1:2:1 --out bad > bad.txt 2>&1
check "[ \$? -eq 2 ] && [ ! -e bad ]" "--sweep without --axial: status 2"
"$br" accelerate "${run[@]}" --axial --laser-off-at-time 1 --laser-off-at-beta 0.1 --out bad > bad.txt 2>&1
check "[ \$? -eq 2 ] && [ ! -e bad ] && grep -q 'not two' bad.txt" \
  "--axial with two limits of the laser: status 2"
"$br" accelerate "${run[@]}" --laser-off-at-beta 1.5 --out bad > bad.txt 2>&1
check "[ \$? -eq 2 ] && grep -q -- '--laser-off-at-beta' bad.txt" "--laser-off-at-beta 1.5: status 2, named"
rm -rf bad
"$br" simulate "${run[@]}" --set frame=free --set laser_off_time=1 --out bad > bad.txt 2>&1
check "[ \$? -eq 2 ] && [ ! -e bad ] && grep -q 'has no effect' bad.txt" \
  "simulate in free flight with laser_off_time: no effect (the acceleration run's), status 2"
"$br" simulate --set power_ramp_time=1 --out bad > bad.txt 2>&1
check "[ \$? -eq 2 ] && [ ! -e bad ] && grep -q 'levitates' bad.txt" \
  "simulate in levitation with power_ramp_time: no effect, status 2"

check_summary
