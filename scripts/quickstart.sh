#!/usr/bin/env bash
# From a fresh clone to the first figure: install the dependencies, build, and run the
# built-in Figure-18 case into ./fig18 (pos_data, vel_data, simulation.csv, simulation.png).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/beamrider simulate --out fig18
echo "quickstart: done; see fig18/simulation.png"
