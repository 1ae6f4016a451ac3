"""Export to plain JSBSim: the plan as a JSBSim ``<runscript>`` with its initial conditions."""

from __future__ import annotations

import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

from .. import units as u
from ..fdm import Session
from ..jsbsim_xml.script import (
    AnyOf,
    Const,
    Difference,
    Event,
    Expr,
    Min,
    Output,
    Prop,
    Set,
    Test,
    initialization_xml,
    runscript_xml,
)
from ..maneuvers import TEST_LATITUDE_RAD
from ..model import Aircraft
from .fly import _recorded_channels
from .language import DT_S, ELECTRIC_SPINUP_S, HEADING_RAD, TERRAIN_MARGIN_M, THROTTLE_GUESS, FlightTestScript
from .plan import (
    AUTOPILOT_OFF,
    DISTANCE_END_M,
    ELEVATOR_BASE,
    ENERGY_J,
    ENERGY_SAVED_J,
    PHASE_PROP,
    SEGMENT_PROP,
    STAGE_END_S,
    STALL_FLOOR_FT,
    THROTTLE_CMD,
    TIME_S,
    FlightPlan,
    _k,
    _restart_engine,
    _timer,
    plan_flight,
)


@dataclass(frozen=True)
class ExportedScript:
    """The files of an exported script; JSBSim's root is ``directory``."""

    directory: Path
    script_xml: Path  # <runscript>, relative to the root: its file name
    initialization_xml: Path  # in the aircraft's directory, where JSBSim looks for it
    aircraft_xml: Path
    output_csv: str  # the file JSBSim writes (relative to its output path, by default its root)
    events: int


def _terrain_m(altitude_m: float) -> float:
    """The initial condition's terrain, as :meth:`uavflight.fdm.Session.set_initial_conditions` puts it."""
    return min(altitude_m - TERRAIN_MARGIN_M, 0.0) if altitude_m < TERRAIN_MARGIN_M else 0.0


def _ic_sets(altitude_ft: Expr, vt_fps: Expr, gamma_rad: float) -> list[Set]:
    """The initial-condition properties in the order :meth:`Session.set_initial_conditions` sets them."""
    if isinstance(altitude_ft, Const):
        terrain: Expr = _k(_terrain_m(altitude_ft.value * u.FOOT) / u.FOOT)
    else:  # min(h - 300 m, 0), which is 0 from 300 m up
        terrain = Min((Difference(altitude_ft, _k(TERRAIN_MARGIN_M / u.FOOT)), _k(0.0)))
    return [Set("ic/terrain-elevation-ft", terrain), Set("ic/lat-geod-rad", _k(TEST_LATITUDE_RAD)),
            Set("ic/long-gc-rad", _k(0.0)), Set("ic/h-sl-ft", altitude_ft), Set("ic/psi-true-rad", _k(HEADING_RAD)),
            Set("ic/vt-fps", vt_fps), Set("ic/gamma-rad", _k(gamma_rad)), Set("ic/phi-rad", _k(0.0)),
            Set("ic/beta-rad", _k(0.0))]


def _start_propulsion(electric: bool) -> list[Set]:
    """As the maneuvers' trim starts the engine after run_ic (RunIC re-initialises the engines),
    with trim's throttle guess."""
    sets = [Set(THROTTLE_CMD, _k(THROTTLE_GUESS))]
    if electric:
        return [*sets, Set("systems/battery/hold", _k(1))]
    return [*sets, Set("fcs/mixture-cmd-norm", _k(1)), *_restart_engine()]


def script_events(plan: FlightPlan) -> tuple[list[Event], dict[str, float]]:
    """The plan as JSBSim events, and the script-local properties they use.

    A phase counter (``uavflight/phase``) orders them: each stage has a start event (its sets)
    and an end event (any of its end tests); a trim is the trim procedure of every uavflight
    trim. Python sets the same properties at the same steps (:func:`fly_plan`), so the two runs
    are one program.
    """
    dt = plan.dt_s
    init = plan.script.initial
    electric = plan.electric
    phase = 0
    events: list[Event] = []
    reset_done = [Test("systems/battery/reset", "eq", _k(0))] if electric else []

    def at(p: int) -> Test:
        return Test(PHASE_PROP, "eq", _k(p))

    def to(p: int) -> Set:
        return Set(PHASE_PROP, _k(p))

    trim_now = [Set("simulation/do_simple_trim", _k(1))]
    after_trim = [Set("systems/battery/hold", _k(0)), Set("systems/battery/reset", _k(1))] if electric else []
    ic = _ic_sets(_k(init.altitude_m / u.FOOT), _k(init.tas_mps / u.FOOT), math.radians(init.gamma_deg))
    if electric:
        # FGElectric has no starter: the propeller spins up at the initial condition, then trim re-initialises there
        n = max(1, round(ELECTRIC_SPINUP_S / dt))
        events.append(Event("start and spin up", (at(0),), (*ic, *_start_propulsion(True), to(1)),
                            f"initial condition, throttle {THROTTLE_GUESS:g} for {n} steps"))
        events.append(Event("initial trim", (at(1), Test(TIME_S, "ge", _k((n + 1) * dt - 0.5 * dt))),
                            (*trim_now, *after_trim, to(2)), "trim at the initial condition"))
        phase = 2
    else:
        events.append(Event("start and initial trim", (at(0),), (*ic, *_start_propulsion(False), *trim_now, to(1)),
                            "initial condition, engine started, trim"))
        phase = 1
    extra = list(reset_done)
    restore: list[Set] = []
    for prog in plan.programs:
        seg = prog.segment
        if prog.trim is not None:
            tr = prog.trim
            saved = [Set(ENERGY_SAVED_J, Prop(ENERGY_J))] if electric else []
            sets = [*saved, *_ic_sets(tr.altitude_ft, tr.vt_fps, tr.gamma_rad), *AUTOPILOT_OFF,
                    *_start_propulsion(electric)]
            if electric:  # one step of spin-up first (the plan's MID_FLIGHT_SPINUP_S): the trim waits a step
                events.append(Event(f"{seg.name}: trim conditions", (at(phase), *extra),
                                    (*sets, _timer(dt, dt), to(phase + 1))))
                events.append(Event(f"{seg.name}: trim", (at(phase + 1), Test(TIME_S, "ge", Prop(STAGE_END_S))),
                                    (*trim_now, *after_trim, to(phase + 2))))
                phase += 2
                extra = list(reset_done)
                restore = [Set(ENERGY_J, Prop(ENERGY_SAVED_J))]
            else:
                events.append(Event(f"{seg.name}: trim", (at(phase), *extra), (*sets, *trim_now, to(phase + 1))))
                phase += 1
        for j, stage in enumerate(prog.stages):
            label = f"{seg.name}" + (f" stage {j + 1}" if len(prog.stages) > 1 else "")
            events.append(Event(f"{label}: start", (at(phase), *extra), (*restore, *stage.sets, to(phase + 1)),
                                f"segment {prog.index + 1} ({seg.kind})" if j == 0 else ""))
            extra, restore = [], []
            ends = AnyOf(tuple(e.test for e in stage.ends))
            events.append(Event(f"{label}: end", (at(phase + 1), ends), (to(phase + 2),),
                                "; ".join(f"{e.status}: {e.message}" for e in stage.ends)))
            phase += 2
    events.append(Event("end of the flight", (at(phase),), (Set("simulation/terminate", _k(1)),)))
    local = {PHASE_PROP: 0.0, SEGMENT_PROP: 0.0, STAGE_END_S: 0.0, DISTANCE_END_M: 0.0, STALL_FLOOR_FT: 0.0,
             ELEVATOR_BASE: 0.0}
    if electric:
        local[ENERGY_SAVED_J] = 0.0
    return events, local


def _write_text(path: Path, text: str) -> Path:
    """Write through a temporary file and a rename, so a failure leaves no half-written file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def export_jsbsim_script(script: FlightTestScript, out_dir: str | Path) -> ExportedScript:
    """Write ``script`` as a plain JSBSim run: ``out_dir/<name>.xml`` (the ``<runscript>``),
    the generated aircraft under ``out_dir/aircraft/<model>/`` with the initialisation file
    ``<name>-init.xml`` beside it, and an ``<output type="CSV">`` of the recorded properties.

    ``JSBSim --root=out_dir --script=<name>.xml`` or ``FGFDMExec(out_dir).load_script("<name>.xml")``
    then flies the same flight as :func:`run_script` (see :func:`script_events`).
    """
    out = Path(out_dir).resolve()
    ac = Aircraft.generate(script.aircraft, out / "aircraft")
    plan = plan_flight(script, ac)
    events, local = script_events(plan)
    model = ac.name
    init_name = f"{script.name}-init"
    init = script.initial
    init_path = _write_text(out / "aircraft" / model / f"{init_name}.xml", initialization_xml(
        init_name, init.altitude_m / u.FOOT, init.tas_mps / u.FOOT, math.radians(init.gamma_deg),
        TEST_LATITUDE_RAD, 0.0, HEADING_RAD, _terrain_m(init.altitude_m) / u.FOOT, engines_running=not ac.electric))
    sess = Session(ac.root, model, DT_S)  # which recorded properties this model has
    # JSBSim binds <output> properties before it declares the script's own, so those cannot be logged
    props = tuple(c.prop for c in _recorded_channels(ac) if sess.has(c.prop))
    csv_name = f"{script.name}.csv"
    spinup = (max(1, round(ELECTRIC_SPINUP_S / DT_S)) + 2) * DT_S if ac.electric else 0.0
    end_s = spinup + sum(p.duration_limit_s + (3 * DT_S if p.trim else 0.0) for p in plan.programs) + 60.0
    segs = "\n".join(f"  {p.index + 1}: {p.segment.kind} {p.segment.name!r}" for p in plan.programs)
    comment = (f"uavflight flight-test script {script.name!r} ({script.source_path}) as a plain JSBSim run.\n"
               f"Aircraft {model!r} generated from {script.aircraft_path}; JSBSim's root is this directory.\n\n"
               f"  JSBSim --root=. --script={script.name}.xml\n"
               f"  python: fdm = jsbsim.FGFDMExec('.'); fdm.load_script('{script.name}.xml'); fdm.run_ic()\n"
               f"          while fdm.run(): pass\n\n"
               f"Writes {csv_name} (JSBSim's units, one row every {script.sample_s:g} s, columns named by property)\n"
               f"and ends after the last segment. uavflight/segment holds the segment number (0: initial trim).\n"
               f"Segments:\n{segs}\n"
               "Feed-forward values, from trims at the planned conditions:\n"
               + "\n".join(f"  {n}" for n in plan.notes))
    xml = runscript_xml(script.name, model, init_name, DT_S, end_s, local, events,
                        Output(csv_name, 1.0 / script.sample_s, props), comment)
    script_path = _write_text(out / f"{script.name}.xml", xml)
    return ExportedScript(out, script_path, init_path, out / "aircraft" / model / f"{model}.xml", csv_name,
                          len(events))
