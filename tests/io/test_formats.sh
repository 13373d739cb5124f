#!/usr/bin/env bash
# every figure as PDF and SVG as well as PNG (--format): each command that draws, each of its
# figures whole in every format asked for; a format that is none is refused
set -u
br=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
. "$(dirname "$0")/../check.sh"
cd "$work"
command -v gnuplot > /dev/null || { echo "formats skipped: no gnuplot"; exit 77; }

# a command line, then its figures: each PNG has its PDF (ending %%EOF) and, when asked, SVG
figures() { # dir what
  local d=$1 n=0
  for png in "$d"/*.png; do
    [ -e "$png" ] || continue
    n=$((n + 1))
    local base=${png%.png}
    check "[ -s '$base.pdf' ] && tail -c 8 '$base.pdf' | grep -q '%%EOF'" "$2: $(basename "$base").pdf is whole"
    check "head -c 5 '$base.pdf' | grep -q '%PDF-'" "$2: $(basename "$base").pdf is a PDF"
    if [ "${3:-}" = svg ]; then
      check "[ -s '$base.svg' ] && tail -c 20 '$base.svg' | grep -q '</svg>'" "$2: $(basename "$base").svg is whole"
    fi
  done
  check "[ $n -gt 0 ]" "$2 draws a figure"
  check "grep -q '\"$(basename "$(ls "$d"/*.pdf | head -1)")\"' '$d/run.json'" "$2: run.json lists the PDFs"
}

"$br" simulate --quiet --set final_time=5 --format pdf,svg,png --out sim > /dev/null 2>&1
figures sim simulate svg
"$br" simulate --quiet --case damped34 --set final_time=320 --format pdf --out long > /dev/null 2>&1
figures long "simulate (300 s and more: simulation_ends too)"
check "[ -s long/simulation_ends.pdf ]" "the long run's ends figure as PDF"
"$br" sweep --case p-star --param span --from 0.20 --to 0.24 --step 0.01 --format pdf --out sw --quiet > /dev/null 2>&1
figures sw sweep
"$br" boundary --case p-star --memo-numerics --set final_time=2 --set boundary_x0=0.05 \
  --set boundary_dx=0.02 --set boundary_dy=0.02 --format pdf --out bnd --quiet > /dev/null 2>&1
figures bnd boundary
"$br" domain --case p-star --axis x0=0:0.04:0.04 --axis y0=0:0.04:0.04 --set final_time=1 --format pdf --out dm --quiet > /dev/null 2>&1
figures dm domain
"$br" spinup --case p-star --set power_index=2.3 --times 1 --settle 1 --floquet 1000 --format pdf --out su --quiet > /dev/null 2>&1
figures su spinup
"$br" optimize --case damped34-released --vary hinge_freq=1e-3:0.1:log --vary hinge_damping=1e-3:1:log \
  --starts 1 --iterations 10 --landscape 3 --check-run 0 --format pdf --out op --quiet > /dev/null 2>&1
figures op optimize

"$br" overlay --out ov --format pdf "n 2.5=bnd" > /dev/null 2>&1
figures ov overlay
"$br" accelerate --case laser-gaussian --set power=100GW --set x0=0 --set y0=0 --to-beta 0.001 \
  --format pdf --out acc --quiet > /dev/null 2>&1
figures acc accelerate
"$br" atlas --case p-star --fast --param power_index=2.4:2.6:0.2 --param height=0.058:0.06:0.002 \
  --set final_time=5 --threads 1 --format pdf --out at --quiet > /dev/null 2>&1
figures at atlas

# the vector figure is sized for a journal page: 7.5 in wide for the Figure-18 layout
if command -v pdfinfo > /dev/null; then
  size=$(pdfinfo sim/simulation.pdf | sed -n 's/^Page size: *\([0-9.]*\) x \([0-9.]*\) pts.*/\1 \2/p')
  check "[ \"$size\" = '540 504' ]" "simulation.pdf is 7.5 x 7 in (540 x 504 pt; got $size)"
  (cd sw && gnuplot -e "format='pdf'; width_in=3.4; outfile='column.pdf'" sweep.gp > /dev/null 2>&1)
  size=$(pdfinfo sw/column.pdf 2> /dev/null | sed -n 's/^Page size: *\([0-9.]*\) x \([0-9.]*\) pts.*/\1 \2/p')
  check "awk -v s='$size' 'BEGIN { split(s, v, \" \"); exit !(v[1] >= 244 && v[1] <= 245 && v[2] >= 169 && v[2] <= 170) }'" "width_in=3.4 draws the sweep a column wide, its aspect kept (244.8 x 169.5 pt; got $size)"
fi
# figures that suit a free-flying sail: the motion relative to the beam's axis and along the
# beam, the flux in the unit of its size, profiles that are not strips
"$br" simulate --quiet --case laser-gaussian --set final_time=5 --set power=20GW --set mast=none --out free > /dev/null 2>&1
gp=free/simulation.gp
check "grep -q \"set title 'reflector CM across the beam axis'\" $gp && grep -q 'co-accelerating frame' $gp" "free flight: the top row is relative to the beam's axis and along it"
check "grep -q 'GW/m^2' $gp && grep -q 'using 1:(\$24\*1e-9)' $gp" "a 20 GW beam's flux in GW/m^2"
aspect=$(sed -n 's/^set xrange \[\(.*\):\(.*\)\]; set yrange \[\(.*\):\(.*\)\]$/\1 \2 \3 \4/p' $gp)
check "awk -v a='$aspect' 'BEGIN { split(a, v, \" \"); exit !((v[4] - v[3]) >= 0.39 * (v[2] - v[1])) }'" "the mast-less profile is at least 2:5 ($aspect)"
check "grep -q \"axes x1y2 .*title 'z - z_0 (right)'\" $gp" "free flight: the drift along the beam on an axis of its own, not over the lateral lines"
check "grep -q 'set xtics nice((T_max - T_min) / 4)' $gp" "time ticks a quarter of the run apart, rounded (not gnuplot's own, which run a 1-ms run's labels together)"
check "[ -s free/simulation.png ]" "and is drawn"

# a format that is none
"$br" simulate --format pdf,eps --out bad > out.txt 2> err.txt
check '[ $? -eq 2 ] && grep -q "format: .eps. is no figure format (png, pdf, svg" err.txt && [ ! -e bad ]' "--format eps is refused before anything runs"
check_summary
