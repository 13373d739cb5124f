import os
import subprocess

import pytest

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture
def cli(tmp_path):
    """Run the command-line program; returns its CompletedProcess."""
    exe = os.environ.get("BEAMRIDER_CLI", os.path.join(SOURCE, "build", "beamrider"))

    def run(*args, check=True):
        r = subprocess.run([exe, *args], cwd=tmp_path, capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError(f"beamrider {' '.join(args)}: {r.returncode}\n{r.stderr}")
        return r
    run.dir = tmp_path
    return run


@pytest.fixture
def reference():
    return os.environ.get("BEAMRIDER_REFERENCE",
                          os.path.join(SOURCE, "build", "tests", "python_reference"))


def read_csv(path):
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
        rows = [line.rstrip("\n").split(",") for line in f]
    return header, rows
