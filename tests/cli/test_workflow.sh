#!/usr/bin/env bash
# A researcher's first day on the command line: the console leads with the result (quiet keeps
# the outcome), one help index, units on numbers, names on outputs, what a mast-less vehicle has.
set -u
br=$1
examples="$(cd "$(dirname "$0")/../../examples" && pwd)"
. "$(dirname "$0")/../check.sh"
cd "$work"

# quiet means no echo and no progress, not no answer; the echo of every input is --verbose's
"$br" simulate --quiet --no-plot --set final_time=2 --out q > out.txt 2> err.txt
check '[ $? -eq 0 ] && grep -q "^simulate: bounded for the whole 2 s" out.txt' "-q still prints the outcome of a successful run"
check '! grep -q "areal_density" out.txt && ! grep -q "vehicle mass" out.txt' "-q prints no echo of inputs"
"$br" simulate --no-plot --set final_time=2 --out d > out.txt 2> err.txt
check '[ $(wc -l < out.txt) -le 8 ] && grep -q "vehicle mass" out.txt && grep -q "^simulate: bounded" out.txt' "by default a few lines: the case, the vehicle, the outcome"
check '! grep -q "areal_density" out.txt' "by default no echo of every input"
check 'grep -q "\"areal_density\": " d/run.json' "run.json records every input"
"$br" simulate --verbose --no-plot --set final_time=2 --out v > out.txt 2> err.txt
check 'grep -q "areal_density" out.txt && grep -q "hinge axis 1" out.txt' "--verbose echoes every input and the joints"

# units: a suffix where a unit is natural, echoed in the unit given; the error names the unit
"$br" simulate --no-plot --verbose --case laser-gaussian --set power=2000kW --set final_time=1 --out u > out.txt 2> err.txt
check '[ $? -eq 0 ] && grep -q "transmitted (fixed) power 2000 kW" out.txt && grep -q "(given as 2000 kW)" out.txt' "power=2000kW runs and echoes in kW"
"$br" info --set power=20gigawatt > out.txt 2> err.txt
check '[ $? -eq 2 ] && grep -q "not a number of MW (or one with a unit: W, kW, MW, GW, TW)" err.txt' "a power that is no number names MW and the units taken"
"$br" info --set spin=120Hz > out.txt 2> err.txt
check '[ $? -eq 0 ]' "spin=120Hz is taken"

# the spin cap's message says how the thresholds scale
"$br" simulate --no-plot --set spin=1.2e6 > out.txt 2> err.txt
check '[ $? -eq 2 ] && grep -q "scale exactly as sqrt(a0)" err.txt' "a spin past the cap: the error says the thresholds scale as sqrt(a0)"

# one help index: every topic it lists answers, optics among them
"$br" help > index.txt
for topic in params beams shapes optics cases units; do
  check "grep -q '^  $topic ' index.txt" "the help index lists $topic"
  "$br" help $topic > out.txt 2> err.txt
  check "[ \$? -eq 0 ] && [ -s out.txt ]" "beamrider help $topic answers"
done
check 'grep -q "reflectivity" <("$br" help optics)' "help optics lists the optics parameters"
"$br" help optix > out.txt 2> err.txt
check '[ $? -eq 2 ] && grep -q "did you mean .optics." err.txt' "a misspelt topic is pointed to its neighbour"

# mode shapes: eigenvectors.csv, modes.txt, eig_data.m's V_tangent, a description per mode
"$br" linearize --case p-star --out lin > out.txt 2> err.txt
check '[ $? -eq 0 ] && grep -q "^mode shapes, tangent form" out.txt' "linearize prints the mode shapes"
check 'grep -q "hopping          z 1 at 0 deg; along the beam 100%" out.txt' "the hopping mode moves z alone"
check '[ "$(head -1 lin/eigenvectors.csv)" = "mode,kind,eig_re,eig_im,coordinate,unit,amplitude,phase_deg,re,im" ] && [ $(wc -l < lin/eigenvectors.csv) -eq 145 ]' "eigenvectors.csv: 12 modes x 12 coordinates"
check '[ $(wc -l < lin/modes.txt) -eq 12 ] && grep -q "pendulum-yo-yo.*tilt" lin/modes.txt' "modes.txt: a line per mode"
check 'grep -q "^V_tangent = \[" lin/eig_data.m && grep -q "^coords_tangent = {.x., .y., .z., .theta_x." lin/eig_data.m' "eig_data.m holds the eigenvectors and their coordinates"
# a sail without a mast has no pendulum
"$br" linearize --case p-star --set mast=none --out lin0 > out.txt 2> err.txt
check '[ $? -eq 0 ] && ! grep -q "pendulum" out.txt && grep -q " lateral " out.txt' "a mast-less sail's modes are lateral or tilt, not pendulum-yo-yo"

# a jittered run: the axis per row, the offset from it, RMS and largest in the summary and run.json
jit="--case laser-gaussian --set jitter=ou --set jitter_rms=0.02 --set jitter_time=1 --set final_time=30"
"$br" simulate $jit --no-plot --out j1 > out.txt 2> err.txt
check 'grep -q "^simulate: offset from the beam axis (as the jitter moves it) RMS .* cm, largest .* cm; tilt RMS .* deg, largest .* deg" out.txt' "the summary gives the RMS and largest offset and tilt"
check 'grep -q "\"results\": {\"t_end_s\": .*, \"offset_rms_m\": .*, \"offset_max_m\": .*, \"tilt_rms_deg\": .*, \"tilt_max_deg\": " j1/run.json' "run.json records them"
check 'head -1 j1/simulation.csv | grep -q ",beam_x_m,beam_y_m,offset_m,temperature_K$"' "simulation.csv records the beam axis per row"
# the Monte Carlo: every seed's outcome, the distribution, the same for any number of threads
"$br" simulate $jit --seeds 8 --threads 2 --out mc2 > out.txt 2> err.txt
check '[ $? -eq 0 ] && grep -q "^simulate: [0-9]* of 8 runs bounded" out.txt && grep -q "largest offset from the beam axis over the runs: least .*, median .*, 90% below .*, most" out.txt' "--seeds 8 prints the outcomes and the peak offset's distribution"
check '[ $(wc -l < mc2/seeds.csv) -eq 9 ] && grep -q "\"runs\": 8" mc2/run.json && grep -q "\"offset_max_m\": {\"min\"" mc2/run.json' "seeds.csv and run.json hold the runs"
"$br" simulate $jit --seeds 8 --threads 1 --out mc1 > /dev/null 2>&1
check 'cmp -s mc1/seeds.csv mc2/seeds.csv' "one thread or two: the same runs"
max1=$(awk -F, 'NR == 2 { print $6 }' mc1/seeds.csv)
check '[ -n "$max1" ] && grep -q "\"offset_max_m\": $max1," j1/run.json' "seed 1 of the Monte Carlo is the case's own run"
"$br" simulate --case laser-gaussian --seeds 4 --out mcx > out.txt 2> err.txt
check '[ $? -eq 2 ] && grep -q "jitter: a Monte Carlo over seeds needs a seeded jitter" err.txt' "--seeds without a seeded jitter is refused naming jitter"

# names: a custom design is not "fig18"; --name (or a name in the case files) titles everything
mkdir -p nm && cd nm
"$br" simulate --set span=0.3 --set height=0.08 --set final_time=2 > out.txt 2> err.txt
check 'grep -q "^beamrider simulate: built-in case fig18 with span=0.3, height=0.08, final_time=2$" out.txt' "without --name the console says what was changed from the case"
check '[ -s beamrider-out/simulate-fig18-span=0.3-height=0.08/simulation.png ]' "and the default folder is the design's, not simulate-fig18"
check "grep -q \"title 'fig18 with span=0.3, height=0.08, final_time=2: \" beamrider-out/simulate-fig18-span=0.3-height=0.08/simulation.gp" "the figure's title says it too"
"$br" simulate --name "Light sail A" --set span=0.3 --set final_time=2 --animate > out.txt 2> err.txt
d="beamrider-out/simulate-Light_sail_A"
check 'grep -q "^beamrider simulate: Light sail A (built-in case fig18)$" out.txt && [ -s "$d/simulation.png" ]' "--name titles the console and names the folder"
check "grep -q \"title 'Light sail A: \" '$d/simulation.gp' && grep -q 'Light sail A' '$d/animation.html' && grep -q '\"name\": \"Light sail A\"' '$d/run.json'" "--name titles the figure, the page and run.json"
"$br" init cs --name "Sail B" > /dev/null 2>&1
check 'grep -q "^  name = Sail B$" cs/param_inputs' "init --name writes the name into the case files"
"$br" linearize cs --out l > out.txt 2> err.txt
check 'grep -q "^beamrider linearize: Sail B$" out.txt' "a case files' name titles the outputs"
cd ..

# a mast-less vehicle is shown as it is: no tube, ball, hinges or slider, no thicker mast
"$br" info --set mast=none > out.txt 2> err.txt
check '[ $? -eq 0 ] && ! grep -q "^tube A\|^ball\|^tube B\|hinge axis\|slider:" out.txt && grep -q "no mast (mast=none)" out.txt' "info of a mast-less vehicle lists what it has"
"$br" info > out.txt 2> err.txt
check 'grep -q "^tube A" out.txt && grep -q "hinge axis 1" out.txt' "and of the memo's vehicle its tube and hinges"
"$br" simulate --set mast=none --set final_time=1 --no-plot --animate --out an0 > out.txt 2> err.txt
check '[ -s an0/animation.html ] && ! grep -q "drawn thicker" an0/animation.html' "the page of a mast-less run draws no mast thicker"
"$br" simulate --set final_time=1 --no-plot --animate --out an1 > out.txt 2> err.txt
check 'grep -q "the mast tube (radius 0.5 mm) drawn thicker" an1/animation.html' "the memo's vehicle's page says its thin mast is drawn thicker"

# the repository's examples stay as they are: run as their README says, or from their folder,
# they write into a fresh output folder; a copy under another name is the user's own case
mkdir -p ex && cp -r "$examples/fig18" ex/fig18 && cp -r "$examples/fig18" ex/mycase
before=$(ls -A ex/fig18 | tr '\n' ' ')
"$br" simulate ex/fig18 --set final_time=1 --no-plot > out.txt 2> err.txt
check '[ $? -eq 0 ] && [ "$(ls -A ex/fig18 | tr "\n" " ")" = "$before" ] && [ -s beamrider-out/simulate-fig18/pos_data ]' "simulate examples/fig18 leaves the example as it was and writes beamrider-out/simulate-fig18"
(cd ex/fig18 && "$br" linearize . > ../../out.txt 2> ../../err.txt)
check '[ -s ex/fig18/beamrider-out/linearize-fig18/eig_data.m ] && [ ! -e ex/fig18/eig_data.m ]' "run from its folder, an example writes into a fresh folder there"
check 'grep -q "^beamrider linearize: \(case \)\?fig18\$" out.txt' "run as '.', a case is titled by its folder's name"
"$br" simulate ex/mycase --set final_time=1 --no-plot > out.txt 2> err.txt
check '[ -s ex/mycase/pos_data ]' "a copy under another name is a case directory as any: its results beside its files"
check '! ls "$examples"/*/run.json > /dev/null 2>&1' "the repository's examples hold no results"

check_summary
