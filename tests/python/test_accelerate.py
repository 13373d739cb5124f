"""beamrider.accelerate: the acceleration run of `beamrider accelerate` in memory, against the
law a perfect mirror follows from rest, the command line's flight.csv, and its errors."""
import math

import numpy as np
import pytest

import beamrider as br
from conftest import read_csv

C = 299792458.0


def _case(**values):
    # the CLI test's sail: laser-gaussian at 100 GW (power in MW), started on the axis
    return br.Params.case("laser-gaussian", **({"power": 1e5, "x0": 0, "y0": 0} | values))


def _t_over_tau(beta):
    u = np.sqrt((1 + beta) / (1 - beta))
    return (u ** 3 + 3 * u - 4) / (3 * (u ** 2 - 1))


def test_lab_over_proper_time_from_rest():
    """A flat mirror square on in a collimated beam from rest: t / tau = (u^3 + 3u - 4) /
    (3 (u^2 - 1)) whatever a0 is (docs/beams.md); 1e-8, the CLI test's bound (rk8pd at the
    case's tolerance over ~1e4 steps). The end's speed is bisected to 1e-12."""
    f = br.accelerate(_case(), to_beta=0.005)
    assert f.ok and f.status == "end reached" and f.criterion == "beta"
    assert abs(f.beta[-1] / 0.005 - 1) < 1e-12
    assert f.time[0] == 0 and f.beta[0] == 0 and f.relativity
    late = f.beta > 1e-4  # (near rest both times are ~0 and the ratio is 1 to rounding)
    assert np.all(np.abs(f.time[late] / f.proper_time[late] / _t_over_tau(f.beta[late]) - 1)
                  < 1e-8)
    # gamma is beta's, and the tilt and offset stay at rounding's level on the axis
    assert np.allclose(f.gamma, 1 / np.sqrt(1 - f.beta ** 2), rtol=1e-14, atol=0)
    assert f.offset_max < 1e-9 and f.tilt_max < 1e-9
    assert f.state.shape == (len(f), 13)
    # the CLI's rule for the rows: 1.3 beta c / a0 / 1000 = 0.031 s, rounded down to 0.02
    assert f.every == br._flight.default_every(f.a0, to_beta=0.005) == 0.02
    assert np.allclose(np.diff(f.proper_time[:-1]), 0.02, rtol=1e-9)
    assert "end reached (beta)" in repr(f)


def test_last_row_agrees_with_the_cli(cli):
    """The same calls as `beamrider accelerate`: the rows of flight.csv, its last one to its
    10 printed digits (the numbers are the same doubles, so 1e-9)."""
    cli("accelerate", "--case", "laser-gaussian", "--set", "power=100GW", "--set", "x0=0",
        "--set", "y0=0", "--to-beta", "0.005", "--no-plot", "--out", "a", "--quiet")
    header, rows = read_csv(cli.dir / "a" / "flight.csv")
    f = br.accelerate(_case(), to_beta=0.005)
    assert len(rows) == len(f)
    last = dict(zip(header, (float(v) for v in rows[-1])))
    for name in br.FLIGHT_COLUMNS:
        csv = br._flight._FLIGHT_CSV[br.FLIGHT_COLUMNS.index(name)]
        want, got = last[csv], getattr(f, name)[-1]
        assert got == pytest.approx(want, rel=1e-9, abs=1e-22), csv
    assert f.state[-1, 0] == pytest.approx(last["x_m"], rel=1e-9, abs=1e-22)


def test_classical_and_the_cases_relativity():
    """relativity=False: gamma 1 and tau = t in every row (as the CLI's --set relativity=0, to
    its 10 printed digits; here 1e-12, the two clocks integrated apart); to a distance, the last
    row at it."""
    f = br.accelerate(_case(), to_distance=1e6, relativity=False)
    assert f.criterion == "distance" and not f.relativity
    assert np.all(f.gamma == 1) and np.allclose(f.proper_time, f.time, rtol=1e-12, atol=0)
    assert f.distance[-1] == pytest.approx(1e6, rel=1e-12)
    # classically from rest in a collimated beam: x = a0 t^2 / 2 (the thrust constant), 1e-8
    assert f.distance[-1] == pytest.approx(f.a0 * f.time[-1] ** 2 / 2, rel=1e-8)
    # relativity=None keeps the case's (laser-gaussian's is 0: classical)
    g = br.accelerate(_case(), to_time=1.0, relativity=None)
    assert g.relativity == bool(_case()["relativity"])
    assert g.criterion == "time" and g.time[-1] == pytest.approx(1.0, rel=1e-12)


def test_overheated_is_a_status():
    """A 99 % mirror with emissivities 0.1 in 100 GW is far above 300 K from the first row:
    status "overheated" by max_temperature, the rows up to then kept (as the CLI's status 3)."""
    f = br.accelerate(_case(reflectivity=0.99, emissivity_front=0.1, emissivity_back=0.1,
                            max_temperature=300), to_beta=0.005)
    assert f.status == "overheated" and f.criterion == "max_temperature" and not f.ok
    assert f.temperature[0] > 300 and f.peak_temperature >= f.temperature[0]
    assert len(f) >= 1


def test_progress_default_end_and_stop():
    """No end: 0.2c, as the CLI; progress comes in the first end's quantity (beta, of 0.2);
    True stops the run with status interrupted and the rows so far."""
    seen = []

    def progress(done, total):
        seen.append((done, total))
        return len(seen) >= 3

    f = br.accelerate(_case(), progress=progress)
    assert seen and all(total == 0.2 for _, total in seen)
    assert f.status == "interrupted" and f.criterion == "interrupted"
    assert 0 < f.beta[-1] < 0.2


def test_keyboard_interrupt_keeps_the_rows():
    def progress(done, total):
        raise KeyboardInterrupt

    with pytest.raises(br.Interrupted) as e:
        br.accelerate(_case(), to_beta=0.005, progress=progress)
    assert isinstance(e.value.result, br.Flight) and len(e.value.result) >= 1


@pytest.mark.parametrize("kwargs, field", [
    ({"to_beta": 1.0}, "to_beta"), ({"to_beta": 1.5}, "to_beta"), ({"to_beta": -0.1}, "to_beta"),
    ({"to_distance": 0}, "to_distance"), ({"to_time": math.nan}, "to_time"),
    ({"every": -1}, "every")])
def test_bad_ends_name_the_argument(kwargs, field):
    with pytest.raises(br.InputError) as e:
        br.accelerate(_case(), **kwargs)
    assert e.value.field == field


def test_no_power_is_an_input_error():
    """free flight has no weight to trim the power to: the library names `power`"""
    with pytest.raises(br.InputError) as e:
        br.accelerate(_case(power=0), to_beta=0.001)
    assert e.value.field == "power"
    with pytest.raises(TypeError):
        br.accelerate(br.Model(_case()), to_beta=0.001)


def test_to_pandas():
    pytest.importorskip("pandas")
    f = br.accelerate(_case(), to_beta=0.001)
    df = f.to_pandas()
    assert df.index.name == "time_s" and len(df) == len(f)
    assert list(df.columns[:3]) == ["proper_time_s", "beta", "gamma"]
    assert df["x_m"].iloc[-1] == f.state[-1, 0]
    assert f["tilt_deg"] is f.tilt


def test_laser_off_coasts():
    """The laser off at a speed (laser_off_beta), on to a lab time: Flight.laser_off says where;
    the rows after it keep that speed to the bit and carry no thrust."""
    p = _case(laser_off_beta=2e-5)
    f = br.accelerate(p, to_time=0.2)
    assert f.ok and f.laser_off is not None and abs(f.laser_off[2] / 2e-5 - 1) < 1e-12
    after = f.time >= f.laser_off[0]
    assert after.sum() > 100 and np.all(f.beta[after] == f.beta[after][0])
    assert np.all(f.thrust[after] == 0)
