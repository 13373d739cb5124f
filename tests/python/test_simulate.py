"""simulate: the same numbers as the C library and the command line, the rows' layout, the
GIL released during the call, and interruptions that stop the C loop."""
import os
import signal
import subprocess
import threading
import time
import warnings

import numpy as np
import pytest

import beamrider as br
from conftest import read_csv


def test_bit_for_bit_with_the_c_call(reference):
    # the same run from C (every double printed exactly) and from Python: equal to the last bit
    out = subprocess.run([reference, "fig18", "10"], capture_output=True, text=True,
                         check=True).stdout.splitlines()
    status, steps, rows = out[0].rsplit(" ", 2)
    sim = br.simulate(br.Params.case("fig18", final_time=10))
    assert sim.status == status and sim.steps == int(steps) and len(sim) == int(rows) == 101
    c = np.array([[float.fromhex(v) for v in line.split()] for line in out[1:]])
    py = np.hstack([sim.table.view(np.float64).reshape(len(sim), -1), sim.state])
    assert c.shape == py.shape
    assert np.array_equal(c, py)


def test_same_text_as_the_cli(cli):
    # simulation.csv holds %.15g: Python's values written so give the same text, and the
    # columns are the same, in the same order
    cli("simulate", "--case", "fig18", "--set", "final_time=10", "--no-plot", "--quiet",
        "--out", "run")
    header, rows = read_csv(cli.dir / "run" / "simulation.csv")
    sim = br.simulate(br.Params.case("fig18", final_time=10))
    assert tuple(header) == br.COLUMNS == sim.table.dtype.names
    assert len(rows) == len(sim)
    for i, row in enumerate(rows):
        assert row == ["%.15g" % v for v in sim.table[i]], f"row {i}"


def test_rows_and_physics():
    sim = br.simulate(br.Params.case("fig18", final_time=20))
    assert sim.ok and sim.criterion is None and sim.t_end == 20
    # the output interval of the case, 0.1 s, from 0 to the final time
    assert np.allclose(np.diff(sim.t), 0.1, atol=1e-12) and sim.t[0] == 0
    # the attitude quaternion stays a unit quaternion (renormalised each step)
    q = sim.state[:, 3:7]
    assert np.allclose(np.linalg.norm(q, axis=1), 1, atol=1e-12)
    # the tilt column is the angle of z_A from +Z in degrees: from the quaternion too
    q1, q2, q3, q4 = q.T
    tilt = np.degrees(np.arccos(np.clip(1 - 2 * (q1 ** 2 + q2 ** 2), -1, 1)))
    assert np.allclose(sim["tilt_deg"], tilt, atol=1e-6)
    assert sim["speed_m_s"] == pytest.approx(np.linalg.norm(sim.state[:, 7:10], axis=1))


def test_physical_outcome_is_a_status():
    # far off the axis the vehicle leaves the beam: a status, not an exception
    p = br.Params.case("fig18", final_time=20)
    p["x0"] = 0.2
    sim = br.simulate(p)
    assert sim.status != "ok" and sim.criterion and sim.t_end < 20


def test_the_gil_is_released():
    # while C integrates in another thread, this thread runs Python: with the GIL held it
    # could not count at all until the call returned
    p = br.Params.case("fig18", final_time=20).use_memo_numerics()
    done = []
    worker = threading.Thread(target=lambda: done.append(br.simulate(p)))
    worker.start()
    n = 0
    while worker.is_alive():
        n += 1
    worker.join()
    assert done and done[0].ok
    assert n > 10000, n


def test_progress_can_stop_the_run():
    calls = []

    def progress(t, tf):
        calls.append((t, tf))
        return t > 5  # stop

    sim = br.simulate(br.Params.case("fig18", final_time=50), progress=progress)
    assert sim.status == "interrupted" and sim.criterion == "interrupted"
    assert 5 < sim.t_end < 50 and len(sim) < 501
    assert calls and all(tf == 50 for _, tf in calls)


@pytest.mark.parametrize("height,bounces", [(0.05, 1), (0.065, 1), (0.09, 1), (0.09, 2)])
def test_multiple_reflections_judged_as_the_cli(cli, height, bounces):
    sets = [f"height={height}", f"bounces={bounces}", "final_time=1"]
    r = cli("simulate", "--case", "fig18", "--no-plot", "--out", "run",
            *[a for s in sets for a in ("--set", s)], check=False)
    text = r.stdout + r.stderr
    said = [ln.split(":", 1)[1].split()[0] for ln in text.splitlines()
            if ln.startswith("multiple reflections: ")
            and not ln.startswith("multiple reflections: up to ")]
    sim = br.simulate(br.Params.case("fig18", height=height, bounces=bounces, final_time=1))
    # the CLI's words: none, traced, negligible, small, SIGNIFICANT
    assert said and said[0].lower() == sim.bounce["verdict"]


def test_the_library_warns_of_rows_that_alias_the_fastest_mode():
    # the Figure-18 vehicle's hop is near 1.1 Hz: rows a second apart cannot show it
    with pytest.warns(br.BeamriderWarning, match="alias.*output_dt=0.05"):
        br.simulate(br.Params.case("fig18", final_time=3, output_dt=1))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        br.simulate(br.Params.case("fig18", final_time=3, output_dt=0.05))


def test_keyboard_interrupt_in_a_callback():
    def progress(t, tf):
        if t > 2:
            raise KeyboardInterrupt

    with pytest.raises(br.Interrupted) as e:
        br.simulate(br.Params.case("fig18", final_time=50), progress=progress)
    assert isinstance(e.value, KeyboardInterrupt)
    assert e.value.result.status == "interrupted" and e.value.result.t_end < 50


def test_other_exceptions_in_a_callback_stop_and_propagate():
    def progress(t, tf):
        raise ValueError("from the callback")

    with pytest.raises(ValueError, match="from the callback"):
        br.simulate(br.Params.case("fig18", final_time=50), progress=progress)


def test_ctrl_c_stops_the_c_loop():
    # a run of about a second (the memo's numerics); SIGINT after 0.2 s stops it well before
    p = br.Params.case("fig18").use_memo_numerics()
    timer = threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(br.Interrupted) as e:
        br.simulate(p)
    wall = time.perf_counter() - t0
    assert e.value.result.status == "interrupted"
    assert e.value.result.t_end < 100
    assert wall < 0.2 + 0.5, wall


def test_ctrl_c_leaves_python_as_it_was():
    # after a call Python's own handler takes Ctrl-C again
    br.simulate(br.Params.case("fig18", final_time=1))
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(1)
    # a handler of the caller's own is not taken over: it sees Ctrl-C when the call returns,
    # and the run goes to its end
    seen = []
    old = signal.signal(signal.SIGINT, lambda sig, frame: seen.append(sig))
    try:
        timer = threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT))
        timer.start()
        sim = br.simulate(br.Params.case("fig18").use_memo_numerics())
        timer.join()
        time.sleep(0.05)
    finally:
        signal.signal(signal.SIGINT, old)
    assert sim.status == "ok" and seen == [signal.SIGINT]


def test_bad_start_is_an_input_error():
    p = br.Params.case("fig18")
    with pytest.raises(br.InputError) as e:
        p["z0"] = float("nan")
    assert e.value.field == "z0"
