#!/usr/bin/env bash
# Domain maps: the same result on 1 and 2 threads and on 2 MPI ranks; a run killed part-way
# and resumed gives the uninterrupted result without losing or repeating a point; the memo's
# boundary search writes bnd_data.m.
set -u
br=$1
. "$(dirname "$0")/../check.sh"
runs() { sed -n 's/.* \([0-9]*\) runs on rank 0 (\([0-9]*\) from the checkpoint).*/\1 \2/p' "$1"; }

map="--case p-star --fast --axis x0=-0.06:0.06:0.01 --axis y0=-0.06:0.06:0.01 --rays 8 --quiet --no-plot"
"$br" domain $map --set final_time=20 --threads 1 --out "$work/one" > "$work/one.txt"
check '[ $? -eq 0 ]' "map on 1 thread"
"$br" domain $map --set final_time=20 --threads 2 --out "$work/two" > /dev/null
check "cmp -s '$work/one/domain.csv' '$work/two/domain.csv' && cmp -s '$work/one/rays.csv' '$work/two/rays.csv'" "2 threads: identical map and rays"
check "[ \$(wc -l < '$work/one/domain.csv') -eq 170 ]" "169 points and a header"
check "[ ! -e '$work/one/domain.ckpt.0' ]" "a finished map removes its checkpoint"

# two MPI ranks on this machine
if command -v mpirun > /dev/null; then
  root=""
  [ "$(id -u)" -eq 0 ] && root="--allow-run-as-root"
  # (under LeakSanitizer, Open MPI's own allocations at exit are not this program's leaks)
  ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" mpirun $root --oversubscribe -x ASAN_OPTIONS \
    -np 2 "$br" domain $map --set final_time=20 --threads 1 --out "$work/mpi" > "$work/mpi.txt" 2>&1
  check '[ $? -eq 0 ]' "map on 2 MPI ranks"
  [ -s "$work/mpi/domain.csv" ] || tail -20 "$work/mpi.txt"
  check "grep -q 'on 2 ranks' '$work/mpi.txt'" "2 ranks took part"
  check "cmp -s '$work/one/domain.csv' '$work/mpi/domain.csv' && cmp -s '$work/one/rays.csv' '$work/mpi/rays.csv'" "2 ranks: identical map and rays"
  # one rank fails or stops while the other goes on: every rank agrees on the outcome before
  # the gather, so the job ends (a hang is timeout's status 124) with a nonzero status and
  # writes no map. First a rank that cannot start (its checkpoint exists, no --resume)...
  mkdir -p "$work/mpi-bad"
  echo "# beamrider checkpoint 2 0000000000000000" > "$work/mpi-bad/domain.ckpt.1"
  ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" timeout -k 10 120 mpirun $root --oversubscribe -x ASAN_OPTIONS \
    -np 2 "$br" domain $map --set final_time=20 --threads 1 --out "$work/mpi-bad" > "$work/mpi-bad.txt" 2>&1
  rc=$?
  check "[ $rc -ne 0 ] && [ $rc -ne 124 ] && [ ! -e '$work/mpi-bad/domain.csv' ] && grep -q 'domain.ckpt.1 exists' '$work/mpi-bad.txt'" "rank 1 cannot start: the job ends (exit $rc), no map"
  check "[ \$(ls -A '$work/mpi-bad') = domain.ckpt.1 ] && grep -q 'rank 1 could not open its checkpoint' '$work/mpi-bad.txt'" \
    "rank 1 cannot start: rank 0 says so and leaves no checkpoint or stage of its own ($(ls -A "$work/mpi-bad" | tr '\n' ' '))"
  rm "$work/mpi-bad/domain.ckpt.1"
  ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" timeout -k 10 120 mpirun $root --oversubscribe -x ASAN_OPTIONS \
    -np 2 "$br" domain $map --set final_time=20 --threads 1 --out "$work/mpi-bad" > "$work/mpi-bad.txt" 2>&1
  check "[ \$? -eq 0 ] && cmp -s '$work/one/domain.csv' '$work/mpi-bad/domain.csv'" \
    "the corrected command then runs (nothing left behind refuses it)"
  # ranks given different inputs (Open MPI's MPMD form: a command line each) refuse together
  # before anything is computed or written: exit 2, rank 1 saying in what it differs, rank 0
  # naming it, no output directory. They ran and merged a wrong map before (different grid
  # sizes: MPI_ERR_TRUNCATE and a stage left behind)
  small="--case p-star --fast --set final_time=2 --threads 1 --quiet --no-plot"
  grid="--axis x0=-0.02:0.02:0.02 --axis y0=0:0.02:0.02"
  differ() { # what, the message's part, rank 1's options after the shared ones
    local what=$1 want=$2 d="$work/mpi-differ"; shift 2
    rm -rf "$d"
    ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" timeout -k 10 120 mpirun $root --oversubscribe \
      -x ASAN_OPTIONS -np 1 "$br" domain $small $grid --out "$d" : \
      -np 1 "$br" domain $small "$@" --out "$d" > "$d.txt" 2>&1
    local rc=$?
    check "[ $rc -eq 2 ] && [ ! -e '$d' ] && grep -qF -- \"rank 1 was given other inputs than rank 0: $want\" '$d.txt' && grep -q 'rank 1 was given other inputs than rank 0 (see its message); nothing run' '$d.txt'" \
      "ranks with another $what: both refuse (exit $rc), naming rank 1 and '$want', nothing written"
  }
  differ "--set" "power_index (2.3 here, 2.5 on rank 0)" $grid --set power_index=2.3
  differ "case" "power_index (2.3 here, 2.5 on rank 0)" $grid --case fig18
  differ "grid step" "--axis (x0=-0.02:0.02:0.01 y0=0:0.02:0.02 here, x0=-0.02:0.02:0.02 y0=0:0.02:0.02 on rank 0)" \
    --axis x0=-0.02:0.02:0.01 --axis y0=0:0.02:0.02
  differ "axis count" "--axis (x0=-0.02:0.02:0.02 here" --axis x0=-0.02:0.02:0.02
  differ "--rays" "--rays (4 here, 0 on rank 0)" $grid --rays 4
  differ "--resume" "--resume (yes here, no on rank 0)" $grid --resume
  differ "map kind" "--adaptive (yes (--coarse 0 --check 1000 --horizon 200 --seed 1) here, no on rank 0)" $grid --adaptive
  # a rank that refuses its own input: every rank exits 2 and nothing is left behind
  d="$work/mpi-refuse"
  ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" timeout -k 10 120 mpirun $root --oversubscribe \
    -x ASAN_OPTIONS -np 1 "$br" domain $small $grid --out "$d" : \
    -np 1 "$br" domain $small $grid --set power_index=-5 --out "$d" > "$d.txt" 2>&1
  rc=$?
  check "[ $rc -eq 2 ] && [ ! -e '$d' ] && grep -q 'power_index_x: power indices must be' '$d.txt' && grep -q 'rank 1 could not start (see its message); nothing run' '$d.txt'" \
    "rank 1 refuses its input: both exit 2 (got $rc), nothing written"
  # ...then a rank interrupted part-way (SIGINT to rank 1 alone)
  mkdir -p "$work/mpi-int"
  ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" timeout -k 10 180 mpirun $root --oversubscribe -x ASAN_OPTIONS \
    -np 2 sh -c 'echo $$ > "$0/pid.$OMPI_COMM_WORLD_RANK"; exec "$@"' "$work/mpi-int" \
    "$br" domain $map --set final_time=60 --threads 1 --out "$work/mpi-int" > "$work/mpi-int.txt" 2>&1 &
  job=$!
  for _ in $(seq 1 3000); do
    n=$(($(cat "$work/mpi-int/domain.ckpt.1" 2> /dev/null | wc -l) - 1))
    [ "$n" -ge 10 ] && break
    sleep 0.01
  done
  kill -INT "$(cat "$work/mpi-int/pid.1")"
  wait "$job"
  rc=$?
  check "[ $rc -ne 0 ] && [ $rc -ne 124 ] && [ ! -e '$work/mpi-int/domain.csv' ] && grep -q 'interrupted' '$work/mpi-int.txt'" "rank 1 interrupted part-way: the job ends (exit $rc), no map"
  [ "$rc" -eq 124 ] && tail -5 "$work/mpi-int.txt"
else
  echo "skip: no mpirun"
fi

# killed with SIGKILL part-way, then resumed: the uninterrupted result, every run exactly once
"$br" domain $map --set final_time=60 --threads 1 --out "$work/full" > "$work/full.txt"
read -r total_runs _ <<< "$(runs "$work/full.txt")"
"$br" domain $map --set final_time=60 --threads 1 --out "$work/killed" > /dev/null &
pid=$!
for _ in $(seq 1 2000); do
  n=$(($(cat "$work/killed/domain.ckpt.0" 2> /dev/null | wc -l) - 1))
  [ "$n" -ge 40 ] && break
  sleep 0.005
done
kill -9 "$pid" 2> /dev/null
wait "$pid" 2> /dev/null
check "[ ! -e '$work/killed/domain.csv' ]" "the killed run wrote no result files"
"$br" domain $map --set final_time=60 --threads 1 --out "$work/killed" > "$work/again.txt" 2>&1
check '[ $? -eq 2 ]' "an existing checkpoint without --resume: status 2"
"$br" domain $map --set final_time=60 --threads 2 --resume --out "$work/killed" > "$work/resumed.txt"
check '[ $? -eq 0 ]' "resumed run exits 0"
read -r new loaded <<< "$(runs "$work/resumed.txt")"
check "[ '$loaded' -ge 40 ] && [ \$((new + loaded)) -eq '$total_runs' ]" "resume: $loaded from the checkpoint + $new new = $total_runs runs, none lost or repeated"
check "cmp -s '$work/full/domain.csv' '$work/killed/domain.csv' && cmp -s '$work/full/rays.csv' '$work/killed/rays.csv'" "resumed = uninterrupted"
"$br" domain $map --set final_time=30 --resume --out "$work/full" > /dev/null 2>&1
check '[ $? -eq 0 ]' "resume with no checkpoint: a fresh run"

# the memo's boundary search, memo numerics, a coarse quadrant
"$br" boundary --case p-star --memo-numerics --set final_time=20 --set boundary_dx=0.004 --set boundary_dy=0.004 --no-plot --out "$work/bnd" > "$work/bnd.txt"
check '[ $? -eq 0 ]' "boundary search exits 0"
check "grep -q '^bndry = \\[' '$work/bnd/bnd_data.m' && grep -q '^bndry_full = \\[' '$work/bnd/bnd_data.m'" "bnd_data.m has bndry and the reflected bndry_full"
check "awk -F, 'NR > 1 && \$3 == 1 && \$1 == 0 { z = 1 } END { exit !z }' '$work/bnd/boundary.csv'" "the quadrant's boundary reaches the y axis"

# the boundary search on 2 threads (runs made ahead on guesses), interrupted and resumed: the
# uninterrupted boundary
bs="boundary --case p-star --set quadrature=gauss --set final_time=300 --no-plot --quiet --threads 2"
"$br" $bs --out "$work/bs-full" > /dev/null
"$br" $bs --out "$work/bs-int" > /dev/null 2> "$work/bs-int.txt" &
pid=$!
for _ in $(seq 1 3000); do
  n=$(($(cat "$work/bs-int/boundary.ckpt.0" 2> /dev/null | wc -l) - 1))
  [ "$n" -ge 10 ] && break
  sleep 0.01
done
kill -INT "$pid"
wait "$pid"
check "[ \$? -eq 130 ] && grep -q interrupted '$work/bs-int.txt'" "boundary interrupted: 130"
"$br" $bs --resume --out "$work/bs-int" > /dev/null
check "[ \$? -eq 0 ] && cmp -s '$work/bs-full/bnd_data.m' '$work/bs-int/bnd_data.m'" "boundary resumed on 2 threads = uninterrupted"

# mirroring the quadrant needs each reflection x -> -x and y -> -y to leave the case unchanged:
# a reflector and beam that differ in x and y are still even in each, a source off the axis is not
sym="boundary --case p-star --set quadrature=gauss --set final_time=20 --set boundary_dx=0.004 --set boundary_dy=0.004 --no-plot --quiet"
"$br" $sym --set power_index_x=2.4 --set power_index_y=2.6 --set half_span_y=0.1 --out "$work/sym1" > /dev/null
check "[ \$? -eq 0 ] && grep -q '^bndry_full' '$work/sym1/bnd_data.m'" "n_x != n_y and a != b: mirrored into four quadrants"
"$br" $sym --set source_x=0.002 --out "$work/sym2" > /dev/null
check "[ \$? -eq 0 ] && ! grep -q '^bndry_full' '$work/sym2/bnd_data.m'" "a source off the axis: the quadrant alone"

# bad inputs: status 2 and nothing written
"$br" domain --case p-star --axis spam=0:1:0.1 --out "$work/never1" 2> /dev/null
check '[ $? -eq 2 ] && [ ! -e "$work/never1" ]' "a map over a non-initial-state parameter is refused"
"$br" domain --case p-star --axis x0=0:1:1e-9 --axis y0=0:1:1e-9 --out "$work/never2" 2> /dev/null
check '[ $? -eq 2 ] && [ ! -e "$work/never2" ]' "a map of 1e18 points is refused"
"$br" boundary --case p-star --set boundary_dx=0 --out "$work/never3" 2> /dev/null
check '[ $? -eq 2 ] && [ ! -e "$work/never3" ]' "a boundary search with a zero increment is refused"

check_summary
