#!/usr/bin/env bash
# The stability map over the speed beta and the beam's width (docs/relativity.md): the
# Popova-stable cap on its mast rides a Gaussian up to a width between 1.16 and 1.17 m at every
# speed, since for a perfect mirror the co-moving problem is the problem at rest with the
# power times (1 - beta)/(1 + beta): the edge does not move and the growth rates beyond it scale
# as the square root of that factor. Relativity brings damping below the edge, and it is not
# the same for every mode.
set -u
br=$1
. "$(dirname "$0")/../check.sh"
cd "$work" || exit 1

cap=(--set shape=sphere --set curvature_radius=2 --set half_span_x=1 --set half_span_y=1
     --set beam=gaussian --set beam_waist=0.5 --set frame=free --set power=1e4
     --set mast_length=4 --set areal_density=0.1 --set ball_density=955 --set tube_density=100
     --set relativity=1 --quiet)
"$br" sweep "${cap[@]}" --param beta --from 0 --to 0.2 --step 0.2 \
  --param beam_waist --from 1.16 --to 1.17 --step 0.01 --no-plot --out edge > /dev/null 2>&1
verdict() { awk -F, -v b="$1" -v w="$2" 'NR > 1 && $1 == b && $2 == w { print $5 }' edge/sweep.csv; }
for b in 0 0.2; do
  check "[ \"$(verdict $b 1.16)\" = 'neutrally stable' ] && [ \"$(verdict $b 1.17)\" = unstable ]" \
    "at beta = $b the cap rides a beam 1.16 m wide, not 1.17 m: the edge does not move with beta"
done

"$br" sweep "${cap[@]}" --param beta --from 0 --to 0.2 --step 0.2 --param beam_waist --from 1.5 \
  --to 1.5 --step 0.1 --no-plot --out wide > /dev/null 2>&1
ratio=$(awk -F, 'NR > 1 { g[$1] = $6 } END { printf "%.9f", g[0.2] / g[0] }' wide/sweep.csv)
# (max_growth is written to 7 digits: 1e-6 of the ratio)
check "awk -v r=$ratio 'BEGIN { e = r - sqrt(2 / 3); exit !(e < 2e-6 && e > -2e-6) }'" \
  "beyond the edge the growth at 0.2c is sqrt((1 - beta)/(1 + beta)) = 0.8164966 of the growth at rest (got $ratio)"

# below the edge: without relativity the pendulum pairs are undamped to what the central
# differences resolve (about 1e-10 of the 87 rad/s frequency: 1e-8 1/s; 2.8e-14 measured with
# AVX-512, 6.6e-10 with SSE2); with it one pair grows and the other decays, each at about 1e-5
# 1/s (1e-7 of its frequency)
"$br" linearize "${cap[@]}" --set beam_waist=1.16 --out lin > lin.txt 2>&1
"$br" linearize "${cap[@]}" --set beam_waist=1.16 --set relativity=0 --out lin0 > lin0.txt 2>&1
# (eigenvalues.csv: form, index, re, im, |lambda|, frequency in rad/s, ...)
mode() { awk -F, -v lo=$2 -v hi=$3 '$1 == "tangent" && $6 > lo && $6 < hi { print $3; exit }' "$1"; }
grow=$(mode lin/eigenvalues.csv 80 90)
decay=$(mode lin/eigenvalues.csv 90 100)
rest=$(awk -F, '$1 == "tangent" && $6 > 80 { a = $3 < 0 ? -$3 : $3; if (a > m) m = a } END { print m + 0 }' lin0/eigenvalues.csv)
check "awk -v g='$grow' -v d='$decay' -v r='$rest' 'BEGIN { exit !(g > 5e-6 && g < 2e-5 && d < -1e-5 && d > -4e-5 && r < 1e-8) }'" \
  "at 1.16 m the 87 rad/s pair grows ($grow 1/s), the 95 rad/s pair decays ($decay 1/s); without relativity both $rest"
check_summary
