#!/usr/bin/env bash
# Runs the fuzz targets one after another (docs/testing.md).
#   usage: tests/fuzz/campaign.sh [--smoke] [--seconds N] [--build DIR] [TARGET...]
# TARGET: one of the list below (default: all of them). --smoke: N = 20 s each (unless given),
# stop at the first finding and exit 1. Otherwise the long campaign: N = 3600 s each, findings
# are collected and the campaign goes on. Builds DIR (default build-fuzz) with clang first.
# Corpora grow in DIR/fuzz-corpus/TARGET (seeded from tests/fuzz/corpus/TARGET), findings go to
# DIR/fuzz-findings/TARGET; each input has 2 s and 2 GB.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)

# the targets, one a line: the name (tests/fuzz/fuzz_NAME.c, corpus/NAME) and its dictionary
# (- for none); tests/fuzz/CMakeLists.txt builds the same list
known=(
    "case case.dict"
    "set params.dict"
    "checkpoint -"
    "table table.dict"
    "animate animate.dict"
    "mesh mesh.dict"
)
declare -A dictionary=()
order=()
for line in "${known[@]}"; do
    read -r name dict <<< "$line"
    dictionary[$name]=$dict
    order+=("$name")
done

smoke=0 seconds="" build="$root/build-fuzz" targets=()
while [ $# -gt 0 ]; do
    case $1 in
        --smoke) smoke=1 ;;
        --seconds) seconds=$2; shift ;;
        --build) build=$2; shift ;;
        -*) echo "usage: $0 [--smoke] [--seconds N] [--build DIR] [${order[*]}]..." >&2; exit 2 ;;
        *)
            if [ -z "${dictionary[$1]+set}" ]; then
                echo "$0: no fuzz target '$1' (known: ${order[*]})" >&2
                exit 2
            fi
            targets+=("$1") ;;
    esac
    shift
done
[ ${#targets[@]} -gt 0 ] || targets=("${order[@]}")
[ -n "$seconds" ] || { [ $smoke -eq 1 ] && seconds=20 || seconds=3600; }

if [ ! -f "$build/CMakeCache.txt" ]; then
    CC=clang cmake -S "$root" -B "$build" -DBR_FUZZ=ON -DBR_WERROR=ON \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$build" -j2 --target fuzz >/dev/null

# the fuzzers are only as good as the library's instrumentation: every object of the library
# takes coverage counters and ASan's checks (a fuzz build that left them on a target without
# sources of its own once ran blind)
blind=$(nm -A "$build/libbeamrider.a" 2>/dev/null | awk -F: '{ all[$2] = 1 }
    /__sanitizer_cov_8bit_counters_init/ { cov[$2] = 1 } /__asan_/ { asan[$2] = 1 }
    END { for (o in all) if (!cov[o] || !asan[o]) print o; if (!length(all)) print "(no objects)" }')
if [ -n "$blind" ]; then
    echo "$0: the library in $build is not instrumented for fuzzing: $(echo $blind)" >&2
    exit 1
fi

status=0
summary=()
for t in "${targets[@]}"; do
    corpus="$build/fuzz-corpus/$t" findings="$build/fuzz-findings/$t"
    mkdir -p "$corpus" "$findings"
    dict=()
    [ "${dictionary[$t]}" = - ] || dict=(-dict="$here/${dictionary[$t]}")
    opts=(-timeout=2 -rss_limit_mb=2048 -max_total_time="$seconds" -print_final_stats=1
          -artifact_prefix="$findings/" "${dict[@]}")
    [ $smoke -eq 1 ] || opts+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
    log="$build/fuzz-findings/$t.log"
    echo "fuzz $t: ${seconds} s"
    rc=0
    # the merged corpus first, then the seeds: the corpus directory gets what is new
    nice -n 10 "$build/tests/fuzz/fuzz_$t" "${opts[@]}" "$corpus" "$here/corpus/$t" >"$log" 2>&1 ||
        rc=$?
    execs=$(awk '/stat::number_of_executed_units:/ {s += $2} END {print s + 0}' "$log")
    if [ "$execs" -eq 0 ]; then # fork mode: the last progress line counts the executions
        execs=$(awk -F'[#:]' '/^#[0-9]+:/ {n = $2} END {print n + 0}' "$log")
    fi
    found=$(find "$findings" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'timeout-*' \
        -o -name 'oom-*' -o -name 'leak-*' -o -name 'slow-unit-*' \) | wc -l)
    summary+=("$t: ${execs:-0} executions, $found findings in $findings (log $log)")
    if [ $rc -ne 0 ] || [ "$found" -ne 0 ]; then
        status=1
        [ $smoke -eq 1 ] && grep -E 'ERROR|fuzz finding|SUMMARY' "$log" | head -5 >&2
    fi
done
printf '%s\n' "${summary[@]}"
exit $status
