"""beamrider.mission and mission_sweep: the 1-D calculator (br_mission_run) against its closed
forms (docs/mission.md), K18's optimal sail as beamrider computes it, and its errors."""
import math

import numpy as np
import pytest

import beamrider as br

C = 299792458.0
SAIL = dict(sail_mass=1e-3, sail_size=4, power=1e10, wavelength=1.064e-6)


def test_constant_beam_closed_forms():
    """A perfect mirror under constant power from rest: a0 = 2P/(mc); at every row
    t = (c/a0)(u^3+3u-4)/6, tau = (c/a0)(u^2-1)/2, x = (c^2/a0)(u-1)^2(u+2)/6, u =
    sqrt((1+beta)/(1-beta)); 1e-9 (the C test asks it, measures 5e-13)."""
    m = br.mission(beam="constant", end=("beta", 0.2), **SAIL)
    assert m.a0 == pytest.approx(2 * 1e10 / (1e-3 * C), rel=1e-14)
    assert m.ending == "at limit" and m.beta_final == pytest.approx(0.2, rel=1e-12)
    b = m.beta[1:]
    u = np.sqrt((1 + b) / (1 - b))
    T = C / m.a0
    assert np.allclose(m.t[1:], T * (u ** 3 + 3 * u - 4) / 6, rtol=1e-9, atol=0)
    assert np.allclose(m.tau[1:], T * (u ** 2 - 1) / 2, rtol=1e-9, atol=0)
    assert np.allclose(m.x[1:], C * T * (u - 1) ** 2 * (u + 2) / 6, rtol=1e-9, atol=0)
    # at 0.2c, t = 0.12595 m c^2 / P (K18 2.1 prints 0.126)
    assert m.end.t == pytest.approx(0.12595 * 1e-3 * C ** 2 / 1e10, rel=1e-4)
    # the thrust is (2P/c)(1-beta)/(1+beta) at every row
    assert np.allclose(m.thrust, 2e10 / C * (1 - m.beta) / (1 + m.beta), rtol=1e-12)
    assert np.all(m.power_on_sail == 1e10)
    assert m.at_l0 is None or m.l0 == 0
    assert "at limit" in repr(m)


def test_classical_run():
    """classical: v = a0 t, x = a0 t^2 / 2, tau = t (1e-12: laws the integrator holds to its
    tolerance; tau and t integrated apart, 1e-13)"""
    m = br.mission(beam="constant", end=("time", 100.0), classical=True, **SAIL)
    assert m.end.t == pytest.approx(100.0, rel=1e-13)
    assert np.allclose(m.beta * C, m.a0 * m.t, rtol=1e-12, atol=1e-9)
    assert np.allclose(m.x, m.a0 * m.t ** 2 / 2, rtol=1e-12, atol=1e-6)
    assert np.allclose(m.tau, m.t, rtol=1e-13, atol=0) and np.all(m.gamma == 1)


def test_capture_beam_work_and_l0():
    """The capture beam: L0 = d D/(2 lambda alpha); all of P out to L0, P (L0/x)^2 beyond, so
    the work to the end is 2 L0 per unit of the near-field force and the final speed solves
    (u-1)^2(u+2) = 12 a0 L0/c^2 (settled to 1e-12: 1e-9 here)."""
    m = br.mission(array_size=1e4, alpha=1.22, **SAIL)
    assert m.l0 == pytest.approx(1e4 * 4 / (2 * 1.064e-6 * 1.22), rel=1e-14)
    assert m.at_l0 is not None and m.at_l0.x == pytest.approx(m.l0, rel=1e-12)
    assert m.ending == "settled" and m.params["beam"] == "capture"
    k = 12 * m.a0 * m.l0 / C ** 2
    u = np.roots([1, 0, -3, 2 - k])
    u = max(r.real for r in u if abs(r.imag) < 1e-12 and r.real > 1)
    assert m.beta_final == pytest.approx((u * u - 1) / (u * u + 1), rel=1e-9)
    # beyond L0 the power on the sail falls as (L0/x)^2
    far = m.x > 2 * m.l0
    assert np.allclose(m.power_on_sail[far], 1e10 * (m.l0 / m.x[far]) ** 2, rtol=1e-12)


def test_laser_off_coasts():
    """laser_off at 100 s: the speed at that moment is the final one (nothing more pushes)"""
    m = br.mission(beam="constant", laser_off=("time", 100.0), end=("time", 200.0), **SAIL)
    assert m.at_off is not None and m.at_off.t == pytest.approx(100.0, rel=1e-12)
    assert m.beta_final == pytest.approx(m.at_off.beta, rel=1e-12)
    assert np.all(m.thrust[m.t > 100.0 * (1 + 1e-9)] == 0)


def test_sweep_k18_optimal_sail():
    """K18's first row as docs/mission.md gives beamrider's numbers: 1 um of 1400 kg/m^3, 1 g
    payload, 100 GW from a 10 km square array at 1064 nm: D = 0.8452 m, t0 = 163.4 s, beta0 =
    0.1533, beta_max = 0.2071 (to their printed digits); a0 scales with the power."""
    s = br.mission_sweep([{"areal_density": 1400 * 1e-6, "optimal_size": True},
                          {"power": 1e11 / 2}],
                         payload_mass=1e-3, sail_mass=1e-3, sail_size=1, power=1e11,
                         wavelength=1.064e-6, array_size=1e4)
    assert len(s) == 2
    assert s.sail_size[0] == pytest.approx(0.8452, abs=5e-5)
    assert s.sail_mass[0] == pytest.approx(1e-3, rel=1e-12)  # the payload's
    r = s.results[0]
    assert r.at_l0.t == pytest.approx(163.4, abs=0.05)
    assert r.at_l0.beta == pytest.approx(0.1533, abs=5e-5)
    assert s.beta_final[0] == pytest.approx(0.2071, abs=5e-5)
    assert s.a0[1] == pytest.approx(s.a0[0] / 2 * (2e-3 / 2e-3), rel=1e-12)
    assert "2 points" in repr(s)


@pytest.mark.parametrize("kwargs, field", [
    ({"power": None}, "power"), ({"power": 0}, "power"), ({"power": "lots"}, "power"),
    ({"reflectance": 2}, "reflectance"), ({"beam": "laser"}, "beam"),
    ({"end": ("speed", 0.1)}, "end"), ({"end": ("beta", 1.5)}, "end"),
    ({"laser_off": 5}, "laser_off"), ({"sail_size": -1}, "sail_size"),
    ({"tolerance": 1}, "tolerance")])
def test_bad_input_names_the_argument(kwargs, field):
    values = dict(SAIL, array_size=1e4)
    values.update(kwargs)
    values = {k: v for k, v in values.items() if v is not None}
    with pytest.raises(br.InputError) as e:
        br.mission(**values)
    assert e.value.field == field


def test_rows_off_and_pandas():
    m = br.mission(beam="constant", end=("beta", 0.01), rows=False, **SAIL)
    assert len(m) == 0 and m.beta_final == pytest.approx(0.01, rel=1e-12)
    pytest.importorskip("pandas")
    df = br.mission(beam="constant", end=("beta", 0.01), **SAIL).to_pandas()
    assert df.index.name == "t" and "power_on_sail" in df.columns


def test_ramp_closed_form():
    """A linear or smooth ramp over T: (u^3 + 3u - 4) / 6 = a0 T / (2c) at its end, u = e^phi
    (its 1e-13 a step: 1e-12)."""
    for smooth in (False, True):
        m = br.mission(beam="constant", end=("time", 50.0), ramp_time=50.0, ramp_smooth=smooth,
                       **SAIL)
        g = m.a0 * 50.0 / (2 * 299792458.0)
        u = math.sqrt((1 + m.beta_final) / (1 - m.beta_final))
        assert abs((u**3 + 3 * u - 4) / 6 / g - 1) < 1e-12
