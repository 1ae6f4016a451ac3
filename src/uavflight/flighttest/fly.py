"""Flying the plan: Python steps one JSBSim session through each segment's stages."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping

import numpy as np

from .. import units as u
from ..fdm import STANDARD_CHANNELS, Recorder, Session
from ..figures import cruise_figures, stall_figures
from ..jsbsim_xml.script import (
    Const,
    Test,
    apply_sets,
    evaluate,
)
from ..maneuvers import BATTERY_CHANNELS, FUEL_CHANNELS, trimmed_session
from ..model import Aircraft
from ..results import FlightResult, TimeHistory, TrimResult
from .language import (
    DEPARTED_ANGLE_RAD,
    DT_S,
    ELECTRIC_SPINUP_S,
    MID_FLIGHT_SPINUP_S,
    STALLED_PAST_RAD,
    ClimbSegment,
    CruiseSegment,
    ElevatorDoublet,
    GlideSegment,
    Segment,
    StallSegment,
    TrimSegment,
)
from .plan import AUTOPILOT_OFF, ENERGY_J, LOCAL_PREFIX, FlightPlan, SegmentProgram

_PY_OPS: dict[str, Callable[[float, float], bool]] = {
    "ge": lambda a, b: a >= b, "le": lambda a, b: a <= b, "gt": lambda a, b: a > b,
    "lt": lambda a, b: a < b, "eq": lambda a, b: a == b, "ne": lambda a, b: a != b,
}


class _Properties:
    """The session's properties, and the plan's own (``uavflight/*``) kept in Python."""

    def __init__(self, sess: Session):
        self.sess = sess
        self.local: dict[str, float] = {}

    def get(self, name: str) -> float:
        return self.local[name] if name.startswith(LOCAL_PREFIX) else self.sess[name]

    def put(self, name: str, value: float) -> None:
        if name.startswith(LOCAL_PREFIX):
            self.local[name] = value
        else:
            self.sess[name] = value

    def reader(self, name: str) -> Callable[[], float]:
        if name.startswith(LOCAL_PREFIX):
            local = self.local
            return lambda: local[name]
        return self.sess.node(name).get_double_value

    def test(self, t: Test) -> Callable[[], bool]:
        left, op = self.reader(t.prop), _PY_OPS[t.op]
        if isinstance(t.value, Const):
            value = t.value.value
            return lambda: op(left(), value)
        right = self.reader(t.value.name)
        return lambda: op(left(), right())


def _recorded_channels(ac: Aircraft):
    return (*STANDARD_CHANNELS, *(BATTERY_CHANNELS if ac.electric else FUEL_CHANNELS))


def _not_flown(seg: Segment, why: str) -> FlightResult:
    return FlightResult(seg.kind, "not_flown", f"{seg.name}: not flown: {why}", TimeHistory({}), {}, None)


class _PlanFlight:
    """Flies a :class:`FlightPlan` in one session: every end test after every step, a sample
    every ``sample_s``, departure checks (as maneuvers' flights) on every sample."""

    def __init__(self, plan: FlightPlan, ac: Aircraft):
        self.plan, self.ac = plan, ac
        self.alpha_limit = ac.aero.alpha_stall_rad + STALLED_PAST_RAD

    def fly(self) -> tuple[TrimResult, dict[str, FlightResult]]:
        ac, script = self.ac, self.plan.script
        init = script.initial
        sess, first = trimmed_session(ac, init.altitude_m, init.tas_mps, math.radians(init.gamma_deg), DT_S,
                                      electric_spinup_s=ELECTRIC_SPINUP_S)
        flights: dict[str, FlightResult] = {}
        if not first.success:
            for prog in self.plan.programs:
                flights[prog.segment.name] = _not_flown(prog.segment, f"the initial trim failed: {first.message}")
            return first, flights
        props = _Properties(sess)
        n_sample = max(1, round(script.sample_s / sess.dt_s))
        stopped: str | None = None
        for prog in self.plan.programs:
            seg = prog.segment
            if stopped is not None:
                flights[seg.name] = _not_flown(seg, stopped)
                continue
            seg_trim = first if prog.index == 0 and isinstance(seg, TrimSegment) else None
            if prog.trim is not None:
                saved = sess[ENERGY_J] if self.ac.electric else None
                h_m = evaluate(prog.trim.altitude_ft, props.get) * u.FOOT
                v = evaluate(prog.trim.vt_fps, props.get) * u.FOOT
                apply_sets(AUTOPILOT_OFF, props.get, props.put)  # the trim sees what the first one saw
                sess, seg_trim = trimmed_session(ac, h_m, v, prog.trim.gamma_rad, DT_S, session=sess,
                                                 electric_spinup_s=MID_FLIGHT_SPINUP_S)
                if saved is not None:  # the trim resets the counter; the battery has not been recharged
                    sess[ENERGY_J] = saved
                if not seg_trim.success:
                    flights[seg.name] = FlightResult(seg.kind, "trim_failed", f"{seg.name}: {seg_trim.message}",
                                                     TimeHistory({}), {}, seg_trim)
                    stopped = f"the trim of {seg.name!r} failed"
                    continue
            rec = Recorder(sess, _recorded_channels(ac))
            status, message = self._fly_program(prog, sess, props, rec, n_sample)
            history = TimeHistory(rec.arrays())
            if status == "ok" and isinstance(seg, CruiseSegment) and seg.reserve_fraction is not None \
                    and np.ptp(history["time_s"]) == 0.0:
                status, message = "reserve_at_start", (
                    f"the {'battery energy' if ac.electric else 'fuel'} was already down to "
                    f"{seg.reserve_fraction:.0%} of the usable when the segment started")
            figures = segment_figures(ac, seg, history)
            if status == "ok":
                message = _ok_message(seg, figures, message)
            flights[seg.name] = FlightResult(seg.kind, status, f"{seg.name}: {message}", history, figures, seg_trim)
            if status != "ok":
                stopped = f"{seg.name!r} ended with {status}"
        return first, flights

    def _fly_program(self, prog: SegmentProgram, sess: Session, props: _Properties, rec: Recorder,
                     n_sample: int) -> tuple[str, str]:
        names = [c.name for c in rec.channels]
        idx = tuple(names.index(k) for k in ("altitude_m", "phi_rad", "theta_rad", "alpha_rad"))
        terrain_m = sess["position/terrain-elevation-asl-ft"] * u.FOOT
        run = sess.step  # JSBSim's own run(): the loop below is the segment's whole cost
        t0 = sess.sim_time_s
        rec.sample()
        k = 0
        for j, stage in enumerate(prog.stages):
            apply_sets(stage.sets, props.get, props.put)
            ends = [(e, props.test(e.test)) for e in stage.ends]
            fired = next((e for e, t in ends if t()), None)
            last = j == len(prog.stages) - 1
            while fired is None:
                run()
                k += 1
                for e, t in ends:
                    if t():
                        fired = e
                        break
                ends_segment = fired is not None and (last or fired.status != "ok")
                if k % n_sample == 0 and not ends_segment:  # the segment's last sample is taken below
                    why = self._departure(rec.sample(), sess.sim_time_s - t0, prog.allow_stall, terrain_m, idx)
                    if why is not None:
                        return why
            if fired.status != "ok":
                rec.sample()
                return fired.status, fired.message
        rec.sample()
        return "ok", fired.message if prog.stages else ""


    def _departure(self, row: np.ndarray, elapsed: float, allow_stall: bool, terrain_m: float,
                   idx: tuple[int, int, int, int]) -> tuple[str, str] | None:
        """The checks of maneuvers' flights on one sample: NaN, ground, bank or pitch past 60 deg,
        alpha far past the stall (outside a stall segment)."""
        i_alt, i_phi, i_theta, i_alpha = idx
        if not np.all(np.isfinite(row)):
            return "diverged", f"the state became NaN/inf at t = {elapsed:.1f} s"
        if row[i_alt] - terrain_m < 1.0:
            return "ground", f"hit the ground at t = {elapsed:.1f} s"
        if abs(row[i_phi]) > DEPARTED_ANGLE_RAD or abs(row[i_theta]) > DEPARTED_ANGLE_RAD:
            return "departed", (f"departed controlled flight at t = {elapsed:.1f} s (bank "
                                f"{math.degrees(row[i_phi]):.0f} deg, pitch {math.degrees(row[i_theta]):.0f} deg)")
        if not allow_stall and row[i_alpha] > self.alpha_limit:
            return "departed", f"stalled at t = {elapsed:.1f} s (alpha {math.degrees(row[i_alpha]):.1f} deg)"
        return None


def fly_plan(plan: FlightPlan, ac: Aircraft) -> tuple[TrimResult, dict[str, FlightResult]]:
    """Fly ``plan`` in one JSBSim session: the initial trim, then every segment in order.

    Returns the initial trim and one :class:`~uavflight.results.FlightResult` per segment, by
    name; a segment after one that did not end "ok" (or after a failed trim) is "not_flown".
    """
    return _PlanFlight(plan, ac).fly()


def _ok_message(seg: Segment, f: Mapping[str, float], how: str) -> str:
    t = f.get("duration_s", math.nan)
    if isinstance(seg, ClimbSegment):
        return f"reached {seg.to_altitude_m:g} m in {t:.1f} s"
    if isinstance(seg, CruiseSegment):
        return f"{how}: {f.get('ground_distance_m', math.nan) / 1000:.2f} km in {t:.1f} s"
    if isinstance(seg, GlideSegment):
        return f"glided to {seg.to_altitude_m:g} m in {t:.1f} s, glide ratio {f.get('glide_ratio', math.nan):.3f}"
    if isinstance(seg, StallSegment):
        return (f"{how}: C_Lmax {f.get('cl_max', math.nan):.4f} at alpha "
                f"{math.degrees(f.get('alpha_at_cl_max_rad', math.nan)):.2f} deg; minimum "
                f"{f.get('minimum_eas_mps', math.nan):.2f} m/s EAS, entered at "
                f"{f.get('deceleration_mps2', math.nan) / u.KNOT:.2f} kt/s")
    if isinstance(seg, ElevatorDoublet):
        return f"doublet +-{abs(seg.amplitude_deg):g} deg over {seg.duration_s:g} s, then {seg.hold_s:g} s free"
    return f"{how} ({t:.1f} s)"


def segment_figures(ac: Aircraft, seg: Segment, h: TimeHistory) -> dict[str, float]:
    """A flown segment's figures from its history [SI]: duration, altitude and speed at both ends,
    fuel or energy used, and the kind's own (climb time; cruise's :func:`~uavflight.maneuvers.
    cruise_figures`; glide ratio and sink rate over the second half; C_Lmax and stall speed)."""
    if len(h) < 2:
        return {}
    t = h["time_s"]
    f: dict[str, float] = {
        "duration_s": float(t[-1] - t[0]),
        "altitude_start_m": float(h["altitude_m"][0]), "altitude_end_m": float(h["altitude_m"][-1]),
        "tas_start_mps": float(h["tas_mps"][0]), "tas_end_mps": float(h["tas_mps"][-1]),
        "ground_distance_m": float(h["distance_m"][-1] - h["distance_m"][0]),
    }
    if ac.electric:
        f["energy_used_j"] = float(h["battery_energy_used_j"][-1] - h["battery_energy_used_j"][0])
    else:
        f["fuel_used_kg"] = float(h["fuel_kg"][0] - h["fuel_kg"][-1])
    if isinstance(seg, ClimbSegment):
        f.update(time_to_climb_s=f["duration_s"], from_altitude_m=f["altitude_start_m"],
                 to_altitude_m=min(seg.to_altitude_m, f["altitude_end_m"]),
                 tas_mps=seg.tas_mps if seg.tas_mps is not None else float(np.mean(h["tas_mps"])))
    elif isinstance(seg, CruiseSegment) and len(h) > 2:
        f.update(cruise_figures(ac, h))
    elif isinstance(seg, GlideSegment) and len(h) > 4:
        # as maneuvers.glide: averages over the second half, once the path has settled
        half = t >= t[0] + 0.5 * (t[-1] - t[0])
        sink = -float(np.mean(h["climb_rate_mps"][half]))
        horizontal = float(np.mean(h["tas_mps"][half] * np.cos(h["gamma_rad"][half])))
        f.update(glide_ratio=horizontal / sink if sink > 0 else math.inf, sink_rate_mps=sink,
                 tas_mps=float(np.mean(h["tas_mps"][half])), altitude_mean_m=float(np.mean(h["altitude_m"][half])),
                 density_kgm3=float(np.mean(h["density_kgm3"][half])), lift_n=float(np.mean(h["lift_n"][half])),
                 drag_n=float(np.mean(h["drag_n"][half])), thrust_n=float(np.mean(h["thrust_n"][half])),
                 weight_n=float(np.mean(h["weight_n"][half])))
    elif isinstance(seg, StallSegment):
        f.update(stall_figures(ac, h))  # as maneuvers.stall, which flies the same entry
    return f
