#!/usr/bin/env bash
# Verdicts a user can publish: a linearisation off an equilibrium gives none, a tilted beam's
# sail is aligned with it, the share of light that strikes again is stated where a verdict rests
# on the single bounce, a run the adaptive integrator cannot follow names the fixed step that
# can, a mesh's bounds are measured from its own centre, and what cannot be a value is refused.
set -u
br=$1
data=$2
. "$(dirname "$0")/../check.sh"

# a tilted beam: the sail aligned with it is an equilibrium in free flight, not in levitation
"$br" linearize --case laser-gaussian --set beam_tilt_x=30 --out "$work/tilt" > "$work/tilt.txt" 2>&1
check "grep -q '^verdict: neutrally stable' '$work/tilt.txt'" \
  "free flight on a beam tilted 30 deg: the aligned sail is neutrally stable"
"$br" linearize --case laser-gaussian --set beam_tilt_x=30 --set frame=levitation --set power=trim \
  --set gravity=9.807 --out "$work/lev" > "$work/lev.txt" 2>&1
check "grep -q '^verdict: no verdict' '$work/lev.txt' && grep -q 'not an equilibrium: linear acceleration' '$work/lev.txt'" \
  "levitation on a tilted beam: no verdict, and why"
"$br" simulate --case laser-gaussian --set beam_tilt_x=30 --set bound_tilt=20 --set final_time=10 \
  --no-plot --out "$work/tsim" > "$work/tsim.txt" 2>&1
check "[ \$? -eq 0 ] && grep -q 'bounded for the whole 10 s' '$work/tsim.txt'" \
  "the aligned sail on a tilted beam stays within bound_tilt = 20 deg of its axis"

# a 45-deg pyramid reflects every ray onto itself: the single-bounce verdict says so
mesh="--set shape=mesh --set mast=none --set beam=gaussian --set beam_waist=0.5 --set frame=free --set power=20000"
"$br" linearize $mesh --set mesh_file="$data/pyr8_h50.obj" --out "$work/pyr" > "$work/pyr.txt" 2>&1
check "grep -q 'multiple reflections at the linearisation state: 100% .* SIGNIFICANT' '$work/pyr.txt'" \
  "linearize with one bounce on the pyramid: 100 % strikes again, flagged significant"
"$br" info --case p-star --set height=0.09 > "$work/deep.txt" 2>&1
check "grep -q 'at the null state: 16.1% of the reflected power strikes' '$work/deep.txt'" \
  "info: the deep cone's converged share (0.1606), not the centres' 0.21"

"$br" sweep $mesh --set mesh_file="$data/pyr8_h50.obj" --param beam_waist --from 0.4 --to 0.6 \
  --step 0.1 --no-plot --out "$work/pyrsw" > "$work/pyrsw.txt" 2>&1
check "grep -q 'multiple reflections at the worst point (beam_waist = 0.4): 100% .* SIGNIFICANT' '$work/pyrsw.txt'" \
  "sweep with one bounce on the pyramid: the worst point's share, flagged significant"
check "grep -q '^mesh resolution: unstable .* split once more' '$work/pyrsw.txt' && grep -q 'the design decides it' '$work/pyrsw.txt'" \
  "a sweep on a mesh states its verdict's resolution at the middle point"

# a round cap as 1984 flat facets: at the default split its Floquet verdict is the quadrature's,
# and it says so (the exact sphere is neutral)
"$br" floquet --set shape=mesh --set mesh_file="$data/lobed0.obj" --set areal_density=1 \
  --set mast=none --set beam=gaussian --set beam_waist=0.5 --set frame=free --set power=200 \
  --set spin=200000 --out "$work/lobed" > "$work/lobed.txt" 2>&1
check "grep -q '^mesh resolution: ' '$work/lobed.txt' && grep -q 'decided by the quadrature, not the design' '$work/lobed.txt'" \
  "the faceted round cap: the verdict says the quadrature decides it, not the design"
check "grep -q '^multiple reflections at the start of the reference motion: none' '$work/lobed.txt'" \
  "floquet states the share of reflected light that strikes again at its reference motion"

# two bounces on the pyramid: the traced force jumps as facets enter the striking set; the
# stall names what works, and it does
"$br" simulate $mesh --set mesh_file="$data/pyr8_h50.obj" --set bounces=2 --set final_time=2 \
  --no-plot --out "$work/stall" > "$work/stall.txt" 2>&1
check "[ \$? -eq 3 ] && grep -q 'integration stalled.*the force jumps.*--set integrator=rk4 --set step=' '$work/stall.txt'" \
  "bounces=2 on the pyramid: the stall says the force jumps and names a fixed step"
step=$(sed -n 's/.*--set step=\([0-9.e-]*\) .*/\1/p' "$work/stall.txt" | head -1)
"$br" simulate $mesh --set mesh_file="$data/pyr8_h50.obj" --set bounces=2 --set final_time=2 \
  --set integrator=rk4 --set step="$step" --no-plot --out "$work/fixed" > "$work/fixed.txt" 2>&1
check "grep -q 'fell over at t = 0.04' '$work/fixed.txt'" \
  "with the step it names ($step s) the run follows the pyramid until it falls over (t = 0.042 s)"

# a cone 5 m from its file's origin: the bound is its own radius plus the beam's reach
"$br" simulate --case laser-gaussian --set shape=mesh --set mesh_file="$data/cone_shift5.obj" \
  --set final_time=5 --no-plot --out "$work/shift" > /dev/null 2>&1
check "grep -q '\"bound_radius\": 0.34' '$work/shift/run.json'" \
  "a mesh moved 5 m within its file: bound_radius 0.34 m (0.11 + the reach), not 5.11 + it"

# the same cone levitated on the memo's beam: the bound is its own radius, 0.11 m (5.11 m when
# measured from the file's origin)
"$br" simulate --set shape=mesh --set mesh_file="$data/cone_shift5.obj" --set final_time=1 \
  --no-plot --out "$work/shiftlev" > /dev/null 2>&1
check "grep -q '\"bound_radius\": 0.110000' '$work/shiftlev/run.json'" \
  "a mesh moved 5 m within its file, levitated: bound_radius 0.11 m, its own radius"
# free flight: the bound is the mesh's extent (0.5 m) plus the reach, not the case's half-span
"$br" simulate --case laser-gaussian --set shape=mesh --set mesh_file="$data/pyramid8.obj" \
  --set x0=0.5 --set final_time=1 --no-plot --out "$work/wide" > "$work/wide.txt" 2>&1
check "grep -q '\"bound_radius\": 0.73' '$work/wide/run.json' && ! grep -q 'at t = 0 s' '$work/wide.txt'" \
  "a 1 m mesh sail 0.5 m off the axis: bound_radius 0.73 m (its 0.5 m + the reach), not gone at t = 0"

# values a parameter cannot take, and limits a run reaches
"$br" info --set power=nan > /dev/null 2> "$work/nan.txt"
check "[ \$? -eq 2 ] && grep -q \"'trim'\" '$work/nan.txt'" "power=nan refused, pointing to the word trim"
"$br" simulate --set spinup=constant --set spinup_torque=16 --set spinup_time=1 --set final_time=1 \
  --no-plot --out "$work/spin" > "$work/spin.txt" 2>&1
check "[ \$? -eq 3 ] && grep -q 'spin limit: the reflector.s rate passed 1e+06 deg/s' '$work/spin.txt'" \
  "a spin-up torque of 16 N m: the run ends at the spin limit, out of range"
check_summary
