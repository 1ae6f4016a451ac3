"""Flying a generated aircraft in JSBSim: trim, steady climb, climb to altitude, maximum level
speed, cruise for range, loiter for endurance, glide and stall.

Each maneuver returns a frozen result with ``status`` ("ok" or why not), ``message`` and the
measured figures in SI, the way scipy's ``solve_ivp`` returns its outcome: a trim that does not
converge or a run that departs controlled flight is a result, not an exception. Time histories
are recorded at a decimated rate into numpy arrays (:class:`~uavflight.fdm.Recorder`).

The autopilot loops run inside JSBSim (``Systems/autopilot.xml``); Python only sets their modes
and targets, then steps JSBSim and samples the state every ``sample_s``.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable

import numpy as np

from . import units as u
from .atmosphere import density
from .autopilot import PITCH_AIRSPEED, PITCH_ALTITUDE, THROTTLE_AIRSPEED, THROTTLE_OFF
from .fdm import DEFAULT_DT_S, STANDARD_CHANNELS, Channel, Recorder, Session
from .figures import (
    ceilings_from_rates,
    cruise_figures,
    peak_of_parabola,
    stall_figures,
)
from .jsbsim_xml.propulsion import ignition
from .model import Aircraft
from .propulsion import build_propulsion
from .results import (
    Ceilings,
    ClimbCurve,
    ClimbPoint,
    FlightResult,
    GlideSearch,
    LevelSpeed,
    Progress,
    TimeHistory,
    TrimResult,
)

log = logging.getLogger(__name__)

BATTERY_CHANNELS: tuple[Channel, ...] = (
    Channel("battery_energy_used_j", "systems/battery/energy-used-j"),
    Channel("battery_state_of_charge", "systems/battery/state-of-charge"),
    Channel("battery_power_w", "systems/battery/power-drawn-w"),
    Channel("battery_current_a", "systems/battery/current-a"),
    Channel("battery_voltage_v", "systems/battery/voltage-v"),
)
FUEL_FLOW_KGPS = "systems/fuel/flow-kgps"
FUEL_CHANNELS: tuple[Channel, ...] = (
    Channel("fuel_flow_kgps", FUEL_FLOW_KGPS),
)
GRAVITY_CHANNEL = Channel("gravity_mps2", "accelerations/gravity-ft_sec2", u.FOOT)

EARTH_ROTATION_RADPS = 7.292115e-5  # WGS84 [rad/s]
EARTH_RADIUS_M = 6378137.0  # WGS84 equatorial [m]
#: Latitude of every initial condition: where JSBSim's rotating-Earth effective gravity is
#: closest to g0 (at the equator it is 0.3 % lower:
#: JSBSim flies a rotating WGS84 Earth, FGInertial.cpp).
TEST_LATITUDE_RAD = 45.0 * u.DEGREE
TRIM_DT_S = 1.0 / 120.0
#: Step of the long cruise and loiter legs. Measured against 1/120 s on the sentinel, the electric
#: and the aerosonde, range and endurance changed by at most 0.005 % (tests/integration/test_timestep.py);
#: the attitude loops stay stable, and the leg runs 12x faster.
CRUISE_DT_S = 0.1
#: A maximum level speed is accepted only from a trim within this of full throttle [-]: the
#: search stops at 1 mm/s in speed, where the throttle is within about 1e-4 of 1.
MAX_SPEED_THROTTLE_TOLERANCE = 2e-3
#: A trim whose propeller turns faster than this times its rated rpm is not counted as level
#: flight by the maximum-speed search: at full throttle and V_max it turns at the rated rpm by
#: design, so 1.2 leaves room for the rpm rising with speed at part throttle below V_max [-].
OVERSPEED_FACTOR = 1.2
STALL_RECORD_AFTER_S = 3.0  # the run ends this long after alpha first passes the stall angle [s]
STALL_PAST_RAD = 3.0 * u.DEGREE  # ... or once alpha is this far past it [rad]
#: The entry ends (stall not reached) this far below its start: less than the 300 m of terrain
#: margin a session is given near the ground, so that the ground check does not fire first [m].
STALL_HEIGHT_ALLOWANCE_M = 250.0


# ------------------------------------------------------------------------------ sessions


def _open(ac: Aircraft, dt_s: float) -> Session:
    return Session(ac.root, ac.name, dt_s)


def open_session(ac: Aircraft, dt_s: float = DEFAULT_DT_S) -> Session:
    """A new JSBSim session of the generated aircraft, for :func:`trimmed_session` and
    :func:`max_level_speed` to fly in (set its atmosphere first for a non-standard day)."""
    return _open(ac, dt_s)


def _start_propulsion(sess: Session, ac: Aircraft, throttle: float) -> None:
    """Start the engine after ``run_ic`` (RunIC re-initialises the engines: set before it, it is reset)."""
    sess["fcs/throttle-cmd-norm"] = throttle
    if ac.electric:
        return
    sess["fcs/mixture-cmd-norm"] = 1.0
    _set_ignition(sess, True)
    sess["propulsion/set-running"] = -1


def _set_ignition(sess: Session, on: bool) -> None:
    for name, value in ignition(on):
        sess[name] = value


def _hold_energy_counters(sess: Session, hold: bool) -> None:
    """Hold the battery integrator while trim iterates the FCS (FGTrim steps the systems)."""
    if sess.has("systems/battery/hold"):
        sess["systems/battery/hold"] = 1.0 if hold else 0.0


def _reset_energy_counters(sess: Session) -> None:
    if sess.has("systems/battery/reset"):
        sess["systems/battery/reset"] = 1.0
        sess.run()
        sess["systems/battery/reset"] = 0.0


def _effective_gravity(g_gravitational: float, latitude_rad: float, altitude_m: float) -> float:
    """Gravity less the centrifugal term of Earth's rotation, along the local vertical [m/s^2]."""
    omega2r = EARTH_ROTATION_RADPS**2 * (EARTH_RADIUS_M + altitude_m)
    return g_gravitational - omega2r * math.cos(latitude_rad) ** 2


def _trim_snapshot(sess: Session, ac: Aircraft, gamma_rad: float, ok: bool, status: str,
                   message: str) -> TrimResult:
    s = ac.spec.wing.area_m2
    qbar = sess["aero/qbar-psf"] * u.PSF
    alt = sess["position/h-sl-ft"] * u.FOOT
    v = sess["velocities/vt-fps"] * u.FOOT
    alpha = sess["aero/alpha-rad"]
    w = sess["inertia/weight-lbs"] * u.POUND_FORCE
    thrust = sess["propulsion/engine/thrust-lbs"] * u.POUND_FORCE
    power = sess["propulsion/engine/power-hp"] * u.HORSEPOWER
    lift = sess["forces/fwz-aero-lbs"] * u.POUND_FORCE
    drag = sess["forces/fwx-aero-lbs"] * u.POUND_FORCE
    g = _effective_gravity(sess["accelerations/gravity-ft_sec2"] * u.FOOT, TEST_LATITUDE_RAD, alt)
    return TrimResult(
        success=ok, status=status, message=message, altitude_m=alt, tas_mps=v, gamma_rad=gamma_rad,
        alpha_rad=alpha, theta_rad=sess["attitude/theta-rad"], throttle=sess["fcs/throttle-pos-norm"],
        elevator_rad=sess["fcs/elevator-pos-rad"], weight_n=w, mass_kg=sess["inertia/mass-slugs"] * u.SLUG,
        qbar_pa=qbar, density_kgm3=sess["atmosphere/rho-slugs_ft3"] * u.SLUG_PER_CUBIC_FOOT,
        lift_n=lift, drag_n=drag, thrust_n=thrust, shaft_power_w=power,
        propeller_efficiency=thrust * v / power if power > 0 else math.nan,
        advance_ratio=sess["propulsion/engine/advance-ratio"],
        propeller_rpm=sess["propulsion/engine/propeller-rpm"],
        cl_aero=lift / (qbar * s), cl_weight=w * math.cos(gamma_rad) / (qbar * s),
        cl_table=float(ac.aero.lift_coefficient(alpha)), cd_aero=drag / (qbar * s), gravity_mps2=g,
        fuel_flow_kgps=sess[FUEL_FLOW_KGPS] if sess.has(FUEL_FLOW_KGPS) else math.nan,
    )


def _diagnose(sess: Session, ac: Aircraft, altitude_m: float, tas_mps: float, gamma_rad: float,
              axes: tuple[str, ...], weight_n: float) -> tuple[str, str]:
    """Why a trim failed, in the designer's terms: beyond stall, thrust short of drag, or an
    axis the controls cannot hold."""
    s = ac.spec.wing.area_m2
    rho = density(altitude_m)
    q = 0.5 * rho * tas_mps**2
    cl_needed = weight_n * math.cos(gamma_rad) / (q * s)
    where = f"at {tas_mps:.2f} m/s, {altitude_m:.0f} m, path {math.degrees(gamma_rad):.2f} deg"
    if cl_needed >= ac.aero.cl_max:
        vs = ac.stall_speed_mps(altitude_m, weight_n)
        return "beyond_stall", (f"trim failed {where}: beyond stall, needs C_L = {cl_needed:.3f} "
                                f"but C_Lmax = {ac.aero.cl_max:.3f} (1-g stall speed {vs:.2f} m/s)")
    drag = q * s * (ac.aero.cd0 + ac.aero.k_induced * cl_needed**2) + weight_n * math.sin(gamma_rad)
    if "udot" in axes:
        return "thrust_short", (f"trim failed {where}: thrust short of drag; the speed axis (udot) "
                                f"did not converge with throttle in [0, 1] - the book's polar needs "
                                f"{drag:.1f} N of thrust here (negative: more drag than idle gives)")
    if "qdot" in axes:
        return "pitch_untrimmable", (f"trim failed {where}: the pitch axis (qdot) did not converge - "
                                     f"the elevator cannot balance the pitching moment at "
                                     f"C_L = {cl_needed:.3f}")
    named = ", ".join(axes) if axes else "no axis named"
    return "not_converged", f"trim failed {where}: JSBSim's trim did not converge ({named})"


def _trimmed(ac: Aircraft, altitude_m: float, tas_mps: float, gamma_rad: float = 0.0,
             dt_s: float = DEFAULT_DT_S, session: Session | None = None,
             throttle_guess: float = 0.5, electric_spinup_s: float = 2.0) -> tuple[Session, TrimResult]:
    """A session trimmed at the condition, and the trim result.

    A reused ``session`` carries its engine and propeller speed over from the last trim. After a
    failed trim far from this condition (a propeller windmilling at 7,000 rpm, say) JSBSim's
    engine steady state would start from there and fail trims that succeed from rest, so a
    session whose last trim failed is first put back to JSBSim's reset state: every trim then
    starts either from a converged trim or from rest, as a new session's does.
    """
    sess = session if session is not None else _open(ac, dt_s)
    if sess.last_trim_failed:
        sess.reset()
    if sess.has("ap/stall-entry-on"):
        sess["ap/stall-entry-on"] = 0  # a stall entry left on would ramp the throttle and move the target
    run_dt = sess.dt_s
    # Trim and spin-up at a fine step whatever the segment's step: JSBSim's propeller steady
    # state integrates the rotor speed with the current dt, and with a light propeller on an
    # electric motor it does not converge at dt >= 1/60 s. The FCS keeps the step it was loaded
    # with (FGFCSComponent.cpp), which is the step the segment then flies at.
    sess.set_dt(min(run_dt, TRIM_DT_S))
    sess.set_initial_conditions(altitude_m, tas_mps, gamma_rad, latitude_rad=TEST_LATITUDE_RAD)
    sess.run_ic()
    _start_propulsion(sess, ac, throttle_guess)
    _hold_energy_counters(sess, True)
    if ac.electric:
        # FGElectric starts at 0 rpm (it has no starter): spin the propeller up at the IC before trimming.
        sess.run_steps(max(1, round(electric_spinup_s / sess.dt_s)))
        sess.set_initial_conditions(altitude_m, tas_mps, gamma_rad, latitude_rad=TEST_LATITUDE_RAD)
        sess.run_ic()
    attempt = sess.trim(1)
    sess.set_dt(run_dt)
    weight_n = sess["inertia/weight-lbs"] * u.POUND_FORCE
    if attempt.success:
        result = _trim_snapshot(sess, ac, gamma_rad, True, "ok", "trimmed")
    else:
        status, message = _diagnose(sess, ac, altitude_m, tas_mps, gamma_rad, attempt.untrimmable_axes,
                                    weight_n)
        result = TrimResult(success=False, status=status, message=message, altitude_m=altitude_m,
                            tas_mps=tas_mps, gamma_rad=gamma_rad, weight_n=weight_n)
    _hold_energy_counters(sess, False)
    _reset_energy_counters(sess)
    return sess, result


def trim(ac: Aircraft, altitude_m: float, tas_mps: float, gamma_rad: float = 0.0,
         dt_s: float = DEFAULT_DT_S) -> TrimResult:
    """Trim in steady straight flight at altitude [m], true airspeed [m/s] and path angle [rad]."""
    return _trimmed(ac, altitude_m, tas_mps, gamma_rad, dt_s)[1]


def trimmed_session(ac: Aircraft, altitude_m: float, tas_mps: float, gamma_rad: float = 0.0,
                    dt_s: float = DEFAULT_DT_S, session: Session | None = None,
                    electric_spinup_s: float = 2.0) -> tuple[Session, TrimResult]:
    """A session trimmed at the condition, to fly on from (scripted flights, :mod:`uavflight.flighttest`).

    The same procedure as every maneuver's trim: initial conditions, ``run_ic``, the engine
    started after it, the battery counter held through the trim and reset after it, an electric
    propeller first spun up for ``electric_spinup_s`` [s] (at least one step); the reasons are in
    ``docs/jsbsim-behaviour.md``, "Initial conditions and trim".

    Parameters
    ----------
    session
        None: a new session with step ``dt_s`` [s]. Given: that session is re-initialised at the
        condition and trimmed there; its fuel carries over, its battery counter restarts at zero
        (the caller restores it if the flight goes on), position and speed are the trim's.

    Returns
    -------
    tuple
        The session and the :class:`TrimResult` (``success`` False with the diagnosis when the
        condition cannot be trimmed).
    """
    return _trimmed(ac, altitude_m, tas_mps, gamma_rad, dt_s, session=session,
                    electric_spinup_s=electric_spinup_s)


# ------------------------------------------------------------------ steady performance


def _illinois(f: Callable[[float], float | None], lo: float, hi: float, f_lo: float, tol: float,
              max_iter: int = 40) -> float:
    """Root of f in [lo, hi] with f(lo) < 0 (regula falsi, Illinois variant); f returns None where
    it cannot be evaluated (trim failed), which is taken as beyond the root."""
    f_hi: float | None = None
    side = 0
    for _ in range(max_iter):
        if f_hi is None:
            x = 0.5 * (lo + hi)
        else:
            x = hi - f_hi * (hi - lo) / (f_hi - f_lo)
            if not lo < x < hi:
                x = 0.5 * (lo + hi)
        fx = f(x)
        if fx is None:
            hi, f_hi = x, None
            continue
        if fx < 0:
            lo, f_lo = x, fx
            if side == -1 and f_hi is not None:
                f_hi *= 0.5
            side = -1
        else:
            hi, f_hi = x, fx
            if side == 1:
                f_lo *= 0.5
            side = 1
        if hi - lo < tol or abs(fx) < 1e-7:
            return x if fx is not None and fx >= 0 else lo
    return lo


def steady_climb(ac: Aircraft, altitude_m: float, tas_mps: float, dt_s: float = DEFAULT_DT_S,
                 session: Session | None = None) -> ClimbPoint:
    """Full-throttle steady climb: the path angle at which trim needs exactly full throttle."""
    sess = session if session is not None else _open(ac, dt_s)
    _, level = _trimmed(ac, altitude_m, tas_mps, 0.0, session=sess)
    if not level.success:
        return ClimbPoint(level.status, level.message, altitude_m, tas_mps, math.nan, None)
    cache: dict[float, TrimResult] = {}

    def excess(gamma: float) -> float | None:
        _, r = _trimmed(ac, altitude_m, tas_mps, gamma, session=sess)
        cache[gamma] = r
        return (r.throttle - 1.0) if r.success else None

    if level.throttle >= 0.999:
        return ClimbPoint("no_climb", f"full throttle only holds level flight at {tas_mps:.2f} m/s",
                          altitude_m, tas_mps, 0.0, level)
    # Bracket: the book's excess power over weight as a first guess of sin(gamma).
    p_avail = level.thrust_n / max(level.throttle, 0.05) * tas_mps
    sin_guess = (p_avail - level.drag_n * tas_mps) / (level.weight_n * tas_mps)
    hi = min(max(math.asin(max(min(sin_guess, 0.9), 0.0)) * 1.5, 0.02), 1.2)
    while True:
        f_hi = excess(hi)
        if f_hi is None or f_hi >= 0 or hi >= 1.2:
            break
        hi = min(hi * 1.5, 1.2)
    gamma = _illinois(excess, 0.0, hi, level.throttle - 1.0, tol=1e-6)
    best = cache.get(gamma) or _trimmed(ac, altitude_m, tas_mps, gamma, session=sess)[1]
    if not best.success:
        best = _trimmed(ac, altitude_m, tas_mps, gamma * (1 - 1e-6), session=sess)[1]
    return ClimbPoint("ok", "steady full-throttle climb", altitude_m, tas_mps,
                      tas_mps * math.sin(best.gamma_rad), best)


def climb_curve(ac: Aircraft, altitude_m: float, speeds_mps: np.ndarray | None = None,
                dt_s: float = DEFAULT_DT_S) -> ClimbCurve:
    """Rate of climb at full throttle across airspeeds, and its maximum (golden-section refined)."""
    sess = _open(ac, dt_s)
    vs = ac.stall_speed_mps(altitude_m)
    if speeds_mps is None:
        speeds_mps = np.linspace(1.15 * vs, 2.2 * vs, 8)
    points = [steady_climb(ac, altitude_m, float(v), session=sess) for v in speeds_mps]
    good = [p for p in points if p.status == "ok"]
    if not good:
        reason = points[0].message if points else "no speeds"
        return ClimbCurve("no_climb", f"no steady climb at {altitude_m:.0f} m: {reason}", altitude_m,
                          tuple(points), 0.0, math.nan, None)
    i = int(np.argmax([p.rate_of_climb_mps for p in points if p.status == "ok"]))
    v_best = good[i].tas_mps
    idx = list(speeds_mps).index(v_best)
    lo = float(speeds_mps[max(idx - 1, 0)])
    hi = float(speeds_mps[min(idx + 1, len(speeds_mps) - 1)])
    best = good[i]
    cache = {p.tas_mps: p for p in good}

    def neg_roc(v: float) -> float:
        p = cache.get(v) or steady_climb(ac, altitude_m, v, session=sess)
        cache[v] = p
        return -p.rate_of_climb_mps if p.status == "ok" else 0.0

    from scipy.optimize import minimize_scalar

    res = minimize_scalar(neg_roc, bounds=(lo, hi), method="bounded", options={"xatol": 0.02})
    candidate = cache.get(float(res.x))
    if candidate is not None and candidate.status == "ok" and candidate.rate_of_climb_mps > best.rate_of_climb_mps:
        best = candidate
    return ClimbCurve("ok", "full-throttle climb rate against airspeed", altitude_m, tuple(points),
                      best.rate_of_climb_mps, best.tas_mps, best)


def ceilings(ac: Aircraft, altitudes_m: list[float]) -> Ceilings:
    """Service and absolute ceilings from climb curves flown at ``altitudes_m`` [m]."""
    return ceilings_from_rates(altitudes_m, [climb_curve(ac, h).max_rate_of_climb_mps for h in altitudes_m])


def max_level_speed(ac: Aircraft, altitude_m: float, dt_s: float = DEFAULT_DT_S,
                    upper_guess_mps: float | None = None, session: Session | None = None) -> LevelSpeed:
    """The highest true airspeed at which level trim needs no more than full throttle.

    ``session``: fly in this one (e.g. with a temperature bias set on its atmosphere) instead of
    a new one with step ``dt_s``.
    """
    sess = session if session is not None else _open(ac, dt_s)
    vs = ac.stall_speed_mps(altitude_m)
    cl_ld = math.sqrt(ac.aero.cd0 / ac.aero.k_induced)
    lo = max(ac.speed_for_cl_mps(min(cl_ld, 0.8 * ac.aero.cl_max), altitude_m), 1.2 * vs)
    cache: dict[float, TrimResult] = {}
    overspeed_rpm = OVERSPEED_FACTOR * build_propulsion(ac.spec).propeller.rated_rpm

    def excess(v: float) -> float | None:
        _, r = _trimmed(ac, altitude_m, v, 0.0, session=sess)
        cache[v] = r
        if r.success and r.propeller_rpm > overspeed_rpm:
            # far beyond V_max JSBSim can balance the propeller at several times its rated rpm
            # (no engine model has a red line): not level flight this aircraft can fly
            return None
        return (r.throttle - 1.0) if r.success else None

    f_lo = excess(lo)
    if f_lo is None or f_lo >= 0:
        # near the ceiling level flight exists only about the minimum-power speed, below the
        # (L/D)max one: start again at 1.3 V_S in the session's own atmosphere
        rho = sess["atmosphere/rho-slugs_ft3"] * u.SLUG_PER_CUBIC_FOOT
        slow = 1.3 * ac.speed_for_cl_mps(ac.aero.cl_max, altitude_m, density_kgm3=rho)
        f_slow = excess(slow) if slow < lo else None
        if f_slow is not None and f_slow < 0:
            lo, f_lo = slow, f_slow
    if f_lo is None or f_lo >= 0:  # the (L/D)max start's trim says why
        msg = cache[lo].message if f_lo is None else "full throttle does not hold level flight"
        return LevelSpeed("no_level_flight", msg, altitude_m, math.nan, cache[lo])
    hi = upper_guess_mps or 4.0 * lo
    for _ in range(4):  # the root must lie below hi: full throttle (or a failed trim) there
        f_hi = excess(hi)
        if f_hi is None or f_hi >= 0:
            break
        lo, f_lo, hi = hi, f_hi, 1.5 * hi
    else:
        return LevelSpeed("not_bracketed", f"level trim still needs less than full throttle at {hi:.1f} m/s",
                          altitude_m, math.nan, cache.get(lo))
    v = _illinois(excess, lo, hi, f_lo, tol=1e-3)
    best = cache.get(v)
    if best is None or not best.success:
        best = _trimmed(ac, altitude_m, v, 0.0, session=sess)[1]
    if not best.success or best.throttle < 1.0 - MAX_SPEED_THROTTLE_TOLERANCE:
        # never report a part-throttle trim as the maximum speed
        return LevelSpeed("not_converged", f"the maximum-speed search ended at {v:.2f} m/s without a full-throttle "
                          f"level trim ({best.message}; throttle {best.throttle:.3f})", altitude_m, math.nan, best)
    return LevelSpeed("ok", "level trim at full throttle", altitude_m, v, best)


# ------------------------------------------------------------------------------ flying


class _Flight:
    """Steps a session in blocks, samples the state, and watches for the end of the segment."""

    def __init__(self, sess: Session, ac: Aircraft, label: str, sample_s: float,
                 progress: Progress | None, allow_stall: bool = False):
        self.sess, self.ac, self.label = sess, ac, label
        extra = BATTERY_CHANNELS if ac.electric else FUEL_CHANNELS
        self.rec = Recorder(sess, (*STANDARD_CHANNELS, *extra))
        self.steps = max(1, round(sample_s / sess.dt_s))
        self.progress = progress
        self.allow_stall = allow_stall
        names = [c.name for c in self.rec.channels]
        self._i = {n: names.index(n) for n in ("altitude_m", "tas_mps", "phi_rad", "theta_rad",
                                               "alpha_rad", "time_s")}
        self.terrain_m = sess["position/terrain-elevation-asl-ft"] * u.FOOT if sess.has(
            "position/terrain-elevation-asl-ft") else 0.0

    def fly(self, duration_s: float, stop: Callable[[np.ndarray], str | None] | None = None) -> tuple[str, str]:
        """Fly up to ``duration_s`` [s]; ``stop(row)`` returns a status to end early ("ok")."""
        t0 = self.sess.sim_time_s
        self.rec.sample()
        run = self.sess.step
        i_alt, i_phi, i_theta, i_alpha, i_t = (self._i[k] for k in (
            "altitude_m", "phi_rad", "theta_rad", "alpha_rad", "time_s"))
        alpha_limit = self.ac.aero.alpha_stall_rad + math.radians(12.0)
        next_report = 0.0
        while True:
            for _ in range(self.steps):  # a stop check may refine the block size near the end
                run()
            row = self.rec.sample()
            elapsed = row[i_t] - t0
            if not np.all(np.isfinite(row)):
                self.rec.discard_last()  # reported, never plotted or integrated
                return "diverged", f"{self.label}: the state became NaN/inf at t = {elapsed:.1f} s"
            if row[i_alt] - self.terrain_m < 1.0:
                return "ground", f"{self.label}: hit the ground at t = {elapsed:.1f} s"
            if abs(row[i_phi]) > math.radians(60) or abs(row[i_theta]) > math.radians(60):
                return "departed", (f"{self.label}: departed controlled flight at t = {elapsed:.1f} s "
                                    f"(bank {math.degrees(row[i_phi]):.0f} deg, pitch "
                                    f"{math.degrees(row[i_theta]):.0f} deg)")
            if not self.allow_stall and row[i_alpha] > alpha_limit:
                return "departed", (f"{self.label}: stalled at t = {elapsed:.1f} s (alpha "
                                    f"{math.degrees(row[i_alpha]):.1f} deg)")
            if stop is not None:
                why = stop(row)
                if why is not None:
                    return why, f"{self.label}: {why}"
            if elapsed >= duration_s:
                return "time_limit", f"{self.label}: flew the full {duration_s:.0f} s"
            if self.progress is not None and elapsed >= next_report:
                self.progress(self.label, elapsed, duration_s)
                next_report = elapsed + max(duration_s / 50.0, 1.0)

    def index(self, name: str) -> int:
        return [c.name for c in self.rec.channels].index(name)

    def history(self) -> TimeHistory:
        return TimeHistory(self.rec.arrays())


def _engage(sess: Session, trim: TrimResult, pitch_mode: int, throttle_mode: int,
            altitude_m: float | None = None, tas_mps: float | None = None, cl: float | None = None) -> None:
    sess["ap/theta-ref-rad"] = trim.theta_rad
    sess["ap/wings-level-on"] = 1
    sess["ap/roll-cmd-rad"] = 0.0
    sess["ap/heading-cmd-rad"] = sess["attitude/psi-rad"]
    sess["ap/heading-hold-on"] = 1
    sess["ap/yaw-damper-on"] = 1
    if altitude_m is not None:
        sess["ap/altitude-cmd-ft"] = altitude_m / u.FOOT
    if tas_mps is not None:
        sess["ap/airspeed-cmd-fps"] = tas_mps / u.FOOT
    sess["ap/cl-hold-on"] = 1 if cl is not None else 0
    if cl is not None:
        sess["ap/cl-cmd"] = cl
    sess["ap/pitch-mode"] = pitch_mode
    sess["ap/throttle-mode"] = throttle_mode


def _failed_trim(maneuver: str, t: TrimResult) -> FlightResult:
    return FlightResult(maneuver, "trim_failed", t.message, TimeHistory({}), {}, t)


def climb(ac: Aircraft, from_altitude_m: float, to_altitude_m: float, tas_mps: float,
          dt_s: float = DEFAULT_DT_S, sample_s: float = 1.0, max_time_s: float = 7200.0,
          progress: Progress | None = None) -> FlightResult:
    """Full-throttle climb at constant true airspeed (held with elevator) to a target altitude."""
    point = steady_climb(ac, from_altitude_m, tas_mps, dt_s)
    if point.status != "ok":
        t = point.trim or trim(ac, from_altitude_m, tas_mps, 0.0, dt_s)
        return FlightResult("climb", "trim_failed", point.message, TimeHistory({}), {}, t)
    sess, t = _trimmed(ac, from_altitude_m, tas_mps, point.trim.gamma_rad, dt_s)
    if not t.success:
        return _failed_trim("climb", t)
    sess["fcs/throttle-cmd-norm"] = 1.0
    _engage(sess, t, PITCH_AIRSPEED, THROTTLE_OFF, tas_mps=tas_mps)
    flight = _Flight(sess, ac, "climb", sample_s, progress)
    i_alt, i_roc = flight.index("altitude_m"), flight.index("climb_rate_mps")
    min_roc = 0.25 * 100 * u.FOOT_PER_MINUTE

    def stop(row: np.ndarray) -> str | None:
        if row[i_alt] >= to_altitude_m:
            return "ok"
        if row[i_alt] > from_altitude_m + 50 and row[i_roc] < min_roc:
            return "ceiling"
        return None

    status, message = flight.fly(max_time_s, stop)
    h = flight.history()
    figures: dict[str, float] = {}
    if len(h) > 1:
        alt, time = h["altitude_m"], h["time_s"]
        reached = alt >= to_altitude_m
        j = int(np.argmax(reached)) if reached.any() else len(alt) - 1
        t_climb = float(np.interp(to_altitude_m, alt[: j + 1], time[: j + 1]) - time[0]) if reached.any() \
            else float(time[j] - time[0])
        figures = {"time_to_climb_s": t_climb, "from_altitude_m": from_altitude_m,
                   "to_altitude_m": float(min(to_altitude_m, alt[j])), "tas_mps": tas_mps}
        if "fuel_kg" in h:
            figures["fuel_used_kg"] = float(h["fuel_kg"][0] - h["fuel_kg"][j])
        if "battery_energy_used_j" in h:
            figures["energy_used_j"] = float(h["battery_energy_used_j"][j] - h["battery_energy_used_j"][0])
    if status == "ceiling":
        message = (f"climb: the climb rate fell below 25 ft/min at {h['altitude_m'][-1]:.0f} m, "
                   f"short of {to_altitude_m:.0f} m")
    return FlightResult("climb", status, message, h, figures, t)


def _energy_remaining_stop(ac: Aircraft, flight: _Flight, reserve_fraction: float
                           ) -> Callable[[np.ndarray], str | None]:
    """Stop when the usable fuel (or battery energy) less the reserve is gone.

    When the next block of steps would pass the limit, the flight drops to single steps so the
    segment ends within one time step of the limit (the range is then exact to ~V dt).
    """
    if ac.electric:
        i = flight.index("battery_energy_used_j")
        limit = ac.spec.propulsion.battery.usable_energy_j * (1.0 - reserve_fraction)
        remaining = lambda row: limit - row[i]  # noqa: E731
    else:
        i = flight.index("fuel_kg")
        reserve = ac.spec.mass.fuel_kg * reserve_fraction
        remaining = lambda row: row[i] - reserve  # noqa: E731
    block = flight.steps
    last: list[float] = []

    def stop(row: np.ndarray) -> str | None:
        left = remaining(row)
        if left <= 0.0:
            return "ok"
        if last and flight.steps == block:
            used_per_block = last[0] - left
            if used_per_block > 0 and left < 1.5 * used_per_block:
                flight.steps = 1
        last[:] = [left]
        return None

    return stop


def _endurance_estimate_s(ac: Aircraft, altitude_m: float, tas_mps: float, weight_n: float) -> float:
    """The book's endurance at the start condition with the spec's constants [s]; bounds a leg."""
    q = 0.5 * density(altitude_m) * tas_mps**2
    cl = weight_n / (q * ac.spec.wing.area_m2)
    p_required = q * ac.spec.wing.area_m2 * (ac.aero.cd0 + ac.aero.k_induced * cl**2) * tas_mps
    p = ac.spec.propulsion
    shaft = p_required / p.propeller.efficiency
    if ac.electric:
        return p.battery.usable_energy_j * p.motor_efficiency / shaft
    return ac.spec.mass.fuel_kg / (p.sfc_kg_per_kwh * u.KILOGRAM_PER_KILOWATT_HOUR * shaft)


def cruise(ac: Aircraft, altitude_m: float, cl: float | None = None, tas_mps: float | None = None,
           reserve_fraction: float = 0.0, max_time_s: float | None = None, dt_s: float = CRUISE_DT_S,
           sample_s: float = 10.0, maneuver: str = "cruise", progress: Progress | None = None) -> FlightResult:
    """Level cruise until the usable fuel or battery energy (less a reserve) is gone.

    ``cl`` given: constant altitude and lift coefficient, airspeed falling as fuel burns (the
    Breguet flight, eq. 4.12); ``tas_mps`` given: constant altitude and airspeed. Default: the
    (L/D)max lift coefficient, capped at 0.9 C_Lmax.
    """
    if cl is None and tas_mps is None:
        cl = cruise_lift_coefficient(ac)
    w0 = ac.geometry.gross_mass_kg * u.G0
    v0 = tas_mps if tas_mps is not None else ac.speed_for_cl_mps(cl, altitude_m, w0)
    if max_time_s is None:
        max_time_s = 3.0 * _endurance_estimate_s(ac, altitude_m, v0, w0)
    sess, t = _trimmed(ac, altitude_m, v0, 0.0, dt_s)
    if not t.success:
        return _failed_trim(maneuver, t)
    _engage(sess, t, PITCH_ALTITUDE, THROTTLE_AIRSPEED, altitude_m=altitude_m, tas_mps=v0, cl=cl)
    flight = _Flight(sess, ac, maneuver, sample_s, progress)
    status, message = flight.fly(max_time_s, _energy_remaining_stop(ac, flight, reserve_fraction))
    h = flight.history()
    figures = cruise_figures(ac, h) if len(h) > 2 else {}
    if cl is not None:
        figures["cl_cmd"] = cl
    if status == "ok":
        what = "energy" if ac.electric else "fuel"
        until = f"{reserve_fraction:.0%} of the usable {what} remained" if reserve_fraction > 0 else \
            f"the usable {what} was gone"
        message = f"{maneuver}: flew until {until}"
    return FlightResult(maneuver, status, message, h, figures, t)


def cruise_lift_coefficient(ac: Aircraft) -> float:
    """The book's range C_L, (L/D)max at C_Di = C_D0 (eq. 4.14), or 0.9 C_Lmax when that is beyond it."""
    return min(math.sqrt(ac.aero.cd0 / ac.aero.k_induced), 0.9 * ac.aero.cl_max)


def loiter_lift_coefficient(ac: Aircraft) -> float:
    """The book's endurance C_L (C_Di = 3 C_D0), or 0.9 C_Lmax when that is beyond it."""
    return min(math.sqrt(3 * ac.aero.cd0 / ac.aero.k_induced), 0.9 * ac.aero.cl_max)


def loiter(ac: Aircraft, altitude_m: float, reserve_fraction: float = 0.0, dt_s: float = CRUISE_DT_S,
           sample_s: float = 10.0, progress: Progress | None = None) -> FlightResult:
    """Cruise for endurance at the book's endurance C_L (maximum C_L^1.5/C_D: C_Di = 3 C_D0), or
    at 0.9 C_Lmax when that is beyond what the aircraft can fly, said in the message."""
    cl_book = math.sqrt(3 * ac.aero.cd0 / ac.aero.k_induced)
    cl = loiter_lift_coefficient(ac)
    r = cruise(ac, altitude_m, cl=cl, reserve_fraction=reserve_fraction, dt_s=dt_s, sample_s=sample_s,
               maneuver="loiter", progress=progress)
    figures = dict(r.figures)
    figures["cl_book_endurance"] = cl_book
    message = r.message
    if cl < cl_book:
        message += (f"; the book's endurance C_L {cl_book:.3f} is beyond 0.9 C_Lmax, flew "
                    f"C_L = {cl:.3f} instead")
    return FlightResult("loiter", r.status, message, r.history, figures, r.trim)


def glide(ac: Aircraft, altitude_m: float, tas_mps: float | None = None, duration_s: float = 120.0,
          dt_s: float = DEFAULT_DT_S, sample_s: float = 0.5, progress: Progress | None = None) -> FlightResult:
    """Power-off glide at constant airspeed (best-glide by default: the (L/D)max speed).

    The engine is stopped (piston) or the motor unpowered (electric); the propeller windmills.
    Glide ratio and sink rate are averaged over the last half, once the path has settled.
    """
    cl = cruise_lift_coefficient(ac)
    v = tas_mps or ac.speed_for_cl_mps(cl, altitude_m)
    sess, t = _trimmed(ac, altitude_m, v, 0.0, dt_s)
    if not t.success:
        return _failed_trim("glide", t)
    sess["fcs/throttle-cmd-norm"] = 0.0
    if not ac.electric:
        _set_ignition(sess, False)
    _engage(sess, t, PITCH_AIRSPEED, THROTTLE_OFF, tas_mps=v)
    flight = _Flight(sess, ac, "glide", sample_s, progress)
    status, message = flight.fly(duration_s)
    if status == "time_limit":
        status, message = "ok", f"glide: {duration_s:.0f} s power off at {v:.2f} m/s"
    h = flight.history()
    figures: dict[str, float] = {}
    if len(h) > 4:
        half = h["time_s"] >= h["time_s"][0] + 0.5 * (h["time_s"][-1] - h["time_s"][0])
        sink = -float(np.mean(h["climb_rate_mps"][half]))
        horizontal = float(np.mean(h["tas_mps"][half] * np.cos(h["gamma_rad"][half])))
        figures = {
            "glide_ratio": horizontal / sink if sink > 0 else math.nan,  # not gliding: no ratio
            "sink_rate_mps": sink,
            "tas_mps": float(np.mean(h["tas_mps"][half])),
            "altitude_mean_m": float(np.mean(h["altitude_m"][half])),
            "density_kgm3": float(np.mean(h["density_kgm3"][half])),
            "lift_n": float(np.mean(h["lift_n"][half])),
            "drag_n": float(np.mean(h["drag_n"][half])),
            "thrust_n": float(np.mean(h["thrust_n"][half])),
            "weight_n": float(np.mean(h["weight_n"][half])),
        }
    return FlightResult("glide", status, message, h, figures, t)


def best_glide(ac: Aircraft, altitude_m: float, speed_factors: tuple[float, ...] = (0.8, 0.9, 1.0, 1.1, 1.2),
               duration_s: float = 120.0, progress: Progress | None = None) -> GlideSearch:
    """Glides at ``speed_factors`` x the book's (L/D)max speed (1.2 V_stall when that is slower),
    those at least 1.1 V_stall; the best ratio from a parabola through the three best (the
    glide-ratio curve is smooth and flat at its top)."""
    v_ld = ac.speed_for_max_lift_to_drag_mps(altitude_m)
    vs = ac.stall_speed_mps(altitude_m)
    centre = max(v_ld, 1.2 * vs)  # the (L/D)max speed, or the slowest comfortable one above stall
    speeds = [f * centre for f in speed_factors if f * centre >= 1.1 * vs]
    glides = tuple(glide(ac, altitude_m, v, duration_s, progress=progress) for v in speeds)
    ok = [g for g in glides if g.ok and "glide_ratio" in g.figures]
    if len(ok) < 2:
        reason = next((g.message for g in glides if not g.ok), "too few glides above 1.1 V_stall")
        return GlideSearch("failed", f"best glide: {reason}", altitude_m, glides, math.nan, math.nan)
    v_best, ratio_best = peak_of_parabola(np.array([g.figures["tas_mps"] for g in ok]),
                                          np.array([g.figures["glide_ratio"] for g in ok]))
    return GlideSearch("ok", f"best of {len(ok)} power-off glides", altitude_m, glides, ratio_best, v_best)


def stall(ac: Aircraft, altitude_m: float, dt_s: float = DEFAULT_DT_S, sample_s: float = 0.05,
          max_time_s: float = 180.0, progress: Progress | None = None) -> FlightResult:
    """Slow deceleration at idle, wings level, at a controlled rate, until the wing stalls.

    From a trim at 1.3 V_S at ``altitude_m`` the autopilot's stall entry (``ap/stall-entry-on``,
    :data:`~uavflight.autopilot.STALL_ENTRY_RATE_MPS2`) closes the throttle over
    :data:`~uavflight.autopilot.STALL_THROTTLE_RAMP_S` and, under altitude hold, flies the path
    whose angle, at the drag and thrust of the moment, slows the aircraft at the entry rate
    (sin gamma = ((T - D)/m + rate) / g: descending gently, since idle drag alone slows faster).
    The aircraft loses some tens of metres before the stall; the run ends
    :data:`STALL_RECORD_AFTER_S` after alpha first passes the stall angle, or once alpha is
    :data:`STALL_PAST_RAD` past it. The entry runs inside JSBSim, so a flight-test ``stall``
    segment and its exported script fly the same one.

    Figures: :func:`stall_figures` (C_Lmax and the 1-g stall speed, the book's; the minimum
    speed and the entry rate, the certification definition a handbook prints). Trim's failure
    speed is not the stall speed (the controls run out first), so the stall is flown.
    """
    v0 = 1.3 * ac.stall_speed_mps(altitude_m)
    sess, t = _trimmed(ac, altitude_m, v0, 0.0, dt_s)
    if not t.success:
        return _failed_trim("stall", t)
    _engage(sess, t, PITCH_ALTITUDE, THROTTLE_OFF, altitude_m=altitude_m)
    sess["ap/stall-entry-throttle"] = t.throttle
    sess["fcs/throttle-cmd-norm"] = 0.0  # the entry's ramp (ap/throttle-cmd-norm) now sets the throttle
    sess["ap/stall-entry-on"] = 1
    flight = _Flight(sess, ac, "stall", sample_s, progress, allow_stall=True)
    i_alpha, i_alt, i_t = (flight.index(n) for n in ("alpha_rad", "altitude_m", "time_s"))
    alpha_past = ac.aero.alpha_stall_rad + STALL_PAST_RAD
    stalled_at = [math.inf]

    def stop(row: np.ndarray) -> str | None:
        if row[i_alpha] > ac.aero.alpha_stall_rad:
            stalled_at[0] = min(stalled_at[0], row[i_t])
        if row[i_alpha] > alpha_past or row[i_t] - stalled_at[0] > STALL_RECORD_AFTER_S:
            return "ok"
        if row[i_alt] < altitude_m - STALL_HEIGHT_ALLOWANCE_M:
            return "ok"
        return None

    status, message = flight.fly(max_time_s, stop)
    sess["ap/stall-entry-on"] = 0
    h = flight.history()
    figures = stall_figures(ac, h)
    if figures:
        cl_max = figures["cl_max"]
        if status == "ok" and float(np.max(h["alpha_rad"])) < ac.aero.alpha_stall_rad:
            status = "stall_not_reached"
            message = (f"stall: the aircraft sank {STALL_HEIGHT_ALLOWANCE_M:.0f} m before alpha reached the stall "
                       f"angle {math.degrees(ac.aero.alpha_stall_rad):.1f} deg (highest "
                       f"{math.degrees(float(np.max(h['alpha_rad']))):.1f} deg); C_L peaked at {cl_max:.3f}")
        elif status == "ok":
            message = (f"stall: C_Lmax {cl_max:.3f} reached at alpha "
                       f"{math.degrees(figures['alpha_at_cl_max_rad']):.1f} deg")
        elif status == "time_limit":
            message = f"stall: the elevator could not reach the stall within the time limit; C_L peaked at {cl_max:.3f}"
    return FlightResult("stall", status, message, h, figures, t)


__all__ = [
    "best_glide",
    "ceilings",
    "climb",
    "climb_curve",
    "cruise",
    "cruise_lift_coefficient",
    "glide",
    "loiter",
    "loiter_lift_coefficient",
    "max_level_speed",
    "open_session",
    "stall",
    "steady_climb",
    "trim",
    "trimmed_session",
]
