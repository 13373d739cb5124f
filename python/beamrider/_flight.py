"""The newest runs: the acceleration run (free flight to a speed, a distance or a lab time), the
1-D mission calculator and its sweep, the atlas over a design space and the adaptive basin map.
Each is one call into the library, in memory (no file is written); results as NumPy arrays."""
import math

import numpy as np

from ._errors import InputError, check, error_from, made, Interrupted
from ._ffi import ffi, lib, BR_ATLAS_MAX_AXES, BR_BASIN_MAX_RAYS
from ._params import Params
from ._run import Control
from ._analysis import Model, DomainMap, status_name, _string, _threads, _fill_axes, _items
from . import _convenience as _conv

C = 299792458.0
_check = check  # (domain_adaptive's argument `check` is the command line's --check)

# the progress of the acceleration run, in its first end's quantity ("beta", "m" or "s"):
# (done, total) as floats
_AS_IS = (lambda unit, done, total: (done, total))


def _input_error(field, message):
    return InputError(lib.BR_ERR_INPUT, message, field)


def _positive(field, v):
    """v as a float above 0 (None stays None), else InputError naming `field`."""
    if v is None:
        return None
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise _input_error(field, f"{field}: expected a positive number, got {v!r}") from None
    if not (math.isfinite(x) and x > 0):
        raise _input_error(field, f"{field}: expected a positive number, got {v!r}")
    return x


def _round_interval(x):
    """1, 2 or 5 times a power of ten near x (the command line's rule)"""
    p = 10.0 ** math.floor(math.log10(x))
    f = x / p
    return (1 if f < 2 else 2 if f < 5 else 5) * p


def default_every(a0, to_beta=None, to_distance=None, to_time=None):
    """The command line's interval between rows of an acceleration run: about a thousand rows to
    the nearest end from the start's acceleration a0 (m/s^2), rounded to 1, 2 or 5 times a
    power of ten (s of proper time)."""
    t = math.inf
    if to_beta:
        t = min(t, 1.3 * to_beta * C / a0)
    if to_distance:
        t = min(t, math.sqrt(2 * to_distance / a0))
    if to_time:
        t = min(t, to_time)
    return _round_interval(t / 1000.0)


# a row of flight.csv (the first eleven columns; tilt in degrees)
FLIGHT_COLUMNS = ("time", "proper_time", "beta", "gamma", "distance", "thrust", "incident",
                  "absorbed", "offset", "tilt", "temperature")
_FLIGHT_CSV = ("time_s", "proper_time_s", "beta", "gamma", "distance_m", "thrust_N",
               "incident_W", "absorbed_W", "offset_m", "tilt_deg", "temperature_K")


class Flight:
    """An acceleration run (accelerate()): arrays over its rows, a row every `every` s of proper
    time (the start and the end included): `time` (s, lab), `proper_time` (s, the sail's),
    `beta`, `gamma`, `distance` (m along the beam's axis), `thrust` (N), `incident` and
    `absorbed` (W, in the elements' frames), `offset` (m, the reflector from the beam's axis),
    `tilt` (deg), `temperature` (K, the hottest element's; 0 without emissivities) and `state`
    (rows x n, the vehicle in the frame moving with it: position, quaternion, velocity, rate,
    joints). `status` ("end reached", "fell over", "left the beam", "overheated", "stalled",
    ...), `criterion` (what ended it: "beta", "distance", "time", "bound_tilt",
    "bound_radius", "max_temperature", ...), `peak_temperature` (K) with `peak_time` (s) and
    `peak_distance` (m), `offset_max` (m), `tilt_max` (deg), `steps`, `a0` (m/s^2, the start's
    acceleration), `every` (s), `relativity`; `laser_off`, (lab time s, distance m, beta)
    where the laser went off, or None."""

    columns = FLIGHT_COLUMNS

    def __init__(self, rows, states, report, a0, every, relativity):
        data = np.array(rows, dtype=float).reshape(-1, len(FLIGHT_COLUMNS))
        for k, name in enumerate(FLIGHT_COLUMNS):
            setattr(self, name, data[:, k].copy())
        self.tilt = np.degrees(self.tilt)
        self.state = np.array(states, dtype=float)
        self.status_code = int(report.status)
        self.status = ("end reached" if report.status == lib.BR_OK
                       else status_name(report.status))
        self.criterion = _string(report.criterion)
        self.peak_temperature = report.peak_temperature
        self.peak_time, self.peak_distance = report.peak_time, report.peak_distance
        self.offset_max = report.offset_max
        self.tilt_max = math.degrees(report.tilt_max)
        self.steps = report.steps
        self.a0, self.every, self.relativity = a0, every, relativity
        # where the laser went off (laser_off_time, laser_off_distance, laser_off_beta): lab
        # time s, distance m, beta; None when it did not
        off = report.at_off
        self.laser_off = ((off.time, off.distance, off.beta) if report.laser_went_off
                          else None)

    @property
    def ok(self):
        """True when the run reached its end."""
        return self.status_code == lib.BR_OK

    def __len__(self):
        return len(self.time)

    def __getitem__(self, name):
        """A column by its name here ("beta") or in flight.csv ("beta", "tilt_deg", ...)."""
        if name in _FLIGHT_CSV:
            name = FLIGHT_COLUMNS[_FLIGHT_CSV.index(name)]
        if name not in FLIGHT_COLUMNS:
            raise KeyError(name)
        return getattr(self, name)

    def to_pandas(self):
        """The rows as a pandas DataFrame with flight.csv's columns (x, y, vx, vy from the
        state), indexed by time_s (pandas must be installed)."""
        pd = _conv._pandas()
        cols = {csv: getattr(self, name) for name, csv in zip(FLIGHT_COLUMNS, _FLIGHT_CSV)}
        if self.state.size:
            for k, name in enumerate(("x_m", "y_m")):
                cols[name] = self.state[:, k]
            for k, name in enumerate(("vx_m_s", "vy_m_s")):
                cols[name] = self.state[:, 7 + k]
        return pd.DataFrame(cols).set_index("time_s")

    def __repr__(self):
        end = (f"{self.time[-1]:.6g} s, {self.distance[-1]:.6g} m, beta {self.beta[-1]:.6g}"
               if len(self) else "no rows")
        return (f"Flight({len(self)} rows, {self.status}"
                f"{' (' + self.criterion + ')' if self.criterion else ''}, {end}, "
                f"{'relativistic' if self.relativity else 'classical'}, a0 {self.a0:.6g} m/s^2, "
                f"offset max {self.offset_max:.3g} m, tilt max {self.tilt_max:.3g} deg)")


def accelerate(params, to_beta=None, to_distance=None, to_time=None, every=None,
               relativity=True, progress=None):
    """The acceleration run of `beamrider accelerate`: the vehicle in free flight (frame=free;
    the case's transmitted power) from the case's initial state, at rest in a frame moving
    along the beam at the case's beta, until the first end it reaches - a speed `to_beta`
    (fraction of c, below 1), a distance `to_distance` (m) or a lab time `to_time` (s); 0.2c
    when none is given - or until it falls over, leaves the beam or passes max_temperature.
    `every`: proper time between rows, s (default about 1000 rows to the nearest end, as the
    command line). `relativity`: True (the command line's default: Doppler and aberration on
    every element), False the classical run, None the case's own `relativity`.
    `progress(done, total)` in the first end's quantity; True stops the run (status
    "interrupted"). Ctrl-C raises beamrider.Interrupted whose `result` holds the rows so far.
    Physical outcomes are the result's `status`, not exceptions: a Flight."""
    progress = _conv.resolve_progress(progress, "accelerate")
    if not isinstance(params, Params):
        raise TypeError("accelerate(params, ...): a beamrider.Params")
    to_beta = _positive("to_beta", to_beta)
    to_distance = _positive("to_distance", to_distance)
    to_time = _positive("to_time", to_time)
    every = _positive("every", every)
    if to_beta is not None and to_beta >= 1:
        raise _input_error("to_beta", f"to_beta: a speed below 1 (a fraction of c), got "
                                      f"{to_beta:g}")
    if to_beta is None and to_distance is None and to_time is None:
        to_beta = 0.2
    p = params.copy()
    p["frame"] = "free"
    if relativity is not None:
        p["relativity"] = 1 if relativity else 0
    model = Model(p)
    a0 = lib.br_model_acceleration(model._m)
    if not (a0 > 0 and math.isfinite(a0)):
        raise _input_error("power", f"power: the beam gives the sail no acceleration at the "
                                    f"start (a0 = {a0:g} m/s^2; power {p['power']!r} MW)")
    if every is None:
        every = default_every(a0, to_beta, to_distance, to_time)
    end = ffi.new("struct br_flight_end *", {"beta": to_beta or 0.0,
                                             "distance": to_distance or 0.0,
                                             "time": to_time or 0.0})
    rows, states = [], []
    failure = []

    def sample(ctx, m, s):
        try:
            rows.append((s.time, s.proper_time, s.beta, s.gamma, s.distance, s.thrust,
                         s.incident, s.absorbed, s.offset, s.tilt, s.temperature))
            states.append(ffi.unpack(s.state.x, s.state.n))
            return 0
        except BaseException as e:  # noqa: B902 - raised again after the call
            failure.append(e)
            return 1

    cb = ffi.callback("int(*)(void *, const struct br_model *, const struct br_flight_sample *)",
                      sample)
    control = Control(progress, _AS_IS)
    obs = ffi.new("struct br_flight_observer *", {"ctx": ffi.NULL, "sample": cb,
                                                  "hooks": control.hooks()})
    start = model._state("initial")
    report = ffi.new("struct br_flight_report *")
    err = ffi.new("struct br_error *")
    st = control.run(lambda: lib.br_accelerate(model._m, start, end, every, obs, report, err))
    control.raise_pending()
    if failure:
        raise failure[0]
    if st != lib.BR_OK:
        raise model._error(st, err)
    result = Flight(rows, states, report, a0, every, bool(model._resolved.relativity))
    if control.keyboard:
        raise Interrupted(result)
    return result


# ---- the 1-D mission ------------------------------------------------------------------------

_BEAMS = {"capture": lib.BR_MISSION_CAPTURE, "constant": lib.BR_MISSION_CONSTANT,
          "gaussian": lib.BR_MISSION_GAUSSIAN}
_LIMITS = {"time": lib.BR_MISSION_TIME, "distance": lib.BR_MISSION_DISTANCE,
           "beta": lib.BR_MISSION_BETA}
_ENDINGS = {lib.BR_MISSION_ENDED_AT_LIMIT: "at limit", lib.BR_MISSION_ENDED_SETTLED: "settled",
            lib.BR_MISSION_ENDED_SHORT: "short", lib.BR_MISSION_ENDED_FAR: "far"}
_NUMBERS = ("sail_mass", "payload_mass", "sail_size", "reflectance", "absorptance", "power",
            "wavelength", "array_size", "alpha", "waist", "m2", "settled", "max_distance",
            "tolerance", "ramp_time")
MISSION_COLUMNS = ("t", "x", "tau", "beta", "gamma", "thrust", "power_on_sail")


class MissionPoint(tuple):
    """Where the sail is at one instant: t (s, lab), x (m), tau (s, proper), beta, gamma."""
    __slots__ = ()
    _fields = ("t", "x", "tau", "beta", "gamma")

    def __new__(cls, pt):
        return tuple.__new__(cls, (pt.t, pt.x, pt.tau, pt.beta, pt.gamma))

    t = property(lambda self: self[0])
    x = property(lambda self: self[1])
    tau = property(lambda self: self[2])
    beta = property(lambda self: self[3])
    gamma = property(lambda self: self[4])

    def __repr__(self):
        return (f"MissionPoint(t={self.t:.6g} s, x={self.x:.6g} m, tau={self.tau:.6g} s, "
                f"beta={self.beta:.6g})")


def _mission_params(values):
    """A struct br_mission_params: br_mission_defaults with `values` (keywords) set."""
    mp = ffi.new("struct br_mission_params *")
    lib.br_mission_defaults(mp)
    for key, v in values.items():
        if v is None:
            continue
        if key in _NUMBERS:
            try:
                setattr(mp, key, float(v))
            except (TypeError, ValueError):
                raise _input_error(key, f"{key}: a number, got {v!r}") from None
        elif key in ("sail_disc", "classical", "ramp_smooth"):
            setattr(mp, key, 1 if v else 0)
        elif key == "beam":
            if v not in _BEAMS:
                raise _input_error("beam", f"beam: one of {', '.join(_BEAMS)}, got {v!r}")
            mp.beam = _BEAMS[v]
        elif key in ("laser_off", "end"):
            try:
                kind, at = v
            except (TypeError, ValueError):
                raise _input_error(key, f"{key}: (kind, value) with kind one of "
                                        f"{', '.join(_LIMITS)}, or None") from None
            if kind not in _LIMITS:
                raise _input_error(key, f"{key}: a kind of {', '.join(_LIMITS)}, got {kind!r}")
            setattr(mp, key, _LIMITS[kind])
            setattr(mp, key + "_at", float(at))
        else:
            raise TypeError(f"mission: no argument {key!r}")
    return mp


class Mission:
    """A 1-D mission run (mission()): `mass` (kg), `a0` (m/s^2, the acceleration from rest
    under P), `l0` (m, d D / (2 lambda alpha)), `at_l0` (a MissionPoint when the run passed L0,
    else None), `at_off` (where the laser went off, or None), `end` (the last point),
    `beta_final`, `ending` ("at limit", "settled", "short", "far"), `steps`, and the rows
    (every accepted step, the start, L0, the laser going off and the end) as arrays `t` (s),
    `x` (m), `tau` (s), `beta`, `gamma`, `thrust` (N), `power_on_sail` (W, lab frame);
    `params`, the inputs as the library took them."""

    columns = MISSION_COLUMNS

    def __init__(self, res, rows, params):
        self.mass, self.a0, self.l0 = res.mass, res.a0, res.l0
        self.at_l0 = MissionPoint(res.at_l0) if res.reached_l0 else None
        self.at_off = MissionPoint(res.at_off) if res.laser_went_off else None
        self.end = MissionPoint(res.end)
        self.beta_final = res.beta_final
        self.ending = _ENDINGS.get(res.ending, str(res.ending))
        self.steps = res.steps
        self.params = params
        data = np.array(rows, dtype=float).reshape(-1, len(MISSION_COLUMNS))
        for k, name in enumerate(MISSION_COLUMNS):
            setattr(self, name, data[:, k].copy())

    def __len__(self):
        return len(self.t)

    def to_pandas(self):
        """The rows as a pandas DataFrame indexed by t (pandas must be installed)."""
        pd = _conv._pandas()
        return pd.DataFrame({k: getattr(self, k) for k in MISSION_COLUMNS}).set_index("t")

    def __repr__(self):
        l0 = (f", at L0 {self.at_l0.t:.6g} s beta {self.at_l0.beta:.6g}"
              if self.at_l0 else "")
        return (f"Mission(a0 {self.a0:.6g} m/s^2, L0 {self.l0:.6g} m{l0}; end {self.ending} "
                f"at {self.end.t:.6g} s, {self.end.x:.6g} m, beta {self.beta_final:.6g}; "
                f"{len(self)} rows)")


def _params_dict(mp):
    out = {k: getattr(mp, k) for k in _NUMBERS}
    out["sail_disc"] = bool(mp.sail_disc)
    out["classical"] = bool(mp.classical)
    out["ramp_smooth"] = bool(mp.ramp_smooth)
    out["beam"] = {v: k for k, v in _BEAMS.items()}.get(mp.beam, mp.beam)
    for key in ("laser_off", "end"):
        kinds = {v: k for k, v in _LIMITS.items()}
        k = getattr(mp, key)
        out[key] = (kinds[k], getattr(mp, key + "_at")) if k in kinds else None
    out["sail_area"] = lib.br_mission_sail_area(mp)
    return out


def mission(sail_mass=None, payload_mass=None, sail_size=None, sail_disc=None,
            reflectance=None, absorptance=None, power=None, wavelength=None, array_size=None,
            alpha=None, beam=None, waist=None, m2=None, laser_off=None, end=None, settled=None,
            max_distance=None, classical=None, tolerance=None, ramp_time=None, ramp_smooth=None,
            rows=True, progress=None):
    """The 1-D mission calculator (br_mission_run, docs/mission.md): a sail of `sail_mass` +
    `payload_mass` kg and size `sail_size` m (a square's side, or a disc's diameter with
    `sail_disc`), `reflectance` R and `absorptance` A, held on the axis of a laser of `power`
    W at `wavelength` m, from rest; `beam` "capture" (all of P out to L0 = d D / (2 lambda
    alpha), (L0 / x)^2 beyond; `array_size` d m, `alpha` 1 square / 1.22 circular),
    "constant" (all of P everywhere: the closed forms) or "gaussian" (`waist` w0 m, `m2`).
    `laser_off` and `end`: None or (kind, value), kind "time" (s), "distance" (m) or "beta";
    end None runs to the asymptotic speed (`settled`, `max_distance`). `classical`: m dv/dt = F.
    `ramp_time` s: the power rising from 0 over that lab time, linearly or with `ramp_smooth`
    as P (1 - cos(pi t / T)) / 2.
    Unset arguments keep br_mission_defaults' (a perfect mirror, square array, capture beam,
    M^2 = 1, relativistic, tolerance 1e-13). `rows=False` keeps no rows. `progress(t, 0)` at
    every row; True stops the run (BeamriderError "interrupted"). Bad input raises InputError
    naming the argument. A Mission."""
    progress = _conv.resolve_progress(progress, "mission")
    values = dict(sail_mass=sail_mass, payload_mass=payload_mass, sail_size=sail_size,
                  sail_disc=sail_disc, reflectance=reflectance, absorptance=absorptance,
                  power=power, wavelength=wavelength, array_size=array_size, alpha=alpha,
                  beam=beam, waist=waist, m2=m2, laser_off=laser_off, end=end, settled=settled,
                  max_distance=max_distance, classical=classical, tolerance=tolerance,
                  ramp_time=ramp_time, ramp_smooth=ramp_smooth)
    mp = _mission_params(values)
    kept = []
    control = Control(progress, _AS_IS)

    def row(ctx, r):
        if rows:
            a = r.at
            kept.append((a.t, a.x, a.tau, a.beta, a.gamma, r.thrust, r.power_on_sail))
        if control.cancel[0]:
            return 1
        if control.progress is not None:
            control.report(r.at.t, 0.0)
        return 1 if control.cancel[0] else 0

    cb = ffi.callback("int(*)(void *, const struct br_mission_row *)", row)
    res = ffi.new("struct br_mission_result *")
    err = ffi.new("struct br_error *")
    st = control.run(lambda: lib.br_mission_run(mp, cb, ffi.NULL, res, err))
    control.raise_pending()
    if control.keyboard:
        raise Interrupted(None)
    _mission_check(st, err)
    return Mission(res, kept, _params_dict(mp))


# the members the library names that are half of one argument here: (kind, value)
_ARGUMENT = {"end_at": "end", "laser_off_at": "laser_off"}


def _mission_check(st, err):
    """check() with the field of a (kind, value) argument named as the argument"""
    if st != lib.BR_OK:
        e = error_from(st, err)
        e.field = _ARGUMENT.get(e.field, e.field)
        raise e


_SWEEP_KEYS = ("sail_size", "areal_density", "power", "payload_mass")


class MissionSweep:
    """A sweep of the 1-D mission (mission_sweep()): per point the inputs it ran with (arrays
    `sail_size` m, `sail_mass` kg, `payload_mass` kg, `power` W) and its result: `a0`, `l0`,
    `beta_final`, `t_end`, `x_end`, `tau_end`, `ending`, `steps`; `results`, a Mission (no
    rows) per point."""

    def __init__(self, used, out, n):
        self.results = [Mission(out[k], [], used[k]) for k in range(n)]
        for key in ("sail_size", "sail_mass", "payload_mass", "power"):
            setattr(self, key, np.array([u[key] for u in used]))
        self.a0 = np.array([out[k].a0 for k in range(n)])
        self.l0 = np.array([out[k].l0 for k in range(n)])
        self.beta_final = np.array([out[k].beta_final for k in range(n)])
        self.t_end = np.array([out[k].end.t for k in range(n)])
        self.x_end = np.array([out[k].end.x for k in range(n)])
        self.tau_end = np.array([out[k].end.tau for k in range(n)])
        self.ending = np.array([_ENDINGS.get(out[k].ending, "") for k in range(n)])
        self.steps = np.array([out[k].steps for k in range(n)])

    def __len__(self):
        return len(self.results)

    def to_pandas(self):
        """The points as a pandas DataFrame (pandas must be installed)."""
        pd = _conv._pandas()
        return pd.DataFrame({k: getattr(self, k) for k in (
            "sail_size", "sail_mass", "payload_mass", "power", "a0", "l0", "beta_final", "t_end",
            "x_end", "tau_end", "ending", "steps")})

    def __repr__(self):
        if not len(self):
            return "MissionSweep(0 points)"
        return (f"MissionSweep({len(self)} points, beta_final {self.beta_final.min():.6g} to "
                f"{self.beta_final.max():.6g})")


def mission_sweep(points, **base):
    """br_mission_run at each point of `points` in turn (br_mission_sweep), the base the
    keywords of mission(): each point a dict of some of sail_size (m), areal_density (kg/m^2:
    the sail's mass is it times the sail's area), power (W), payload_mass (kg) and
    optimal_size (True, with an areal density: the sail's size that makes its mass the
    payload's); the others keep the base's. A MissionSweep."""
    mp = _mission_params(base)
    points = list(points)
    n = len(points)
    pts = ffi.new("struct br_mission_sweep_point[]", max(n, 1))
    for k, pt in enumerate(points):
        unknown = set(pt) - set(_SWEEP_KEYS) - {"optimal_size"}
        if unknown:
            raise TypeError(f"mission_sweep: point {k}: no member {sorted(unknown)[0]!r} (of "
                            f"{', '.join(_SWEEP_KEYS)}, optimal_size)")
        for key in _SWEEP_KEYS:
            setattr(pts[k], key, float(pt[key]) if pt.get(key) is not None else math.nan)
        pts[k].optimal_size = 1 if pt.get("optimal_size") else 0
    err = ffi.new("struct br_error *")
    used = []
    for k in range(n):
        q = ffi.new("struct br_mission_params *")
        _mission_check(lib.br_mission_sweep_params(mp, pts + k, q, err), err)
        used.append(_params_dict(q))
    out = ffi.new("struct br_mission_result[]", max(n, 1))
    control = Control()
    _mission_check(control.run(lambda: lib.br_mission_sweep(mp, pts, n, out, err)), err)
    return MissionSweep(used, out, n)


# ---- the atlas ------------------------------------------------------------------------------

def _axis_values(name, spec):
    """An atlas axis's values: (from, to, step) a range as the command line's FROM:TO:STEP;
    a list or array the values themselves."""
    if isinstance(spec, tuple):
        if len(spec) != 3:
            raise _input_error(name, f"{name}: (from, to, step) or a list of values")
        lo, hi, step = (float(v) for v in spec)
        if not (step > 0 and math.isfinite(step) and hi >= lo):
            raise _input_error(name, f"{name}: from <= to and a step above 0")
        if (hi - lo) / step > 1e6:
            raise _input_error(name, f"{name}: more than a million values")
        a = ffi.new("struct br_sweep_axis *", {"name": ffi.NULL, "from": lo, "to": hi,
                                               "step": step})
        return lo + step * np.arange(lib.br_sweep_axis_count(a))
    values = np.asarray(spec, dtype=float).ravel()
    if values.size == 0:
        raise _input_error(name, f"{name}: no values")
    return values


class Atlas:
    """An atlas (atlas()): for every design of the grid (arrays of the grid's shape, [i1, i0]
    for two axes as a sweep's) `values` (one array per axis), `status` (words; "ok" where the
    design has a result), `reason` (why not), `power` (W, trimmed), `verdict`, `floquet` (the
    verdict is Floquet's), `growth` (1/s, largest growth rate), `decay` (1/s, slowest decay
    rate), `freq` ({"pendulum_low", "pendulum_high", "hopping"}, rad/s), `basin_min` and
    `basin_mean` (the rays' smallest and mean radius, the first plane parameter's unit; 0: no
    basin), `rays_open`, `runs`; `radius` (shape + (rays,)) each ray's radius, `ray_angle`
    (rad); `plane`, `reach`, `step`, `tol`; `horizon` (a dict of arrays over the designs
    whose rays ran again to twice the final time: "index" (flat, first axis fastest),
    "basin_min" (at T), "basin_min_2t" (at 2T), "changed", "radius_2t" (designs x rays))."""

    def __init__(self, names, counts, d, radius, total, nrays, rays, horizon):
        self.names = names
        shape = tuple(reversed(counts))
        self.shape = shape
        idx = range(total)
        self.values = [np.array([d[i].value[a] for i in idx]).reshape(shape)
                       for a in range(len(names))]
        codes = np.array([d[i].status for i in idx])
        self.status_code = codes.reshape(shape)
        self.status = np.array([status_name(c) for c in codes]).reshape(shape)
        self.reason = np.array([ffi.string(d[i].reason).decode(errors="replace")
                                for i in idx]).reshape(shape)
        ok = codes == lib.BR_OK

        def arr(get):
            return np.array([get(d[i]) if ok[i] else math.nan for i in idx]).reshape(shape)

        self.power = arr(lambda x: x.power)
        self.verdict = np.array([_string(lib.br_verdict_name(d[i].verdict)) if ok[i] else ""
                                 for i in idx]).reshape(shape)
        self.stable = np.array([bool(ok[i] and lib.br_verdict_stable(d[i].verdict))
                                for i in idx]).reshape(shape)
        self.floquet = np.array([bool(d[i].floquet) for i in idx]).reshape(shape)
        self.growth = arr(lambda x: x.growth)
        self.decay = arr(lambda x: x.decay)
        self.freq = {k: arr(lambda x, j=j: x.freq[j])
                     for j, k in enumerate(("pendulum_low", "pendulum_high", "hopping"))}
        self.basin_min = arr(lambda x: x.basin_min)
        self.basin_mean = arr(lambda x: x.basin_mean)
        self.rays_open = np.array([d[i].rays_open for i in idx]).reshape(shape)
        self.runs = np.array([d[i].runs for i in idx]).reshape(shape)
        self.radius = radius.reshape(shape + (nrays,))
        self.ray_angle = 2 * np.pi * np.arange(nrays) / nrays
        self.plane = (_string(rays.plane[0]), _string(rays.plane[1]))
        self.reach = (rays.reach[0], rays.reach[1])
        self.step, self.tol = rays.step, rays.tol
        self.horizon = horizon

    def __repr__(self):
        ok = self.status_code == lib.BR_OK
        h = self.horizon
        text = (f"Atlas({self.names}, {self.shape}, {int(self.stable.sum())} of {ok.size} "
                f"stable, {len(self.ray_angle)} rays in {self.plane[0]}, {self.plane[1]}")
        if ok.any():
            text += f", largest basin_min {np.nanmax(self.basin_min):.4g}"
        if h is not None:
            text += f", horizon {int(h['changed'].sum())} of {len(h['index'])} changed"
        return text + ")"

    def to_pandas(self):
        """The designs as a pandas DataFrame (pandas must be installed)."""
        pd = _conv._pandas()
        cols = {n: v.ravel() for n, v in zip(self.names, self.values)}
        for k in ("status", "reason", "power", "verdict", "floquet", "growth", "decay",
                  "basin_min", "basin_mean", "rays_open", "runs"):
            cols[k] = getattr(self, k).ravel()
        for k, v in self.freq.items():
            cols[k] = v.ravel()
        return pd.DataFrame(cols)


def atlas(params, axes, plane=("x0", "y0"), reach=None, rays=4, ray_step=None, ray_tol=None,
          horizon=16, seed=1, fast=False, progress=None, threads=None):
    """Stability and the basin's size over one to three design parameters, as `beamrider
    atlas`, in memory: `axes` = {"hinge_freq": (0.5, 2, 0.5), "span": [0.26, 0.3]} (a tuple
    (from, to, step) is a range, a list or array the values; in the table's units). For every
    design: the trimmed power, the verdict and largest growth (Floquet's when it spins), the
    slowest decay, the frequencies, and the basin along `rays` rays from the origin of `plane`
    (two initial-state parameters), each stepped out by `ray_step` (default reach / 8) to its
    first unbounded start and bisected to `ray_tol` (default reach / 128); `reach` (a number or
    a pair; default the case's bound_radius for lengths). `horizon` designs with a basin
    drawn at random (`seed`) run their rays again to twice the final time (0: none).
    `fast`: polar Gauss 6 x 24 and rk8pd at 1e-8. `progress(done, total)` in designs; True
    stops it (Interrupted). An Atlas."""
    progress = _conv.resolve_progress(progress, "atlas")
    if not isinstance(params, Params):
        raise TypeError("atlas(params, ...): a beamrider.Params")
    p = params.copy()
    if fast:
        lib.br_params_use_fast_numerics(p._p)
    # the base's bounds as its model resolves them (0: from the reflector's size), for every
    # design, as the command line
    p._p.bound_radius, p._p.bound_height, _ = Model(p).bounds
    items = list(axes.items())
    if not 1 <= len(items) <= BR_ATLAS_MAX_AXES:
        raise ValueError(f"axes: one to {BR_ATLAS_MAX_AXES} of name: (from, to, step) or values")
    names = [ffi.new("char[]", str(k).encode()) for k, _ in items]
    vals = [np.ascontiguousarray(_axis_values(k, v)) for k, v in items]
    ax = ffi.new("struct br_atlas_axis[]", len(items))
    bufs = []
    for i, v in enumerate(vals):
        bufs.append(ffi.new("double[]", list(v)))
        ax[i] = {"name": names[i], "count": len(v), "values": bufs[i]}
    plane = tuple(plane)
    if len(plane) != 2:
        raise _input_error("plane", "plane: two initial-state parameters")
    for a in plane:
        if not lib.br_param_is_initial_state(str(a).encode()):
            raise _input_error("plane", f"plane: {a!r} is not an initial-state parameter (x0, "
                                        "y0, z0, vx0, vy0, vz0, roll0, pitch0, yaw0, wx0, wy0, "
                                        "wz0, spin)")
    units = [Params.info(a).unit for a in plane]
    if reach is None:
        reach = (None, None)
    elif not isinstance(reach, (tuple, list)):
        reach = (reach, None)
    r = [None if v is None else float(v) for v in reach]
    if r[1] is None and r[0] is not None and units[1] == units[0]:
        r[1] = r[0]
    for a in range(2):
        if r[a] is None:
            if units[a] != "m":
                raise _input_error("reach", f"reach: give the rays' reach along {plane[a]} (in "
                                            f"{units[a]}): only lengths have a default")
            r[a] = float(p["bound_radius"])
        if a == 0 and r[1] is None and units[1] == units[0]:
            r[1] = r[0]
    plane_c = [ffi.new("char[]", str(a).encode()) for a in plane]
    br_rays = ffi.new("struct br_basin_rays *")
    br_rays.plane = plane_c
    br_rays.reach = r
    br_rays.rays = int(rays)
    br_rays.step = float(ray_step) if ray_step is not None else r[0] / 8
    br_rays.tol = float(ray_tol) if ray_tol is not None else r[0] / 128
    err = ffi.new("struct br_error *")
    total = ffi.new("int64_t *")
    check(lib.br_atlas_check(p._p, ax, len(items), br_rays, total, err), err, p._provenance)
    n, nrays = total[0], int(rays)
    d = ffi.new("struct br_atlas_design[]", n)
    radius = np.zeros(n * nrays)
    control = Control(progress)
    hooks = ffi.new("struct br_atlas_hooks *", {"hooks": control.hooks(), "ctx": ffi.NULL,
                                               "finished": ffi.NULL, "rank": 0, "ranks": 1})
    _threads(threads)
    rad = ffi.from_buffer("double[]", radius)
    st = control.run(lambda: lib.br_atlas_run(p._p, ax, len(items), br_rays, d, rad, hooks,
                                              err))
    control.raise_pending()
    if control.keyboard:
        raise Interrupted(None)
    if st:
        raise error_from(st, err, p._provenance)
    for i in range(n):
        if d[i].status != lib.BR_OK and d[i].reason[0] == b"\0":
            lib.br_atlas_reason(p._p, ax, len(items), d + i)
    hz = None
    if horizon:
        hs = ffi.new("struct br_atlas_horizon_sample[]", int(horizon))
        r2 = np.zeros(int(horizon) * nrays)
        drawn = ffi.new("int *")
        hc = Control(progress)
        hh = ffi.new("struct br_hooks *", hc.hooks())
        st = hc.run(lambda: lib.br_atlas_horizon(p._p, ax, len(items), br_rays, d, rad, n,
                                                 int(horizon), int(seed), hs, drawn,
                                                 ffi.from_buffer("double[]", r2), hh, err))
        hc.raise_pending()
        if hc.keyboard:
            raise Interrupted(None)
        if st:
            raise error_from(st, err, p._provenance)
        k = drawn[0]
        hz = {"index": np.array([hs[j].index for j in range(k)], dtype=np.int64),
              "basin_min": np.array([hs[j].basin_min[0] for j in range(k)]),
              "basin_min_2t": np.array([hs[j].basin_min[1] for j in range(k)]),
              "changed": np.array([bool(hs[j].changed) for j in range(k)]),
              "radius_2t": r2[:k * nrays].reshape(k, nrays)}
    return Atlas([k for k, _ in items], [len(v) for v in vals], d, radius, n, nrays, br_rays,
                 hz)


# ---- the adaptive basin map -----------------------------------------------------------------

_SOURCES = {lib.BR_POINT_FILLED: "filled", lib.BR_POINT_RUN: "run",
            lib.BR_POINT_CHECKED: "checked"}


class AdaptiveMap(DomainMap):
    """An adaptive basin map (domain_adaptive()): a DomainMap (`values`, `status`, `t_end`,
    `bounded` over the whole grid) with `source` (per point "run", "filled" - its cell's class
    without a run - or "checked"), `points_run` (the points with a run of their own: the
    refinement's and the check's), `rounds`, the check of the fill (`checked`,
    `differed`), the horizon (`horizon_runs`, `horizon_bounded`, `horizon_changed`; the runs to
    twice the final time) and `samples` (a dict of arrays: "kind" ("check" or "horizon"),
    "index" (flat, first axis fastest), "before", "after" (bounded), "status", "t_end")."""

    def __init__(self, names, counts, pts, total, source, res):
        super().__init__(names, counts, pts, total)
        self.source_code = source.reshape(self.shape)
        self.source = np.array([_SOURCES.get(int(s), "") for s in source]).reshape(self.shape)
        self.points_run, self.rounds = res.runs, res.rounds
        self.checked, self.differed = res.checked, res.differed
        self.horizon_runs = res.horizon
        self.horizon_bounded, self.horizon_changed = res.horizon_bounded, res.horizon_changed
        k = range(res.nsamples)
        s = res.samples
        self.samples = {
            "kind": np.array(["horizon" if s[j].kind else "check" for j in k]),
            "index": np.array([s[j].index for j in k], dtype=np.int64),
            "before": np.array([bool(s[j].before) for j in k]),
            "after": np.array([bool(s[j].after) for j in k]),
            "status": np.array([status_name(s[j].status) for j in k]),
            "t_end": np.array([s[j].t_end for j in k])}

    def __repr__(self):
        return (f"AdaptiveMap({self.names}, {self.shape}, {int(self.bounded.sum())} of "
                f"{self.bounded.size} bounded, {self.points_run} run in {self.rounds} rounds, "
                f"fill {self.differed} of {self.checked} wrong, horizon {self.horizon_changed} "
                f"of {self.horizon_runs} changed)")


def domain_adaptive(params, axes=None, coarse=0, check=1000, horizon=200, seed=1, fast=False,
                    progress=None, threads=None):
    """The adaptive basin map of `beamrider domain --adaptive`, in memory: the grid of two
    initial-state parameters (`axes` as domain()'s; default x0, y0 over +-bound_radius in
    tenths) run only where neighbouring points differ: the points every `coarse` grid steps (a
    power of two; 0: the command line's default) first, then cells split while their edges
    disagree, the rest filled with their cell's class; then `check` filled points run to check
    the fill and `horizon` points run again to twice the final time (random, `seed`).
    `progress(done, total)`; True stops it (Interrupted). An AdaptiveMap."""
    progress = _conv.resolve_progress(progress, "domain")
    if int(coarse) < 0 or (int(coarse) & (int(coarse) - 1)):
        raise _input_error("coarse", f"coarse: 0 or a power of two, got {coarse}")
    if fast:
        params = params.copy()
        lib.br_params_use_fast_numerics(params._p)
    model = Model(params) if isinstance(params, Params) else params
    if axes is None:
        dflt = ffi.new("struct br_sweep_axis[2]")
        k = lib.br_domain_default_axes(model._m, dflt)
        axes = {ffi.string(dflt[i].name).decode(): (getattr(dflt[i], "from"), dflt[i].to,
                                                     dflt[i].step) for i in range(k)}
    items = _items(axes, 2)
    if len(items) != 2:
        raise ValueError("axes: an adaptive map has two axes")
    c, keep = _fill_axes(items)
    err = ffi.new("struct br_error *")
    total = ffi.new("int64_t *")
    check_ = check
    _check(lib.br_domain_check_axes(c, 2, err), err)
    _check(lib.br_grid_count(c, 2, ffi.sizeof("struct br_domain_point") + 1, total, err), err)
    counts = [lib.br_sweep_axis_count(ffi.addressof(c, i)) for i in range(2)]
    pts = ffi.new("struct br_domain_point[]", total[0])
    source = np.zeros(total[0], dtype=np.uint8)
    cache = made("struct br_domain_cache", lib.br_domain_cache_create, lib.br_domain_cache_free,
                 2)
    control = Control(progress)
    hooks = ffi.new("struct br_domain_hooks *", {"hooks": control.hooks(), "ctx": ffi.NULL,
                                                "finished": ffi.NULL, "rank": 0, "ranks": 1})
    opt = ffi.new("struct br_adaptive_options *", {"coarse": int(coarse), "check": int(check_),
                                                   "horizon": int(horizon), "seed": int(seed),
                                                   "merge": ffi.NULL, "merge_ctx": ffi.NULL})
    res = ffi.new("struct br_adaptive_result *")
    _threads(threads)
    st = control.run(lambda: lib.br_domain_adaptive(
        model._m, c, opt, pts, ffi.from_buffer("unsigned char[]", source), cache, hooks, res,
        err))
    try:
        control.raise_pending()
        if control.keyboard:
            raise Interrupted(None)
        if st:
            raise model._error(st, err)
        return AdaptiveMap([k for k, _ in items], counts, pts, total[0], source, res)
    finally:
        lib.br_adaptive_result_free(res)
