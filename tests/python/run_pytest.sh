#!/usr/bin/env bash
# Runs the Python package's tests with an interpreter that has cffi, NumPy and pytest (Debian's
# python3 first); exit 77 (skipped) when there is none.
# usage: run_pytest.sh BUILD_DIR CLI REFERENCE
set -euo pipefail
build=$1
here=$(cd "$(dirname "$0")" && pwd)
python=""
for candidate in ${BR_PYTHON:-} /usr/bin/python3 python3; do
  if "$candidate" -c "import cffi, numpy, pytest" 2>/dev/null; then
    python=$candidate
    break
  fi
done
if [ -z "$python" ]; then
  echo "python tests skipped: no python3 with cffi, numpy and pytest (scripts/install-deps.sh installs them)"
  exit 77
fi
export PYTHONPATH="$build/python"
export BEAMRIDER_CLI=$2 BEAMRIDER_REFERENCE=$3
export MPLBACKEND=Agg OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} PYTHONDONTWRITEBYTECODE=1
cd "$here"
exec "$python" -m pytest -q -p no:cacheprovider "$here"
