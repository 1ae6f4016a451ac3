"""The plan: each segment as the properties it sets when it starts and the tests that end it."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .. import units as u
from ..atmosphere import density
from ..autopilot import PITCH_AIRSPEED, PITCH_ALTITUDE, PITCH_OFF, THROTTLE_AIRSPEED, THROTTLE_OFF
from ..jsbsim_xml.propulsion import ignition
from ..jsbsim_xml.script import (
    Const,
    Difference,
    Expr,
    Prop,
    Set,
    Sum,
    Test,
)
from ..maneuvers import (
    STALL_HEIGHT_ALLOWANCE_M,
    STALL_PAST_RAD,
    STALL_RECORD_AFTER_S,
    cruise_lift_coefficient,
    loiter_lift_coefficient,
    steady_climb,
    trim,
)
from ..model import Aircraft
from .language import (
    DEFAULT_RESERVE_MAX_S,
    DT_S,
    HEADING_RAD,
    ClimbSegment,
    CruiseSegment,
    ElevatorDoublet,
    FlightTestScript,
    GlideSegment,
    Segment,
    StallSegment,
    ThrottleStep,
    TrimSegment,
)
from .parse import _plan_altitudes

# A flight is planned before it is flown: for each segment, the properties it sets when it starts
# (constants or functions of the state at that moment) and the tests that end it. Python flies the
# plan by setting those properties between JSBSim steps and testing the ends after every step; the
# export writes the same plan as JSBSim events, so both runs switch modes at the same step.

# JSBSim properties the plan reads and sets.
H_FT, VT_FPS, THETA, GAMMA = "position/h-sl-ft", "velocities/vt-fps", "attitude/theta-rad", "flight-path/gamma-rad"
TIME_S, DISTANCE_M, ALPHA = "simulation/sim-time-sec", "position/distance-from-start-mag-mt", "aero/alpha-rad"
FUEL_LBS, ENERGY_J = "propulsion/total-fuel-lbs", "systems/battery/energy-used-j"
THROTTLE_CMD, THROTTLE_POS = "fcs/throttle-cmd-norm", "fcs/throttle-pos-norm"
ELEVATOR_CMD, AP_ELEVATOR = "fcs/elevator-cmd-norm", "ap/elevator-cmd-norm"
# The plan's own bookkeeping (script-local properties in the export, a dict in Python).
LOCAL_PREFIX = "uavflight/"
SEGMENT_PROP, PHASE_PROP = "uavflight/segment", "uavflight/phase"
STAGE_END_S, DISTANCE_END_M = "uavflight/stage-end-s", "uavflight/distance-end-mt"
STALL_FLOOR_FT, ELEVATOR_BASE = "uavflight/stall-floor-ft", "uavflight/elevator-base-norm"
ENERGY_SAVED_J = "uavflight/energy-saved-j"


@dataclass(frozen=True)
class EndTest:
    """One way a stage ends: when ``test`` holds, with ``status`` ("ok", or why the segment failed)."""

    status: str
    test: Test
    message: str


@dataclass(frozen=True)
class Stage:
    """A part of a segment with fixed modes: what it sets at its start and what ends it."""

    sets: tuple[Set, ...]
    ends: tuple[EndTest, ...]
    duration_limit_s: float  # the longest it can last [s]


@dataclass(frozen=True)
class TrimStep:
    """A trim at the start of a segment, at values in JSBSim's units (ft, ft/s) read when it starts."""

    altitude_ft: Expr
    vt_fps: Expr
    gamma_rad: float


@dataclass(frozen=True)
class SegmentProgram:
    segment: Segment
    index: int
    trim: TrimStep | None
    stages: tuple[Stage, ...]
    allow_stall: bool = False

    @property
    def duration_limit_s(self) -> float:
        return sum(s.duration_limit_s for s in self.stages)


@dataclass(frozen=True)
class FlightPlan:
    """A script planned for an aircraft: one program per segment, and how the feed-forward values
    (attitudes and throttles from trims at the planned conditions) were found."""

    script: FlightTestScript
    electric: bool
    dt_s: float
    programs: tuple[SegmentProgram, ...]
    notes: tuple[str, ...]


def _k(x: float) -> Const:
    return Const(float(x))


_LEVEL_THETA = Difference(Prop(THETA), Prop(GAMMA))  # the attitude of level flight at the current alpha


def _autopilot_base() -> list[Set]:
    """Wings level on heading (propeller torque rolls the aircraft), yaw damper on."""
    return [Set("ap/wings-level-on", _k(1)), Set("ap/roll-cmd-rad", _k(0)), Set("ap/heading-hold-on", _k(1)),
            Set("ap/heading-cmd-rad", _k(HEADING_RAD)), Set("ap/yaw-damper-on", _k(1))]


def _timer(duration_s: float, dt_s: float) -> Set:
    """The stage's end time: now + duration less half a step, so both runs end on the same step."""
    return Set(STAGE_END_S, Sum((Prop(TIME_S), _k(duration_s - 0.5 * dt_s))))


def _time_is_up(status: str, message: str) -> EndTest:
    return EndTest(status, Test(TIME_S, "ge", Prop(STAGE_END_S)), message)


def _energy_out(ac: Aircraft) -> EndTest:
    if ac.electric:
        usable = ac.spec.propulsion.battery.usable_energy_j
        return EndTest("energy_out", Test(ENERGY_J, "ge", _k(usable)), "the usable battery energy ran out")
    return EndTest("energy_out", Test(FUEL_LBS, "le", _k(0.0)), "the fuel ran out")


def _reserve_reached(ac: Aircraft, reserve: float) -> EndTest:
    what = f"until {reserve:.0%} of the usable {'energy' if ac.electric else 'fuel'} remained"
    if ac.electric:
        limit = ac.spec.propulsion.battery.usable_energy_j * (1.0 - reserve)
        return EndTest("ok", Test(ENERGY_J, "ge", _k(limit)), what)
    return EndTest("ok", Test(FUEL_LBS, "le", _k(ac.spec.mass.fuel_kg * reserve / u.POUND_MASS)), what)


def _ignition(on: bool) -> list[Set]:
    return [Set(name, _k(value)) for name, value in ignition(on)]


def _restart_engine() -> list[Set]:
    """A piston engine stopped (for a glide, or by run_ic): ignition on and JSBSim's instant start."""
    return [*_ignition(True), Set("propulsion/set-running", _k(-1))]


def _pitch(mode: int, prev: int, reference: Expr) -> list[Set]:
    """Engage a pitch mode. A mode that carries on keeps its reference attitude, target and
    integrator (bumpless); a mode engaged afresh starts its integrator at zero (the PID's trigger
    resets it while the mode is off) from ``reference``, and altitude hold from where it is."""
    if mode == prev and mode != PITCH_OFF:
        return []
    sets = [Set("ap/theta-ref-rad", reference)]
    if mode == PITCH_ALTITUDE:
        sets.append(Set("ap/altitude-cmd-ft", Prop(H_FT)))
    return [*sets, Set("ap/pitch-mode", _k(mode))]


def _throttle_airspeed(prev: int, feed_forward: Expr) -> list[Set]:
    """Airspeed on throttle: the feed-forward throttle when the loop engages; kept when it carries on."""
    if prev == THROTTLE_AIRSPEED:
        return []
    return [Set(THROTTLE_CMD, feed_forward), Set("ap/throttle-mode", _k(THROTTLE_AIRSPEED))]


def _throttle_fixed(value: Expr) -> list[Set]:
    return [Set(THROTTLE_CMD, value), Set("ap/throttle-mode", _k(THROTTLE_OFF))]


#: Everything the autopilot does, off: what a trim sees (the initial trim, before any segment, too).
AUTOPILOT_OFF: tuple[Set, ...] = (
    Set("ap/pitch-mode", Const(PITCH_OFF)), Set("ap/throttle-mode", Const(THROTTLE_OFF)),
    Set("ap/cl-hold-on", Const(0)), Set("ap/wings-level-on", Const(0)), Set("ap/heading-hold-on", Const(0)),
    Set("ap/yaw-damper-on", Const(0)), Set("ap/stall-entry-on", Const(0)), Set(ELEVATOR_CMD, Const(0)))


def plan_flight(script: FlightTestScript, ac: Aircraft) -> FlightPlan:
    """The program of every segment of ``script`` for the generated aircraft ``ac``.

    Feed-forward values come from trims at the planned conditions (targets, full-fuel weight),
    so the loops start near the new steady state: a climb's pitch attitude from the steady
    full-throttle climb, a cruise's throttle from the level trim, a glide's path angle from the
    book's polar. Where such a trim fails, the current value is held instead (said in the notes).
    A loop that carries on from one segment to the next keeps its state (bumpless); airspeed on
    elevator from a climb into a glide is re-engaged after one step with the pitch loop off.
    """
    dt = DT_S
    planned = _plan_altitudes(script.initial, script.segments)
    tas = script.initial.tas_mps
    gamma_now = script.initial.gamma_deg
    engine_off = False
    pitch, throttle_mode = PITCH_OFF, THROTTLE_OFF  # after the initial trim
    notes: list[str] = []
    programs: list[SegmentProgram] = []
    for i, (seg, p) in enumerate(zip(script.segments, planned, strict=True)):
        sets: list[Set] = [Set(SEGMENT_PROP, _k(i + 1)), *_autopilot_base()]
        restart = _restart_engine() if engine_off and not ac.electric else []
        stages: list[Stage] = []
        trim_step = None
        allow_stall = False
        if pitch == PITCH_AIRSPEED and isinstance(seg, ClimbSegment | GlideSegment):
            stages.append(Stage((*sets, Set("ap/pitch-mode", _k(PITCH_OFF)), _timer(dt, dt)),
                                (_time_is_up("ok", "pitch loop re-engaged"),), dt))
            sets, pitch = [], PITCH_OFF
        if isinstance(seg, TrimSegment):
            first_as_initial = (i == 0 and seg.altitude_m is None and seg.tas_mps is None
                                and seg.gamma_deg == script.initial.gamma_deg)
            if not first_as_initial:
                trim_step = TrimStep(Prop(H_FT) if seg.altitude_m is None else _k(seg.altitude_m / u.FOOT),
                                     Prop(VT_FPS) if seg.tas_mps is None else _k(seg.tas_mps / u.FOOT),
                                     math.radians(seg.gamma_deg))
                engine_off = False  # the trim starts the engine
                gamma_now = seg.gamma_deg
                pitch, throttle_mode = PITCH_OFF, THROTTLE_OFF  # switched off for the trim
            sets += [Set("ap/cl-hold-on", _k(0)), Set(ELEVATOR_CMD, _k(0)), Set("ap/airspeed-cmd-fps", Prop(VT_FPS))]
            if gamma_now == 0.0:
                sets += _pitch(PITCH_ALTITUDE, pitch, Prop(THETA)) + _throttle_airspeed(throttle_mode,
                                                                                       Prop(THROTTLE_CMD))
                pitch, throttle_mode = PITCH_ALTITUDE, THROTTLE_AIRSPEED
            else:  # a trimmed climb or descent: the trim's throttle, airspeed on elevator
                sets += _pitch(PITCH_AIRSPEED, pitch, Prop(THETA)) + _throttle_fixed(Prop(THROTTLE_CMD))
                pitch, throttle_mode = PITCH_AIRSPEED, THROTTLE_OFF
            sets.append(_timer(seg.hold_s, dt))
            stages.append(Stage(tuple(sets), (_time_is_up("ok", f"held {seg.hold_s:g} s"), _energy_out(ac)),
                                seg.hold_s))
            tas = seg.tas_mps or tas
        elif isinstance(seg, ClimbSegment):
            v = seg.tas_mps or tas
            point = steady_climb(ac, p.start_m, v)
            if point.status == "ok" and point.trim is not None:
                theta: Expr = _k(point.trim.theta_rad)
                notes.append(f"{seg.name}: pitch attitude {math.degrees(point.trim.theta_rad):.3f} deg from the steady "
                             f"full-throttle climb trimmed at {p.start_m:g} m, {v:g} m/s")
            else:
                theta = Prop(THETA)
                notes.append(f"{seg.name}: no steady climb at {p.start_m:g} m, {v:g} m/s ({point.message}); the "
                             "climb starts from the current attitude")
            sets += [*restart, *_throttle_fixed(_k(1)), Set("ap/cl-hold-on", _k(0)),
                     Set("ap/airspeed-cmd-fps", Prop(VT_FPS) if seg.tas_mps is None else _k(v / u.FOOT)),
                     *_pitch(PITCH_AIRSPEED, pitch, theta), Set(ELEVATOR_CMD, _k(0)), _timer(seg.max_time_s, dt)]
            engine_off, pitch, throttle_mode = False, PITCH_AIRSPEED, THROTTLE_OFF
            stages.append(Stage(tuple(sets), (
                EndTest("ok", Test(H_FT, "ge", _k(seg.to_altitude_m / u.FOOT)), f"reached {seg.to_altitude_m:g} m"),
                _energy_out(ac),
                _time_is_up("time_limit", f"did not reach {seg.to_altitude_m:g} m in {seg.max_time_s:g} s"),
            ), seg.max_time_s))
            tas = v
        elif isinstance(seg, CruiseSegment):
            cl = seg.cl
            if seg.kind == "loiter":
                cl = loiter_lift_coefficient(ac)
            elif cl is None and seg.tas_mps is None:
                cl = cruise_lift_coefficient(ac)
            v = seg.tas_mps if seg.tas_mps is not None else ac.speed_for_cl_mps(cl, p.start_m)
            if throttle_mode != THROTTLE_AIRSPEED:
                level = trim(ac, p.start_m, v)
                if level.success:
                    feed: Expr = _k(level.throttle)
                    notes.append(f"{seg.name}: throttle {level.throttle:.4f} from the level trim at {p.start_m:g} m, "
                                 f"{v:.3f} m/s")
                else:
                    feed = Prop(THROTTLE_POS)
                    notes.append(f"{seg.name}: no level trim at {p.start_m:g} m, {v:.3f} m/s ({level.message}); "
                                 "the throttle starts where it is")
            else:
                feed = Prop(THROTTLE_CMD)
            sets += [*restart, *_throttle_airspeed(throttle_mode, feed)]
            if cl is not None:
                sets += [Set("ap/cl-cmd", _k(cl)), Set("ap/cl-hold-on", _k(1))]
            else:
                sets += [Set("ap/cl-hold-on", _k(0)), Set("ap/airspeed-cmd-fps", _k(v / u.FOOT))]
            sets += [*_pitch(PITCH_ALTITUDE, pitch, _LEVEL_THETA), Set(ELEVATOR_CMD, _k(0))]
            engine_off, pitch, throttle_mode = False, PITCH_ALTITUDE, THROTTLE_AIRSPEED
            ends: list[EndTest] = []
            if seg.time_s is not None:
                limit = seg.time_s
                sets.append(_timer(seg.time_s, dt))
                ends += [_time_is_up("ok", f"flew {seg.time_s:g} s"), _energy_out(ac)]
            else:
                if seg.distance_m is not None:
                    limit = seg.max_time_s or 4.0 * seg.distance_m / v
                    sets.append(Set(DISTANCE_END_M, Sum((Prop(DISTANCE_M), _k(seg.distance_m)))))
                    ends += [EndTest("ok", Test(DISTANCE_M, "ge", Prop(DISTANCE_END_M)),
                                     f"flew {seg.distance_m:g} m over the ground"), _energy_out(ac)]
                else:
                    limit = seg.max_time_s or DEFAULT_RESERVE_MAX_S
                    ends.append(_reserve_reached(ac, seg.reserve_fraction))
                sets.append(_timer(limit, dt))
                ends.append(_time_is_up("time_limit", f"did not reach its end in {limit:g} s"))
            stages.append(Stage(tuple(sets), tuple(ends), limit))
            tas = v
        elif isinstance(seg, GlideSegment):
            cl_ld = cruise_lift_coefficient(ac)
            v = seg.tas_mps if seg.tas_mps is not None else ac.speed_for_cl_mps(cl_ld, p.start_m)
            cl_v = cl_ld if seg.tas_mps is None else (ac.geometry.gross_mass_kg * u.G0 / (
                0.5 * density(p.start_m) * v**2 * ac.spec.wing.area_m2))
            gamma_est = -math.atan((ac.aero.cd0 + ac.aero.k_induced * cl_v**2) / cl_v)  # tan(gamma) = -D/L
            notes.append(f"{seg.name}: path angle {math.degrees(gamma_est):.3f} deg from the book's polar at C_L "
                         f"{cl_v:.3f} as the attitude's feed-forward")
            sets += _throttle_fixed(_k(0))
            if not ac.electric:
                sets += _ignition(False)
                engine_off = True
            sets += [Set("ap/cl-hold-on", _k(0)), Set("ap/airspeed-cmd-fps", _k(v / u.FOOT)),
                     *_pitch(PITCH_AIRSPEED, pitch, Sum((_LEVEL_THETA, _k(gamma_est)))),
                     Set(ELEVATOR_CMD, _k(0)), _timer(seg.max_time_s, dt)]
            pitch, throttle_mode = PITCH_AIRSPEED, THROTTLE_OFF
            stages.append(Stage(tuple(sets), (
                EndTest("ok", Test(H_FT, "le", _k(seg.to_altitude_m / u.FOOT)), f"reached {seg.to_altitude_m:g} m"),
                _time_is_up("time_limit", f"did not reach {seg.to_altitude_m:g} m in {seg.max_time_s:g} s"),
            ), seg.max_time_s))
            tas = v
        elif isinstance(seg, StallSegment):
            # maneuvers.stall's entry (14 CFR 23.201): the autopilot's stall entry closes the
            # throttle from its setting now and, under altitude hold, flies the descending path of a
            # 0.9 kt/s deceleration from the altitude held (ap/altitude-cmd-ft: the one held on, or
            # the altitude now when altitude hold engages here); then STALL_RECORD_AFTER_S more once
            # alpha passes the stall
            allow_stall = True
            sets += [Set("ap/stall-entry-throttle", Prop("systems/throttle/demand-norm")),
                     *_throttle_fixed(_k(0)), Set("ap/cl-hold-on", _k(0)),
                     *_pitch(PITCH_ALTITUDE, pitch, _LEVEL_THETA), Set(ELEVATOR_CMD, _k(0)),
                     Set("ap/stall-entry-on", _k(1)),
                     Set(STALL_FLOOR_FT, Difference(Prop(H_FT), _k(STALL_HEIGHT_ALLOWANCE_M / u.FOOT))),
                     _timer(seg.max_time_s, dt)]
            pitch, throttle_mode = PITCH_ALTITUDE, THROTTLE_OFF
            floor = f"lost {STALL_HEIGHT_ALLOWANCE_M:g} m"
            stages += [
                Stage(tuple(sets), (
                    EndTest("ok", Test(ALPHA, "gt", _k(ac.aero.alpha_stall_rad)), "alpha passed the stall"),
                    EndTest("stall_not_reached", Test(H_FT, "lt", Prop(STALL_FLOOR_FT)),
                            f"{floor} before alpha reached the stall angle"),
                    _time_is_up("time_limit", f"did not stall in {seg.max_time_s:g} s"),
                ), seg.max_time_s),
                Stage((_timer(STALL_RECORD_AFTER_S, dt),), (
                    EndTest("ok", Test(ALPHA, "gt", _k(ac.aero.alpha_stall_rad + STALL_PAST_RAD)), "stalled"),
                    _time_is_up("ok", "stalled"),
                    EndTest("ok", Test(H_FT, "lt", Prop(STALL_FLOOR_FT)), f"stalled; {floor}"),
                ), STALL_RECORD_AFTER_S),
            ]
        elif isinstance(seg, ElevatorDoublet):
            a = math.radians(seg.amplitude_deg) / ac.aero.elevator_limit_rad
            half = 0.5 * seg.duration_s
            stick = Sum((Prop(ELEVATOR_CMD), Prop(AP_ELEVATOR)))  # the elevator the autopilot was holding
            sets += [Set(ELEVATOR_BASE, stick), Set(ELEVATOR_CMD, Sum((stick, _k(a)))),
                     *_throttle_fixed(Prop("systems/throttle/demand-norm")), Set("ap/pitch-mode", _k(PITCH_OFF)),
                     Set("ap/cl-hold-on", _k(0)), _timer(half, dt)]
            pitch, throttle_mode = PITCH_OFF, THROTTLE_OFF
            stages += [
                Stage(tuple(sets), (_time_is_up("ok", "first half"),), half),
                Stage((Set(ELEVATOR_CMD, Sum((Prop(ELEVATOR_BASE), _k(-a)))), _timer(half, dt)),
                      (_time_is_up("ok", "second half"),), half),
                Stage((Set(ELEVATOR_CMD, Prop(ELEVATOR_BASE)), _timer(seg.hold_s, dt)),
                      (_time_is_up("ok", f"{seg.hold_s:g} s free response"),), seg.hold_s),
            ]
        elif isinstance(seg, ThrottleStep):
            sets += [*restart, *_throttle_fixed(_k(seg.to)), Set("ap/cl-hold-on", _k(0)), Set(ELEVATOR_CMD, _k(0))]
            engine_off = False
            if seg.pitch_hold == "altitude":
                sets += _pitch(PITCH_ALTITUDE, pitch, _LEVEL_THETA)
                pitch = PITCH_ALTITUDE
            else:
                sets += [Set("ap/airspeed-cmd-fps", Prop(VT_FPS)), *_pitch(PITCH_AIRSPEED, pitch, Prop(THETA))]
                pitch = PITCH_AIRSPEED
            throttle_mode = THROTTLE_OFF
            sets.append(_timer(seg.duration_s, dt))
            stages.append(Stage(tuple(sets), (_time_is_up("ok", f"throttle {seg.to:g} for {seg.duration_s:g} s"),
                                              _energy_out(ac)), seg.duration_s))
        programs.append(SegmentProgram(seg, i, trim_step, tuple(stages), allow_stall))
    return FlightPlan(script, ac.electric, dt, tuple(programs), tuple(notes))
