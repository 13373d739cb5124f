#!/usr/bin/env bash
# From a fresh clone to the first figure: install the dependencies, build, and run the
# built-in Figure-18 case into ./fig18 (pos_data, vel_data, simulation.csv, simulation.png).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/beamrider simulate --out fig18
# the Python package, built into build/python: importable with PYTHONPATH (docs/python.md)
PYTHONPATH="$PWD/build/python" /usr/bin/python3 -c "import beamrider"
echo "quickstart: done; see fig18/simulation.png"
echo "quickstart: for Python: export PYTHONPATH=$PWD/build/python (docs/python.md)"
