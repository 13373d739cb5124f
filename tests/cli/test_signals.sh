#!/usr/bin/env bash
# Signals at several moments of each long command: SIGINT and SIGTERM end it with status 130
# and its output set whole (or absent); SIGKILL leaves no file outside the stage, which the next
# run removes; an interrupted map resumes to the uninterrupted result.
set -u
br=$1
. "$(dirname "$0")/../check.sh"
cd "$work" || exit 1

# run "$@" in the background, send $sig after $delay s, and return its exit status. A signal
# that arrives before a command has set up (while the model is built) ends it the usual way:
# 130 for SIGINT, 143 for SIGTERM, nothing written; after that it is caught: 130
status_ok() { [ "$1" -eq 0 ] || [ "$1" -eq 130 ] || { [ "$2" = TERM ] && [ "$1" -eq 143 ]; }; }
interrupt() {
  local sig=$1 delay=$2; shift 2
  "$@" > /dev/null 2>&1 &
  local pid=$!
  sleep "$delay"
  kill "-$sig" "$pid" 2> /dev/null
  wait "$pid" 2> /dev/null
}

# no temporary outside a stage; any stage only after SIGKILL
no_debris() { # dir sig
  [ -z "$(find "$1" -maxdepth 1 -name '*.tmp*' 2> /dev/null)" ] &&
    { [ "$2" = KILL ] || [ -z "$(find "$1" -maxdepth 1 -name '.beamrider-stage-*')" ]; }
}

# a simulation set is whole: the three files agree row for row and every row is complete
sim_whole() {
  local d=$1
  [ ! -e "$d/pos_data" ] && [ ! -e "$d/vel_data" ] && [ ! -e "$d/simulation.csv" ] && return 0
  local np nv nc
  np=$(wc -l < "$d/pos_data") nv=$(wc -l < "$d/vel_data") nc=$(wc -l < "$d/simulation.csv")
  [ "$np" -eq "$nv" ] && [ "$nc" -eq $((np + 1)) ] &&
    awk 'NF != 10 { exit 1 }' "$d/pos_data" "$d/vel_data" &&
    awk -F, 'NF != 26 { exit 1 }' "$d/simulation.csv"
}

for sig in INT TERM KILL; do
  for delay in 0.05 0.4 1.2; do
    d=sim-$sig-$delay
    interrupt $sig $delay "$br" simulate --memo-numerics --set final_time=400 --quiet --out "$d"
    rc=$?
    if [ $sig != KILL ]; then
      check "status_ok $rc $sig" "simulate, SIG$sig at $delay s: status 130 ($rc)"
    fi
    check "sim_whole $d && no_debris $d $sig" "simulate, SIG$sig at $delay s: files whole"
    "$br" simulate --quiet --no-plot --set final_time=1 --out "$d" > /dev/null 2>&1
    check "no_debris $d INT && sim_whole $d" "simulate after SIG$sig: the directory is clean"

    d=sweep-$sig-$delay
    interrupt $sig $delay "$br" sweep --case p-star --param span --from 0.20 --to 0.36 --step 0.0001 \
      --param height --from 0.05 --to 0.07 --step 0.002 --threads 2 --quiet --no-plot --out "$d"
    rc=$?
    if [ $sig != KILL ]; then
      check "status_ok $rc $sig" "sweep, SIG$sig at $delay s: status 130 ($rc)"
    fi
    check "no_debris $d $sig && { [ ! -e $d/sweep.csv ] || [ \$(wc -l < $d/sweep.csv) -eq 17612 ]; }" \
      "sweep, SIG$sig at $delay s: sweep.csv absent or whole (every point a row)"
  done
done

# a map and a boundary search interrupted at several moments, then resumed: the results of
# the uninterrupted runs, byte for byte
map=(--case p-star --fast --axis x0=-0.06:0.06:0.02 --axis y0=-0.06:0.06:0.02 --set final_time=60
  --threads 2 --quiet --no-plot)
bnd=(--case p-star --set final_time=60 --set boundary_dx=0.004 --set boundary_dy=0.004
  --threads 2 --quiet --no-plot)
"$br" domain "${map[@]}" --out map-ref > /dev/null 2>&1
"$br" boundary "${bnd[@]}" --out bnd-ref > /dev/null 2>&1
for sig in INT TERM KILL; do
  for delay in 0.3 1.0; do
    d=map-$sig-$delay
    interrupt $sig $delay "$br" domain "${map[@]}" --out "$d"
    rc=$?
    [ $sig != KILL ] && check "status_ok $rc $sig" "domain, SIG$sig at $delay s: status 130 ($rc)"
    check "no_debris $d $sig && [ ! -e $d/domain.csv ] || [ $rc -eq 0 ]" \
      "domain, SIG$sig at $delay s: no map until it is finished"
    "$br" domain "${map[@]}" --out "$d" --resume > /dev/null 2>&1
    check "cmp -s map-ref/domain.csv $d/domain.csv" "domain resumed after SIG$sig at $delay s = uninterrupted"

    d=bnd-$sig-$delay
    interrupt $sig $delay "$br" boundary "${bnd[@]}" --out "$d"
    rc=$?
    [ $sig != KILL ] && check "status_ok $rc $sig" "boundary, SIG$sig at $delay s: status 130 ($rc)"
    "$br" boundary "${bnd[@]}" --out "$d" --resume > /dev/null 2>&1
    check "cmp -s bnd-ref/boundary.csv $d/boundary.csv && cmp -s bnd-ref/bnd_data.m $d/bnd_data.m" \
      "boundary resumed after SIG$sig at $delay s = uninterrupted"
  done
done

check_summary
