#!/usr/bin/env bash
# the animated view in a real browser: headless Chromium loads animation.html from a file URL
# (nothing fetched), the page reports no error, its first and last frames differ, and the
# reflector CM is drawn where the run's rows put it, found in a screenshot against a
# projection computed here from simulation.csv
set -u
br=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")" && pwd)
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIP: chromium is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
. "$here/../check.sh"
cd "$work"
export HOME="$work" # the browser's profile and caches go with the work directory

W=800 H=600
chrome() { # chrome URL ARGS...: headless, software WebGL, no network
  local url=$1
  shift
  timeout 60 "$browser" --headless --no-sandbox --disable-gpu --use-gl=angle --use-angle=swiftshader \
    --enable-unsafe-swiftshader --no-first-run --disable-extensions --disable-background-networking \
    --user-data-dir="$work/profile" --window-size=$W,$H --hide-scrollbars --virtual-time-budget=2000 \
    --enable-logging=stderr --v=0 "$@" "$url"
}

# a 20 s run of the Figure-18 case: 201 rows, every one shown
"$br" simulate --out run --set final_time=20 --no-plot --quiet > /dev/null 2>&1
"$br" animate run --no-movie --quiet > animate.out 2> animate.err
check "[ -s run/animation.html ]" "animate writes animation.html"
check "grep -q '\"command\": \"animate\"' run/run.json && grep -q '\"animation.html\"' run/run.json" "run.json records the animate run and its page"
size=$(stat -c %s run/animation.html)
check "[ $size -lt 3000000 ]" "the page of a short run is under 3 MB ($size bytes)"
check "! grep -Eq '(src|href)=\"(https?:)?//' run/animation.html" "the page loads nothing from the network"
check "grep -q 'REVISION' run/animation.html" "three.js is inlined"

page="file://$work/run/animation.html"
dom=$(chrome "$page?frame=10" --dump-dom 2> console.log)
check "echo \"\$dom\" | grep -q '<title>beamrider animation: ready frame 10 of 201 '" "the page loads and says it is ready at frame 10 of 201"
check "! grep -Eq 'ERROR:CONSOLE|Uncaught' console.log" "no console error ($(grep -E 'ERROR:CONSOLE|Uncaught' console.log | head -1))"

# screenshots at a camera set here: the first frame and the one where the reflector CM is
# drawn farthest from where it started (every row is a frame here)
cam=0.55,-0.85,0.05 look=0.0,0.0,-0.12 fov=40
q="test=1&camera=$cam&look=$look&fov=$fov"
read -r k tk x1 y1 <<< "$(python3 "$here/page_check.py" farthest run/simulation.csv $cam $look $fov $W $H)"
read -r x0 y0 <<< "$(python3 "$here/page_check.py" project run/simulation.csv 0 $cam $look $fov $W $H)"
chrome "$page?$q&frame=0" --screenshot="$work/first.png" > /dev/null 2>&1
chrome "$page?$q&frame=$k" --screenshot="$work/moved.png" > /dev/null 2>&1
chrome "$page?$q&frame=last" --screenshot="$work/last.png" > /dev/null 2>&1
check "[ -s first.png ] && [ -s moved.png ] && [ -s last.png ]" "screenshots at the first, a middle and the last frame"
check "! cmp -s first.png last.png" "the first and the last frame differ"

# the reflector CM's marker (about 12 px across) where the projection of the run's rows puts it
apart=$(python3 -c "import math; print(int(math.hypot($x1 - $x0, $y1 - $y0)))")
check "[ $apart -gt 30 ]" "at frame $k (t = $tk s) the reflector CM is $apart px from where it started on the screen"
d0=$(python3 "$here/page_check.py" near first.png "$x0" "$y0" 3)
d1=$(python3 "$here/page_check.py" near moved.png "$x1" "$y1" 3)
check "[ \"$d0\" != -1.0 ]" "first frame: the marker is within 3 px of ($x0, $y0), where the run's first row projects"
check "[ \"$d1\" != -1.0 ]" "frame $k: the marker is within 3 px of ($x1, $y1), where row $k projects"
stale=$(python3 "$here/page_check.py" near moved.png "$x0" "$y0" 3)
check "[ \"$stale\" = -1.0 ]" "frame $k: no marker where the first row projects"

# decimation: a long run shows at most --frames frames, says so, and still plays to its end
"$br" animate run --no-movie --quiet --frames 50 > /dev/null 2>&1
dom=$(chrome "$page?frame=last" --dump-dom 2> console2.log)
check "echo \"\$dom\" | grep -q '<title>beamrider animation: ready frame 40 of 41 t=20<'" "201 rows at most 50 frames: every 5th, 41 shown, the last at t = 20 s"
check "grep -q 'showing 41 of the run' run/animation.html" "the page says it is decimated"

# a long run: 4560 s with rows every 0.05 s (91 201 rows) stays a page of a few megabytes that
# shows at most 2000 frames, says so, and loads without error
"$br" simulate --case damped34-released --set output_dt=0.05 --out long --no-plot --quiet > /dev/null 2>&1
"$br" animate long --no-movie --quiet > /dev/null 2>&1
size=$(stat -c %s long/animation.html)
check "[ $size -lt 3000000 ]" "the 4560 s run's page is under 3 MB ($size bytes)"
check "grep -q 'showing 1984 of the run.s 91201 rows (every 46th, 2.3 s apart' long/animation.html" "the page says it shows every 46th of the 91201 rows"
dom=$(chrome "file://$work/long/animation.html?frame=last&bench=100" --dump-dom 2> console3.log)
check "echo \"\$dom\" | grep -q '<title>beamrider animation: ready frame 1983 of 1984 t=4560 ms_per_frame='" "it loads and reaches t = 4560 s"
check "! grep -Eq 'ERROR:CONSOLE|Uncaught' console3.log" "no console error on the long run's page"
ms=$(echo "$dom" | grep -o 'ms_per_frame=[0-9.]*' | cut -d= -f2)
check "python3 -c 'import sys; sys.exit(not 0 < float(\"$ms\") < 16)'" "a played frame costs the page $ms ms, within one frame at 60 frames/s (16 ms)"

# the movie for slides, when ffmpeg is there
if command -v ffmpeg > /dev/null; then
  "$br" animate run --quiet --movie-frames 12 > /dev/null 2> movie.err
  check "[ -s run/animation.mp4 ]" "animation.mp4 is written with ffmpeg"
  frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 run/animation.mp4 2>/dev/null)
  check "[ \"$frames\" = 12 ]" "the movie has the 12 frames asked for ($frames)"
  check "! ls -a run | grep -q '^\\.movie-'" "the movie's frames are cleaned up"
fi

# free flight: the page frames the sail by its size and follows it, and draws the beam there.
# The 4 m starshot sail 10 km from its array: a view framed by the run's reach (the source and
# the bounds) shows it as nothing at all
"$br" simulate --case starshot --set final_time=0.2 --out star --no-plot --quiet --animate > /dev/null 2> star.err
check "[ -s star/animation.html ] && grep -q '\"frame\":\"free\"' star/animation.html" "simulate --animate in free flight writes a free-flight page"
check "! grep -q '\"frame\":\"free\"' run/animation.html" "a levitation page is not one"
probe() { # probe PAGE QUERY: the page's own projection of the sail and the beam, from its title
  chrome "file://$work/$1?test=1&probe=1&$2" --dump-dom 2>> probe.log | grep -o 'canvas=[0-9x]* sail_px=[-0-9,]* beam_px=[-0-9,a-z]*'
}
fraction() { # fraction "canvas=WxH sail_px=x0,y0,x1,y1 ...": the share of the canvas's width
  # that the sail's box spans on the canvas (0 when it lies wholly above or below it)
  echo "$1" | python3 -c '
import re, sys
s = sys.stdin.read()
w, h = (int(v) for v in re.search(r"canvas=(\d+)x(\d+)", s).groups())
b = [int(v) for v in re.search(r"sail_px=([-0-9,]+)", s).group(1).split(",")]
print("%.3f" % (max(0, min(b[2], w) - max(b[0], 0)) / w if b[3] >= 0 and b[1] <= h else 0))'
}
pr=$(probe star/animation.html frame=0)
f=$(fraction "$pr")
check "python3 -c 'import sys; sys.exit(not $f >= 0.05)'" "starshot, first frame: the sail spans $f of the canvas's width by the page's projection ($pr), at least 0.05"
check "echo '$pr' | grep -q 'beam_px=[0-9]'" "starshot, first frame: the beam's circle at the sail is drawn"
chrome "file://$work/star/animation.html?test=1&frame=0&beam=0" --screenshot="$work/star0.png" > /dev/null 2>&1
chrome "file://$work/star/animation.html?test=1&frame=0" --screenshot="$work/star0beam.png" > /dev/null 2>&1
read -r sx0 sy0 sx1 sy1 sn <<< "$(python3 "$here/page_check.py" extent star0.png lit)"
f=$(python3 -c "print('%.3f' % (($sx1 - $sx0 + 1) / $W))")
check "python3 -c 'import sys; sys.exit(not $f >= 0.05)'" "starshot, first frame, beam hidden: the lit pixels (the sail) span $f of the screenshot's width, at least 0.05 ($sn pixels)"
nd=$(python3 "$here/page_check.py" differ star0.png star0beam.png)
check "[ $nd -gt $((W * H / 100)) ]" "starshot, first frame: drawing the beam changes $nd pixels, more than 1% of the picture"

if command -v ffmpeg > /dev/null; then
  # free flight: the sail and the beam fill the movie's frames, not the box from the source
  "$br" animate star --quiet --movie-frames 4 > /dev/null 2> movie2.err
  ffmpeg -loglevel error -y -i star/animation.mp4 -vf "select=eq(n\\,0)" -vframes 1 star-m0.png
  read -r mx0 my0 mx1 my1 mn <<< "$(python3 "$here/page_check.py" extent star-m0.png blue)"
  f=$(python3 -c "print('%.3f' % (($mx1 - $mx0 + 1) / 960))")
  check "python3 -c 'import sys; sys.exit(not $f >= 0.05)'" "starshot's movie, first frame: the sail's lines span $f of the width ($mn pixels)"
  read -r bx0 by0 bx1 by1 bn <<< "$(python3 "$here/page_check.py" extent star-m0.png gold)"
  # the beam's 1/e^2 circle (2 m) about as wide as the 4 m sail, and centred on it
  check "python3 -c 'import sys; sys.exit(not ($bn > 300 and $bx1 - $bx0 > 0.7 * ($mx1 - $mx0) and abs($bx0 + $bx1 - $mx0 - $mx1) < 0.2 * ($mx1 - $mx0)))'" "starshot's movie, first frame: the beam's lines ($bn pixels, x $bx0 to $bx1) across the sail (x $mx0 to $mx1)"
fi

# the 11 cm Gaussian beam (waist w = a), the sail started 14 cm off its axis: it falls over and
# falls metres down the co-accelerating frame; the page follows it, and says the beam's 1/e^2
# radius at the sail is the waist
"$br" simulate --case laser-gaussian --set final_time=5 --set x0=0 --set y0=-0.14 --out lg --no-plot --quiet > /dev/null 2>&1
"$br" animate lg --no-movie --quiet > /dev/null 2>&1
w0=$(python3 -c "import json, re; d = json.loads(re.search(r'id=\"br-run\">(.*?)</script>', open('lg/animation.html').read(), re.S).group(1)); print(d['beam']['width'][0], d['beam']['offset'][0])")
check "python3 -c 'import sys; w, o = map(float, \"$w0\".split()); sys.exit(not (abs(w - 0.11) < 1e-5 and abs(o - 0.14) < 1e-9))'" "laser-gaussian: the beam's 1/e^2 radius at the sail is the 0.11 m waist and the offset 0.14 m (width, offset: $w0)"
zl=$(tail -1 lg/simulation.csv | cut -d, -f4)
check "python3 -c 'import sys; sys.exit(not abs($zl) > 1)'" "laser-gaussian off the axis: the sail ends $zl m from its start along the beam"
for k in 0 last; do
  pr=$(probe lg/animation.html frame=$k)
  f=$(fraction "$pr")
  check "python3 -c 'import sys; sys.exit(not $f >= 0.05)'" "laser-gaussian, frame $k: the sail spans $f of the canvas's width ($pr), followed by the camera"
  check "echo '$pr' | grep -q 'beam_px=[0-9]'" "laser-gaussian, frame $k: the beam's circle at the sail is drawn"
done
pr=$(probe run/animation.html frame=0)
check "echo '$pr' | grep -q 'beam_px=none'" "levitation: no beam circle, the page as before ($pr)"
dom=$(chrome "file://$work/lg/animation.html?frame=last" --dump-dom 2> console6.log)
check "echo \"\$dom\" | grep -q '<title>beamrider animation: ready frame [0-9]* of [0-9]* t=' && ! grep -Eq 'ERROR:CONSOLE|Uncaught' console6.log" "the free-flight page loads without error"
# domain.html in free flight shows its runs as the animation page does: the sail that falls
# metres down the beam followed to its last frame
"$br" domain --case laser-gaussian --fast --set final_time=5 --rays 8 --out lgmap --quiet > /dev/null 2>&1
pr=$(chrome "file://$work/lgmap/domain.html?test=1&probe=1&run=1&frame=last" --dump-dom 2>> probe.log | grep -o 'canvas=[0-9x]* sail_px=[-0-9,]* beam_px=[-0-9,a-z]*')
f=$(fraction "$pr")
check "python3 -c 'import sys; sys.exit(not $f >= 0.05)'" "free-flight domain.html, its second run's last frame: the sail spans $f of the canvas's width ($pr)"
check "echo '$pr' | grep -q 'beam_px=[0-9]'" "free-flight domain.html: the beam's circle at the sail is drawn"

# domain.html: the basin map, each start's outcome on hover, and two starts across the
# boundary animated (the unbounded start nearest the origin and the bounded one nearest it)
"$br" domain --case p-star --fast --set final_time=20 --rays 24 --out map --quiet > /dev/null 2>&1
check "[ -s map/domain.html ] && grep -q '\"domain.html\"' map/run.json" "domain writes domain.html and records it"
line=$(awk -F, 'NR > 1 && $3 == 1 { print; exit }' map/domain.csv) # a bounded start
hx=$(echo "$line" | cut -d, -f1) hy=$(echo "$line" | cut -d, -f2)
dom=$(chrome "file://$work/map/domain.html?hover=$hx,$hy&frame=last" --dump-dom 2> console4.log)
check "echo \"\$dom\" | grep -q '<title>beamrider domain: ready 441 starts 2 runs showing 0 hover=x0 = $hx, y0 = $hy: bounded for the whole 20 s<'" "hovering a bounded start of domain.csv ($hx, $hy) says it is bounded"
line=$(awk -F, 'NR > 1 && $3 == 0 { print; exit }' map/domain.csv) # an unbounded one
hx=$(echo "$line" | cut -d, -f1) hy=$(echo "$line" | cut -d, -f2) why=$(echo "$line" | cut -d, -f4)
dom=$(chrome "file://$work/map/domain.html?hover=$hx,$hy&run=1" --dump-dom 2>> console4.log)
check "echo \"\$dom\" | grep -q 'showing 1 hover=x0 = $hx, y0 = $hy: $why at t = '" "hovering an unbounded start says what ended it ($why)"
check "! grep -Eq 'ERROR:CONSOLE|Uncaught' console4.log" "no console error on domain.html"
check "grep -o '\"outcome\":\"[^\"]*\"' map/domain.html | grep -c 'bounded for the whole' | grep -qx 1" "one animated run is bounded, the other not"

"$br" boundary --case p-star --memo-numerics --set final_time=2 --set boundary_x0=0.05 \
  --set boundary_dx=0.02 --set boundary_dy=0.02 --out bnd --quiet > /dev/null 2>&1
runs=$(grep -o '"status": "[0-9]* boundary points from [0-9]* runs"' bnd/run.json | grep -o '[0-9]* runs' | cut -d' ' -f1)
dom=$(chrome "file://$work/bnd/domain.html" --dump-dom 2> console5.log)
check "echo \"\$dom\" | grep -q '<title>beamrider domain: ready $runs starts 2 runs'" "the boundary search's page shows its $runs runs"
check "! grep -Eq 'ERROR:CONSOLE|Uncaught' console5.log" "no console error on the boundary search's page"

# simulate --animate: the page (and the movie, with ffmpeg) come with the run, in its record
"$br" simulate --out withrun --set final_time=2 --no-plot --quiet --animate > /dev/null 2> withrun.err
check "[ -s withrun/animation.html ] && grep -q '\"command\": \"simulate\".*\"animation.html\"' withrun/run.json" "simulate --animate writes animation.html as one of the run's outputs"
dom=$(chrome "file://$work/withrun/animation.html?frame=last" --dump-dom 2> /dev/null)
check "echo \"\$dom\" | grep -q '<title>beamrider animation: ready frame 20 of 21 t=2<'" "its page plays the run's 21 rows"

# a new run into the directory takes the old run's animation with it
"$br" simulate --out withrun --set final_time=3 --no-plot --quiet > /dev/null 2>&1
check "[ ! -e withrun/animation.html ] && [ ! -e withrun/animation.mp4 ]" "simulate again without --animate removes the old run's page and movie"

# a run directory without a simulate run is refused
mkdir empty
"$br" animate empty > /dev/null 2> empty.err
rc=$?
check "[ $rc -eq 2 ] && grep -q 'records no simulate run' empty.err" "a directory without a run: exit 2 and why"

# a case changed since the run is refused rather than drawn wrongly
"$br" init mycase --case p-star > /dev/null 2>&1
"$br" simulate mycase --set final_time=2 --no-plot --quiet > /dev/null 2>&1
sed -i 's/^\(.*Half-Span X,Y.*\)0\.11/\10.12/' mycase/param_inputs
"$br" animate mycase --no-movie > /dev/null 2> changed.err
rc=$?
check "[ $rc -eq 2 ] && grep -q 'the case changed since the run' changed.err" "a case changed since its run: exit 2 ($(head -1 changed.err))"
check_summary
