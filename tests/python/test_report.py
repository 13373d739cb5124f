"""The reproduce report's numbers from Python: the decay fit, the envelope, the memo's table
and the searches, against the library's other calls and the report's laws."""
import math

import numpy as np

import beamrider as br


def test_decay_fit_recovers_the_rate():
    # exp(-t/tau) cos(w t), sampled on its peaks: the time constant to rounding
    tau, w, z0, per = 2.3, 2 * math.pi * 1.7, -0.31, 64
    tp = math.atan(-1 / (w * tau)) / w + 2 * math.pi / w
    t = tp + (np.arange(40 * per) - per) * (2 * math.pi / w / per)
    z = z0 + np.exp(-t / tau) * np.cos(w * t)
    assert abs(br.decay_time(t, z, z0) - tau) < 1e-10 * tau
    assert abs(br.log_slope(t, 3 * np.exp(-t / tau)) + 1 / tau) < 1e-12 / tau
    assert math.isnan(br.decay_time(t[:2 * per], z[:2 * per], z0))


def test_envelope_of_a_simulation():
    sim = br.simulate(br.Params.case("fig18", final_time=2))
    e = br.envelope(sim["refl_x_m"], sim["refl_y_m"], sim["refl_z_m"], sim["tilt_deg"])
    assert e["x_max"] == np.abs(sim["refl_x_m"]).max()
    assert e["z_min"] == sim["refl_z_m"].min() and e["z_max"] == sim["refl_z_m"].max()
    assert e["tilt_max"] == sim["tilt_deg"].max()


def test_memo_numbers_are_the_models():
    rows = br.memo_numbers()
    assert len(rows) == 16
    p = br.Params.case("fig18")
    p.use_memo_numerics()
    m = br.Model(p)
    power = rows[0]
    assert power["beamrider"] == m.power * 1e-6 and power["text"] == "663"
    assert rows[1]["beamrider"] == m.mass * 1e3
    assert rows[3]["exact_area"] > rows[3]["beamrider"]
    # the 34 cm case's eigenvalues agree with the memo's printed digits, the spans are NaN
    assert rows[8]["agrees"] and rows[9]["agrees"] and rows[7]["beamrider"] == 7
    assert math.isnan(rows[12]["beamrider"]) and not rows[12]["agrees"]
    assert br.memo_agrees(12, 0.212, 0.001) and not br.memo_agrees(12, 0.2121, 0.001)


def test_searches_find_their_edges():
    # the spherical cap's mast length where the verdict turns, bisected: unstable below
    cap = dict(shape="sphere", curvature_radius=0.3, beam="gaussian", beam_waist=0.05,
               frame="free", power="1")
    edge = br.verdict_edge(br.Params(**cap), "mast_length", 0.15, 0.6, 14)
    res = 0.45 / 2 ** 14
    assert not br.linearize(br.Params(mast_length=edge - res, **cap)).stable
    assert br.linearize(br.Params(mast_length=edge + res, **cap)).stable
    # a flat mast-less sail has no threshold spin
    flat = br.Params(mast="none", height=0, beam="gaussian", beam_waist=0.11)
    assert br.spin_threshold(flat, 0, 200000, 4) is None
    # the light sail's basin: a positive distance below the bound radius
    p = br.Params.case("laser-gaussian", gauss_radial=6, gauss_angular=24, tolerance=1e-8)
    b = br.basin_edge(p, 0.25 * 0.11, 3)
    assert b is not None and 0 < b < br.Model(p).bounds[0]
