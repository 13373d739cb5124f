"""The reproduce report's numbers: the memo's printed numbers beside beamrider's, the decay fit
and envelope of a run's series, and the searches of the studies beyond the memo, each one call
into the library."""
import math

import numpy as np

from ._errors import error_from, Interrupted
from ._ffi import ffi, lib
from ._params import Params
from ._run import Control


def _array(x):
    a = np.ascontiguousarray(x, dtype=np.float64)
    return a, ffi.cast("const double *", ffi.from_buffer(a))


def log_slope(t, y):
    """The least-squares slope of log y against t over the points with y > 0 (NaN with fewer
    than three)."""
    ta, tp = _array(t)
    ya, yp = _array(y)
    if ta.shape != ya.shape:
        raise ValueError("log_slope: t and y of one length")
    return lib.br_log_slope(tp, yp, len(ta))


def decay_time(t, z, z0=0.0, t_from=0.0):
    """The time constant (s) of an oscillation z(t) decaying about z0, from its upward peaks
    from t_from on (NaN with fewer than three): as the reproduce report's slider run, which
    takes a simulation's t and cm_z_m about the vehicle's trim height, from 2 s."""
    ta, tp = _array(t)
    za, zp = _array(z)
    if ta.shape != za.shape:
        raise ValueError("decay_time: t and z of one length")
    return lib.br_series_decay_time(tp, zp, len(ta), float(z0), float(t_from))


def envelope(x, y, z, tilt):
    """The largest |x|, |y|, the range of z and the largest tilt of a run's samples, as a dict
    (x_max, y_max, z_min, z_max, tilt_max)."""
    arrays = [_array(v) for v in (x, y, z, tilt)]
    n = len(arrays[0][0])
    if any(len(a) != n for a, _ in arrays):
        raise ValueError("envelope: four series of one length")
    e = ffi.new("struct br_envelope *")
    lib.br_series_envelope(*(p for _, p in arrays), n, e)
    return {k: getattr(e, k) for k in ("x_max", "y_max", "z_min", "z_max", "tilt_max")}


def memo_numbers():
    """Every number the memo prints, beside beamrider's value with the memo's numerics: a list
    of dicts (quantity, memo, text, half_digit, beamrider, agrees). The span windows come from
    sweeps and are NaN here (agrees False); `exact_area` and `hop_linearized` ride along on
    the area's and the estimate's rows."""
    mv = ffi.new("struct br_memo_values *")
    err = ffi.new("struct br_error *")
    st = lib.br_memo_values(mv, err)
    if st:
        raise error_from(st, err)
    rows = []
    for i in range(lib.BR_MEMO_COUNT):
        q = lib.br_memo_number(i)
        ours = mv.value[i]
        row = {"quantity": ffi.string(q.quantity).decode(), "memo": q.value,
               "text": ffi.string(q.text).decode(), "half_digit": q.half_digit,
               "beamrider": ours, "agrees": bool(lib.br_memo_agrees(i, ours, 0.0))}
        if i == lib.BR_MEMO_AREA:
            row["exact_area"] = mv.exact_area
        if i == lib.BR_MEMO_HOP_ESTIMATE:
            row["hop_linearized"] = mv.hop_linearized
        rows.append(row)
    return rows


def memo_agrees(index, ours, tol=0.0):
    """Whether `ours` agrees with the memo's number `index` (a row of memo_numbers): within
    half a unit of its last printed digit or within tol (a sweep step)."""
    if not 0 <= index < lib.BR_MEMO_COUNT:
        raise IndexError("memo_agrees: no such memo number")
    return bool(lib.br_memo_agrees(index, float(ours), float(tol)))


def _search(params, call, progress):
    """run call(hooks, out, err) with Ctrl-C wired to the hooks' cancel flag and
    `progress(done, total)` to their progress"""
    if not isinstance(params, Params):
        raise TypeError("a beamrider.Params")
    control = Control(progress)
    hooks = ffi.new("struct br_hooks *", control.hooks())
    out = ffi.new("double *")
    err = ffi.new("struct br_error *")
    st = control.run(lambda: call(hooks, out, err))
    control.raise_pending()
    if control.keyboard:
        raise Interrupted(None)
    if st:
        raise error_from(st, err, params._provenance)
    return out[0]


def spin_threshold(params, lo, hi, halvings=8, progress=None):
    """The lowest spin (deg/s) from which the Floquet test finds `params` not unstable,
    bisected `halvings` times between lo (taken as unstable) and hi; None when hi is unstable
    too. `progress(done, total)` in halvings; True stops it."""
    v = _search(params, lambda h, o, e: lib.br_spin_threshold(params._p, float(lo), float(hi),
                                                             int(halvings), h, o, e), progress)
    return None if math.isnan(v) else v


def verdict_edge(params, name, lo, hi, halvings=20, progress=None):
    """The value of parameter `name` where the linearisation's verdict stops being unstable,
    bisected `halvings` times between lo (unstable) and hi (not). `progress(done, total)` in
    halvings; True stops it."""
    return _search(params, lambda h, o, e: lib.br_verdict_edge(
        params._p, name.encode(), float(lo), float(hi), int(halvings), h, o, e), progress)


def basin_edge(params, step, halvings=8, progress=None):
    """The basin's edge along x, m: runs from (x, 0) stepped out by `step` from the axis to the
    first that leaves the bounds, then bisected; None when a run from the axis leaves them.
    `progress(runs, 0)` as runs are made; True stops it."""
    from ._analysis import Model
    model = Model(params)
    v = _search(params, lambda h, o, e: lib.br_basin_edge_x(
        model._m, ffi.addressof(params._p[0], "initial"), float(step), int(halvings), h, o, e),
        progress)
    return None if math.isnan(v) else v
