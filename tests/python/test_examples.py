"""The three example scripts, quickly: each runs and writes a PNG figure."""
import os
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib")

import beamrider as br
from conftest import SOURCE


@pytest.mark.parametrize("script", ["simulate_fig18.py", "sweep_span.py", "basin_map.py"])
def test_example_writes_its_figure(script, tmp_path):
    out = tmp_path / (script[:-3] + ".png")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(br.__file__)),
               MPLBACKEND="Agg")
    subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", script),
                    "--quick", "--out", str(out)], check=True, capture_output=True,
                   cwd=tmp_path, env=env)
    with open(out, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    # a figure with axes and curves is far larger than an empty canvas
    assert out.stat().st_size > 10000
