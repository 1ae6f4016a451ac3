"""A flight-test script as a :class:`~uavflight.plan.Plan`: one builder per segment kind.

Each builder turns its segment into a :class:`~uavflight.plan.Program` (what each stage sets when
it starts, the tests that end it), given the flight so far: which autopilot modes are engaged,
whether the engine is stopped, the airspeed and path angle last trimmed or commanded. A new
segment kind is one builder registered in :data:`BUILDERS`.

A climb, cruise (loiter, cruise-climb), glide or stall segment takes its stages from the builder
the main job's maneuver uses (:func:`uavflight.maneuvers.climb_stage`, ``cruise_stage`` with
``leg_ends``, ``glide_stage``, ``stall_stages``), handing it the modes engaged so far and the
feed-forward below; the segment adds only what a script has: its bookkeeping sets, the stick
centred, a stopped engine restarted, its end conditions and its notes.

Feed-forward values come from trims at the planned conditions (targets, full-fuel weight), so the
loops start near the new steady state: a climb's pitch attitude from the steady full-throttle
climb, a cruise's throttle from the level trim, a glide's path angle from the book's polar. Where
such a trim fails, the current value is held instead (said in the notes). A loop that carries on
from one segment to the next keeps its state (bumpless); airspeed on elevator from a climb into a
glide is re-engaged after one step with the pitch loop off.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from .. import properties as p
from .. import units as u
from ..atmosphere import density
from ..autopilot import PITCH_AIRSPEED, PITCH_ALTITUDE, PITCH_OFF, THROTTLE_AIRSPEED, THROTTLE_OFF
from ..executor import HEADING_RAD
from ..jsbsim_xml.script import Expr, Prop, Set, Sum
from ..maneuvers import (
    climb_stage,
    cruise_lift_coefficient,
    cruise_stage,
    energy_out_end,
    glide_stage,
    leg_ends,
    loiter_lift_coefficient,
    stall_stages,
    steady_climb,
    trim,
)
from ..model import Aircraft
from ..plan import (
    ELEVATOR_BASE,
    SEGMENT_PROP,
    EndTest,
    InitialTrim,
    Plan,
    Program,
    Stage,
    TrimStep,
    as_sets,
    heading_hold,
    k,
    pitch,
    throttle_airspeed,
    throttle_fixed,
    time_is_up,
    timer,
)
from ..propulsion import Propulsion
from .language import (
    DEFAULT_RESERVE_MAX_S,
    DT_S,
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


@dataclass(frozen=True)
class FlightPlan:
    """A script planned for an aircraft: the plan flown, and the script it came from."""

    script: FlightTestScript
    plan: Plan

    @property
    def programs(self) -> tuple[Program, ...]:
        return self.plan.programs

    @property
    def notes(self) -> tuple[str, ...]:
        return self.plan.notes

    @property
    def dt_s(self) -> float:
        return self.plan.dt_s


@dataclass
class _PlanState:
    """The flight so far, as the next segment's builder finds it."""

    ac: Aircraft
    propulsion: Propulsion
    dt: float
    index: int = 0
    start_m: float = 0.0  # where the segment starts, as planned [m]
    tas_mps: float = 0.0  # the airspeed last trimmed or commanded [m/s]
    gamma_deg: float = 0.0  # the path angle last trimmed [deg]
    engine_off: bool = False
    cruise_climb: bool = False  # the autopilot's cruise-climb altitude is engaged
    pitch: int = PITCH_OFF  # after the initial trim
    throttle: int = THROTTLE_OFF
    notes: list[str] = field(default_factory=list)

    def energy_out(self) -> EndTest:
        return energy_out_end(self.ac)

    def restart(self) -> list[Set]:
        """A stopped engine started again (a piston after a glide); nothing for a motor."""
        return as_sets(self.propulsion.plant.restart()) if self.engine_off else []


@dataclass
class _Built:
    stages: list[Stage]
    trim: TrimStep | None = None
    allow_stall: bool = False


Builder = Callable[[Segment, _PlanState, list[Set]], _Built]


def _trim(seg: TrimSegment, f: _PlanState, sets: list[Set]) -> _Built:
    trim_step = None
    first_as_initial = f.index == 0 and seg.altitude_m is None and seg.tas_mps is None and \
        seg.gamma_deg == f.gamma_deg
    if not first_as_initial:
        trim_step = TrimStep(p.altitude_ft(seg.altitude_m), p.tas_fps(seg.tas_mps), math.radians(seg.gamma_deg))
        f.engine_off = False  # the trim starts the engine
        f.gamma_deg = seg.gamma_deg
        f.pitch, f.throttle = PITCH_OFF, THROTTLE_OFF  # switched off for the trim
    sets += [Set(p.AP_CL_HOLD_ON, k(0)), Set(p.ELEVATOR_CMD, k(0)), Set(p.AP_AIRSPEED_CMD_FPS, Prop(p.TAS_FPS))]
    if f.gamma_deg == 0.0:
        sets += pitch(PITCH_ALTITUDE, f.pitch, Prop(p.THETA_RAD)) + throttle_airspeed(f.throttle, Prop(p.THROTTLE_CMD))
        f.pitch, f.throttle = PITCH_ALTITUDE, THROTTLE_AIRSPEED
    else:  # a trimmed climb or descent: the trim's throttle, airspeed on elevator
        sets += pitch(PITCH_AIRSPEED, f.pitch, Prop(p.THETA_RAD)) + throttle_fixed(Prop(p.THROTTLE_CMD))
        f.pitch, f.throttle = PITCH_AIRSPEED, THROTTLE_OFF
    sets.append(timer(seg.hold_s, f.dt))
    f.tas_mps = seg.tas_mps or f.tas_mps
    return _Built([Stage(tuple(sets), (time_is_up("ok", f"held {seg.hold_s:g} s"), f.energy_out()), seg.hold_s)],
                  trim_step)


def _climb(seg: ClimbSegment, f: _PlanState, sets: list[Set]) -> _Built:
    v = seg.tas_mps or f.tas_mps
    point = steady_climb(f.ac, f.start_m, v)
    if point.status == "ok" and point.trim is not None:
        theta: Expr = k(point.trim.theta_rad)
        f.notes.append(f"{seg.name}: pitch attitude {math.degrees(point.trim.theta_rad):.3f} deg from the steady "
                       f"full-throttle climb trimmed at {f.start_m:g} m, {v:g} m/s")
    else:
        theta = Prop(p.THETA_RAD)
        f.notes.append(f"{seg.name}: no steady climb at {f.start_m:g} m, {v:g} m/s ({point.message}); the "
                       "climb starts from the current attitude")
    stage = climb_stage(f.ac, seg.to_altitude_m, seg.tas_mps, seg.max_time_s, f.dt, pitch_before=f.pitch,
                        attitude=theta, sets=[*sets, *f.restart(), Set(p.ELEVATOR_CMD, k(0))])
    f.engine_off, f.pitch, f.throttle, f.tas_mps = False, PITCH_AIRSPEED, THROTTLE_OFF, v
    return _Built([stage])


def _cruise(seg: CruiseSegment, f: _PlanState, sets: list[Set]) -> _Built:
    ac = f.ac
    cl = seg.cl
    if seg.kind == "loiter":
        cl = loiter_lift_coefficient(ac)
    elif cl is None and seg.tas_mps is None:
        cl = cruise_lift_coefficient(ac)
    v = seg.tas_mps if seg.tas_mps is not None else ac.speed_for_cl_mps(cl, f.start_m)
    feed: Expr | None = None
    if f.throttle != THROTTLE_AIRSPEED:
        level = trim(ac, f.start_m, v)
        if level.success:
            feed = k(level.throttle)
            f.notes.append(f"{seg.name}: throttle {level.throttle:.4f} from the level trim at {f.start_m:g} m, "
                           f"{v:.3f} m/s")
        else:
            feed = Prop(p.THROTTLE_POS)
            f.notes.append(f"{seg.name}: no level trim at {f.start_m:g} m, {v:.3f} m/s ({level.message}); "
                           "the throttle starts where it is")
    climbing = seg.kind == "cruise_climb"
    max_time_s = seg.max_time_s
    if seg.time_s is None and seg.distance_m is None:  # to a reserve: within the script's default limit
        max_time_s = max_time_s or DEFAULT_RESERVE_MAX_S
    ends = leg_ends(ac, v, f.dt, time_s=seg.time_s, distance_m=seg.distance_m, reserve_fraction=seg.reserve_fraction,
                    max_time_s=max_time_s)
    stage = cruise_stage(ac, v, cl, ends, climbing=climbing, throttle_before=f.throttle, throttle_feed=feed,
                         pitch_before=f.pitch, attitude=p.LEVEL_THETA,
                         sets=[*sets, *f.restart(), Set(p.ELEVATOR_CMD, k(0))])
    f.cruise_climb = climbing
    f.engine_off, f.pitch, f.throttle, f.tas_mps = False, PITCH_ALTITUDE, THROTTLE_AIRSPEED, v
    return _Built([stage])


def _glide(seg: GlideSegment, f: _PlanState, sets: list[Set]) -> _Built:
    ac = f.ac
    cl_ld = cruise_lift_coefficient(ac)
    v = seg.tas_mps if seg.tas_mps is not None else ac.speed_for_cl_mps(cl_ld, f.start_m)
    cl_v = cl_ld if seg.tas_mps is None else (ac.geometry.gross_mass_kg * u.G0 / (
        0.5 * density(f.start_m) * v**2 * ac.spec.wing.area_m2))
    gamma_est = -math.atan((ac.aero.cd0 + ac.aero.k_induced * cl_v**2) / cl_v)  # tan(gamma) = -D/L
    f.notes.append(f"{seg.name}: path angle {math.degrees(gamma_est):.3f} deg from the book's polar at C_L "
                   f"{cl_v:.3f} as the attitude's feed-forward")
    stage = glide_stage(ac, v, seg.max_time_s, f.dt, to_altitude_m=seg.to_altitude_m, pitch_before=f.pitch,
                        attitude=Sum((p.LEVEL_THETA, k(gamma_est))), sets=[*sets, Set(p.ELEVATOR_CMD, k(0))])
    f.engine_off = f.engine_off or bool(f.propulsion.plant.stop())
    f.pitch, f.throttle, f.tas_mps = PITCH_AIRSPEED, THROTTLE_OFF, v
    return _Built([stage])


def _stall(seg: StallSegment, f: _PlanState, sets: list[Set]) -> _Built:
    # altitude hold engages here from where the aircraft is (or carries on from the segment before)
    stages = stall_stages(f.ac, seg.max_time_s, f.dt, pitch_before=f.pitch, attitude=p.LEVEL_THETA,
                          sets=[*sets, Set(p.ELEVATOR_CMD, k(0))])
    f.pitch, f.throttle = PITCH_ALTITUDE, THROTTLE_OFF
    return _Built(stages, allow_stall=True)


def _doublet(seg: ElevatorDoublet, f: _PlanState, sets: list[Set]) -> _Built:
    a = math.radians(seg.amplitude_deg) / f.ac.aero.elevator_limit_rad
    half = 0.5 * seg.duration_s
    stick = p.HELD_STICK  # the elevator the autopilot was holding
    sets += [Set(ELEVATOR_BASE, stick), Set(p.ELEVATOR_CMD, Sum((stick, k(a)))),
             *throttle_fixed(Prop(p.THROTTLE_DEMAND)), Set(p.AP_PITCH_MODE, k(PITCH_OFF)),
             Set(p.AP_CL_HOLD_ON, k(0)), timer(half, f.dt)]
    f.pitch, f.throttle = PITCH_OFF, THROTTLE_OFF
    return _Built([
        Stage(tuple(sets), (time_is_up("ok", "first half"),), half),
        Stage((Set(p.ELEVATOR_CMD, Sum((Prop(ELEVATOR_BASE), k(-a)))), timer(half, f.dt)),
              (time_is_up("ok", "second half"),), half),
        Stage((Set(p.ELEVATOR_CMD, Prop(ELEVATOR_BASE)), timer(seg.hold_s, f.dt)),
              (time_is_up("ok", f"{seg.hold_s:g} s free response"),), seg.hold_s),
    ])


def _throttle_step(seg: ThrottleStep, f: _PlanState, sets: list[Set]) -> _Built:
    sets += [*f.restart(), *throttle_fixed(k(seg.to)), Set(p.AP_CL_HOLD_ON, k(0)), Set(p.ELEVATOR_CMD, k(0))]
    f.engine_off = False
    if seg.pitch_hold == "altitude":
        sets += pitch(PITCH_ALTITUDE, f.pitch, p.LEVEL_THETA)
        f.pitch = PITCH_ALTITUDE
    else:
        sets += [Set(p.AP_AIRSPEED_CMD_FPS, Prop(p.TAS_FPS)), *pitch(PITCH_AIRSPEED, f.pitch, Prop(p.THETA_RAD))]
        f.pitch = PITCH_AIRSPEED
    f.throttle = THROTTLE_OFF
    sets.append(timer(seg.duration_s, f.dt))
    return _Built([Stage(tuple(sets), (time_is_up("ok", f"throttle {seg.to:g} for {seg.duration_s:g} s"),
                                       f.energy_out()), seg.duration_s)])


#: The builder of each segment kind's program
BUILDERS: dict[type, Builder] = {
    TrimSegment: _trim, ClimbSegment: _climb, CruiseSegment: _cruise, GlideSegment: _glide,
    StallSegment: _stall, ElevatorDoublet: _doublet, ThrottleStep: _throttle_step,
}


def plan_flight(script: FlightTestScript, ac: Aircraft) -> FlightPlan:
    """The program of every segment of ``script`` for the generated aircraft ``ac``."""
    init = script.initial
    f = _PlanState(ac, ac.propulsion, DT_S, tas_mps=init.tas_mps, gamma_deg=init.gamma_deg)
    programs: list[Program] = []
    for i, (seg, planned) in enumerate(zip(script.segments, _plan_altitudes(init, script.segments), strict=True)):
        f.index, f.start_m = i, planned.start_m
        sets: list[Set] = [Set(SEGMENT_PROP, k(i + 1)), *heading_hold(k(HEADING_RAD))]
        if f.cruise_climb:  # after a cruise-climb: altitude hold (if it carries on) holds where it is
            sets += [Set(p.AP_CRUISE_CLIMB_ON, k(0)), Set(p.AP_ALTITUDE_CMD_FT, Prop(p.ALTITUDE_FT))]
            f.cruise_climb = False
        stages: list[Stage] = []
        if f.pitch == PITCH_AIRSPEED and isinstance(seg, ClimbSegment | GlideSegment):
            stages.append(Stage((*sets, Set(p.AP_PITCH_MODE, k(PITCH_OFF)), timer(f.dt, f.dt)),
                                (time_is_up("ok", "pitch loop re-engaged"),), f.dt))
            sets, f.pitch = [], PITCH_OFF
        built = BUILDERS[type(seg)](seg, f, sets)
        programs.append(Program(seg.name, seg.kind, i, built.trim, (*stages, *built.stages), built.allow_stall))
    plan = Plan(script.name, InitialTrim(init.altitude_m, init.tas_mps, math.radians(init.gamma_deg)),
                tuple(programs), DT_S, script.sample_s, tuple(f.notes))
    return FlightPlan(script, plan)
