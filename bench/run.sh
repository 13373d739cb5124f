#!/usr/bin/env bash
# Runs the benchmarks and prints their figures. Not part of the test suite: timings on shared
# machines are noisy, so compare figures only within one run of this script.
# usage: bench/run.sh [BUILD_DIR=build]
set -euo pipefail
build=${1:-build}
cmake --build "$build" --target bench_kernel bench_fig18 bench_sweep > /dev/null
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores"
echo "kernel build flags: see CMakeLists.txt (BR_KERNEL_FLAGS); BR_NATIVE=$(grep -m1 BR_NATIVE "$build/CMakeCache.txt" | cut -d= -f2)"
echo
echo "== radiation force kernel (ns per element evaluation) =="
for n in 10 25 50 100; do "$build/bench/bench_kernel" "$n" $((20000 * 625 / (n * n) + 200)); done
echo
echo "== whole runs =="
"$build/bench/bench_fig18" 5
"$build/bench/bench_sweep" 101
