#!/usr/bin/env bash
# The vehicle without its mast from the command line: impossible inputs refused with status 2
# naming the field, nothing written; a case with a "Mast and Ballast" group reads back as the
# parameters that wrote it; the 2-D sweep of spin against height gives its map with the
# Floquet verdicts.
set -u
br=$1
. "$(dirname "$0")/../check.sh"
cd "$work" || exit 1

nothing_written() { [ ! -e out ] && [ ! -e beamrider-out ]; }
refused() { # want, then the --set arguments
  local want=$1; shift
  local cmd
  for cmd in simulate info linearize sweep; do
    local out=()
    [ "$cmd" = info ] || out=(--quiet --out out)
    [ "$cmd" = sweep ] && out+=(--param spin --from 0 --to 100 --step 100)
    "$br" $cmd "$@" "${out[@]}" > stdout.txt 2> stderr.txt
    local rc=$?
    check "[ $rc -eq 2 ] && grep -qF -- \"$want\" stderr.txt && nothing_written" \
      "$cmd $*: status 2 (got $rc), names '$want', writes nothing"
  done
}
refused "rim_mass: a mass must be zero or positive" --set rim_mass=-0.001
refused "apex_mass: a mass must be zero or positive" --set apex_mass=-1
refused "rim_mass: 2e+06 kg is out of range" --set rim_mass=2e6
refused "mast: without a mast there is no hinge" --set mast=none --set hinge_locked_1=0
refused "mast: without a mast there is no hinge" --set mast=none --set hinge_locked_2=0
refused "mast: without a mast there is no sliding joint" --set mast=none --set slider_locked=0
refused "mast: expected 'tube' or 'none', got 'pole'" --set mast=pole
# a mesh has no rim or apex to carry ballast (one facet, lit from below, makes a valid mesh)
printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex -0.1 -0.1 0\nvertex 0.1 -0.1 0\nvertex 0 0.1 0.01\nendloop\nendfacet\nendsolid t\n' > facet.stl
refused "rim_mass: a rim ring or an apex mass needs a shape with a rim" --set shape=mesh \
  --set mesh_file=facet.stl --set rim_mass=0.001
refused "apex_mass: a rim ring or an apex mass needs a shape with a rim" --set shape=mesh \
  --set mesh_file=facet.stl --set apex_mass=0.001

# a case with the group: written by init, read back the same (info echoes the values)
"$br" init --case p-star --set mast=none --set rim_mass=0.001 --set apex_mass=0.0002 mastless \
  > /dev/null 2>&1
check "grep -q '^Mast and Ballast:' mastless/param_inputs && grep -q 'mast = none' mastless/param_inputs" \
  "init writes the Mast and Ballast group"
check "! grep -q 'Mast and Ballast' <(\"$br\" init --case p-star plain > /dev/null 2>&1; cat plain/param_inputs)" \
  "a case with the default mast writes no such group (the memo's files unchanged)"
"$br" info mastless > info.txt 2>&1
# vehicle: the 0.2162 g shell of the memo's grid (a case reads with the memo's numerics) + 1 g
# ring + 0.2 g apex = 1.4162 g
check "grep -q '^vehicle  *1.41621' info.txt" "the case's vehicle: shell, ring and apex mass (1.4162 g)"
check "grep -q '^rim ring  *1.00000' info.txt && grep -q '^apex mass  *0.20000' info.txt" \
  "info lists the ring and the apex mass"
"$br" info --case p-star > plain.txt 2>&1
check "! grep -q 'rim ring\|apex mass' plain.txt" "info of the memo's vehicle lists no ballast"

# the spin x height map on a Gaussian beam: Floquet verdicts; 6000 deg/s at h = 6 cm stable,
# 2000 deg/s not, and the zero-spin row judged by its eigenvalues (unstable)
"$br" sweep --case p-star --set mast=none --set beam=gaussian --set beam_waist=0.11 \
  --param height --from 0.05 --to 0.06 --step 0.01 --param spin --from 0 --to 6000 --step 2000 \
  --out map --quiet > /dev/null 2>&1
check "[ -s map/sweep.csv ] && [ -s map/sweep.gp ]" "the 2-D sweep writes its csv and script"
check "grep -q '^0.06,6000,ok,.*,neutrally stable,' map/sweep.csv" \
  "h = 6 cm at 6000 deg/s: Floquet-stable"
check "grep -q '^0.06,2000,ok,.*,unstable,[^,]*,' map/sweep.csv && grep -q '^0.06,2000,ok,[^,]*,[^,]*,[^,]*,unstable,' map/sweep.csv" \
  "h = 6 cm at 2000 deg/s: Floquet-unstable"
check "grep -q '^0.06,0,ok,[^,]*,unstable,[^,]*,,' map/sweep.csv" \
  "no spin: the eigenvalues' verdict (unstable), no Floquet"
check "grep -q 'valid(8)' map/sweep.gp" "the map falls back on the eigenvalues where no Floquet ran"
# a run's sketch of the vehicle: the reflector and its CM, no mast or ball drawn
"$br" simulate --case p-star --set mast=none --set beam=gaussian --set beam_waist=0.11 \
  --set spin=6000 --set final_time=0.5 --out run --quiet > /dev/null 2>&1
check "grep -q \"title 'vehicle CM'\" run/simulation.gp && ! grep -q \"title 'ball'\" run/simulation.gp" \
  "without a mast the figure draws the vehicle's CM, not a mast and ball"
# the example case: Floquet-stable at its 6000 deg/s, unstable at 3000 deg/s
ex="$(cd "$(dirname "$0")/../../examples/mastless-spin" && pwd)"
"$br" floquet "$ex" --out fq6000 > fq6000.txt 2>&1
"$br" floquet "$ex" --set spin=3000 --out fq3000 > fq3000.txt 2>&1
check "grep -q '^verdict: neutrally stable' fq6000.txt && grep -q '^verdict: unstable' fq3000.txt" \
  "examples/mastless-spin: stable at 6000 deg/s, unstable at 3000 deg/s (Floquet, the memo's grid)"
check_summary
