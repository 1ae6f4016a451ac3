"""Export to plain JSBSim: any :class:`~uavflight.plan.Plan` as a JSBSim ``<runscript>`` with its
initialisation file, beside the generated aircraft.

A phase counter (``uavflight/phase``) orders the events: each stage has a start event (its sets)
and an end event (any of its end tests); a trim is the trim procedure of every uavflight trim
(initial conditions, the engine started, the energy counter held and reset, a motor that starts
at rest spun up first). The executor (:func:`uavflight.executor.fly_plan`) sets the same
properties at the same steps, so the exported run and uavflight's are one program.
"""

from __future__ import annotations

import csv
import shutil
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import properties as p
from . import units as u
from .executor import HEADING_RAD, TEST_LATITUDE_RAD, THROTTLE_GUESS
from .fdm import TERRAIN_MARGIN_M, Session, run_jsbsim_script
from .jsbsim_xml.script import (
    AnyOf,
    Event,
    Output,
    Prop,
    Set,
    Test,
    initialization_xml,
    runscript_xml,
)
from .outputs import atomic_write_text
from .plan import AUTOPILOT_OFF, ENERGY_SAVED, LOCAL_PROPERTIES, PHASE_PROP, STAGE_END_S, Plan, as_sets, k, timer
from .propulsion import Propulsion
from .propulsion.propeller import propeller_lever
from .results import FlightResult
from .spec import AircraftSpec


@dataclass(frozen=True)
class ExportedScript:
    """The files of an exported script; JSBSim's root is ``directory``."""

    directory: Path
    script_xml: Path  # <runscript>, relative to the root: its file name
    initialization_xml: Path  # in the aircraft's directory, where JSBSim looks for it
    aircraft_xml: Path
    output_csv: str  # the file JSBSim writes (relative to its output path, by default its root)
    events: int


def _start(propulsion: Propulsion, lever: tuple[tuple[str, float], ...] = ()) -> list[Set]:
    """As every trim starts the engine after run_ic (RunIC re-initialises the engines), with trim's
    throttle guess and the trim's propeller lever (``lever``), and holds the energy counter
    through the trim."""
    return [*as_sets(propulsion.plant.start(THROTTLE_GUESS)), *as_sets(lever),
            *as_sets(propulsion.store.hold_counters(True))]


def _ic(altitude_ft, vt_fps, gamma_rad: float) -> list[Set]:
    return p.initial_condition_sets(altitude_ft, vt_fps, gamma_rad, HEADING_RAD, TERRAIN_MARGIN_M, TEST_LATITUDE_RAD)


def plan_events(plan: Plan, propulsion: Propulsion, spec: AircraftSpec | None = None
                ) -> tuple[list[Event], dict[str, float]]:
    """The plan as JSBSim events, and the script-local properties they use (``spec`` given: with
    its propeller lever at every trim, as the executor sets it)."""
    dt = plan.dt_s
    init = plan.initial
    phase = 0
    events: list[Event] = []
    reset = propulsion.store.reset_counters_prop
    spinup_s = propulsion.plant.spinup_s
    reset_done = [Test(reset, "eq", k(0))] if reset is not None else []

    def at(n: int) -> Test:
        return Test(PHASE_PROP, "eq", k(n))

    def to(n: int) -> Set:
        return Set(PHASE_PROP, k(n))

    trim_now = [Set(p.DO_SIMPLE_TRIM, k(1))]
    first_lever = propeller_lever(spec, plan.initial.cruise_rpm) if spec is not None else ()
    lever = propeller_lever(spec) if spec is not None else ()
    after_trim = [*as_sets(propulsion.store.hold_counters(False)), *([Set(reset, k(1))] if reset is not None else [])]
    ic = _ic(p.altitude_ft(init.altitude_m), p.tas_fps(init.tas_mps), init.gamma_rad)
    if spinup_s > 0:
        # a motor that starts at rest spins up at the initial condition, then trim re-initialises there
        n = max(1, round(spinup_s / dt))
        events.append(Event("start and spin up", (at(0),), (*ic, *_start(propulsion, first_lever), to(1)),
                            f"initial condition, throttle {THROTTLE_GUESS:g} for {n} steps"))
        events.append(Event("initial trim", (at(1), Test(p.SIM_TIME_S, "ge", k((n + 1) * dt - 0.5 * dt))),
                            (*trim_now, *after_trim, to(2)), "trim at the initial condition"))
        phase = 2
    else:
        events.append(Event("start and initial trim", (at(0),),
                            (*ic, *_start(propulsion, first_lever), *trim_now, to(1)),
                            "initial condition, engine started, trim"))
        phase = 1
    extra = list(reset_done)
    restore: list[Set] = []
    counter = propulsion.store.counter_prop
    for prog in plan.programs:
        if prog.trim is not None:
            tr = prog.trim
            saved = [Set(ENERGY_SAVED, Prop(counter))] if counter is not None else []
            sets = [*saved, *_ic(tr.altitude_ft, tr.vt_fps, tr.gamma_rad), *AUTOPILOT_OFF, *_start(propulsion, lever)]
            if spinup_s > 0:  # one step of spin-up first, as the executor's mid-flight trim: the trim waits a step
                # (at the script's step, where the executor trims at TRIM_DT_S or finer: the same
                # trim on the bundled aircraft, tests/integration/test_export_maneuvers.py)
                events.append(Event(f"{prog.name}: trim conditions", (at(phase), *extra),
                                    (*sets, timer(dt, dt), to(phase + 1))))
                events.append(Event(f"{prog.name}: trim", (at(phase + 1), Test(p.SIM_TIME_S, "ge", Prop(STAGE_END_S))),
                                    (*trim_now, *after_trim, to(phase + 2))))
                phase += 2
                extra = list(reset_done)
            else:
                events.append(Event(f"{prog.name}: trim", (at(phase), *extra), (*sets, *trim_now, to(phase + 1))))
                phase += 1
            if counter is not None:
                restore = [Set(counter, Prop(ENERGY_SAVED))]
        for j, stage in enumerate(prog.stages):
            label = f"{prog.name}" + (f" stage {j + 1}" if len(prog.stages) > 1 else "")
            events.append(Event(f"{label}: start", (at(phase), *extra), (*restore, *stage.sets, to(phase + 1)),
                                f"segment {prog.index + 1} ({prog.kind})" if j == 0 else ""))
            extra, restore = [], []
            ends = AnyOf(tuple(e.test for e in stage.ends))
            events.append(Event(f"{label}: end", (at(phase + 1), ends), (to(phase + 2),),
                                "; ".join(f"{e.status}: {e.message}" for e in stage.ends)))
            phase += 2
    events.append(Event("end of the flight", (at(phase),), (Set(p.TERMINATE, k(1)),)))
    local = dict.fromkeys(LOCAL_PROPERTIES, 0.0)
    if counter is not None:
        local[ENERGY_SAVED] = 0.0
    return events, local


def _copy_aircraft(name: str, aircraft_root: Path, out: Path) -> None:
    """The generated aircraft's directory copied under ``out/aircraft/`` (JSBSim's root is
    ``out``), unless it is there already."""
    target = out / "aircraft"
    if target != Path(aircraft_root).resolve():
        shutil.copytree(Path(aircraft_root) / name, target / name, dirs_exist_ok=True)


def export_plan(plan: Plan, spec: AircraftSpec, propulsion: Propulsion, aircraft_root: str | Path,
                out_dir: str | Path, description: str) -> ExportedScript:
    """Write ``plan`` as a plain JSBSim run rooted at ``out_dir``: ``<plan name>.xml`` (the
    ``<runscript>``), the aircraft generated under ``aircraft_root`` (copied to
    ``out_dir/aircraft/<model>/`` when it is elsewhere) with the initialisation file
    ``<plan name>-init.xml`` beside it, and an ``<output type="CSV">`` of the recorded
    properties, one row every ``plan.sample_s`` (on the steps the executor samples).

    ``jsbsim --root=out_dir --script=<name>.xml`` (the PyPI package's command) or
    ``FGFDMExec(out_dir).load_script("<name>.xml")`` then flies the flight
    :func:`uavflight.executor.fly_plan` flies.
    """
    out = Path(out_dir).resolve()
    _copy_aircraft(spec.name, Path(aircraft_root).resolve(), out)
    events, local = plan_events(plan, propulsion, spec)
    model, name, init = spec.name, plan.name, plan.initial
    init_name = f"{name}-init"
    init_path = atomic_write_text(out / "aircraft" / model / f"{init_name}.xml", initialization_xml(
        init_name, init.altitude_m / u.FOOT, init.tas_mps / u.FOOT, init.gamma_rad, TEST_LATITUDE_RAD, 0.0,
        HEADING_RAD, p.terrain_below_m(init.altitude_m, TERRAIN_MARGIN_M) / u.FOOT,
        engines_running=propulsion.plant.starts_running))
    sess = Session(out / "aircraft", model, plan.dt_s)  # which recorded properties this model has
    # JSBSim binds <output> properties before it declares the script's own, so those cannot be logged
    props = tuple(c.prop for c in (*p.STANDARD_CHANNELS, *propulsion.channels) if sess.has(c.prop))
    csv_name = f"{name}.csv"
    dt = plan.dt_s
    spinup_s = propulsion.plant.spinup_s
    spinup = (max(1, round(spinup_s / dt)) + 2) * dt if spinup_s > 0 else 0.0
    end_s = spinup + sum(pr.duration_limit_s + (3 * dt if pr.trim else 0.0) for pr in plan.programs) + 60.0
    segs = "\n".join(f"  {pr.index + 1}: {pr.kind} {pr.name!r}" for pr in plan.programs)
    run_it = (f"{description} as a plain JSBSim run; JSBSim's root is this script's directory. From it:\n"
              f"    jsbsim --root=. --script={name}.xml\n"
              f"or in Python:\n"
              f"    fdm = jsbsim.FGFDMExec('.'); fdm.load_script('{name}.xml'); fdm.run_ic()\n"
              f"    while fdm.run(): pass")
    comment = (f"{description} as a plain JSBSim run (how to run it: the <description> below).\n"
               f"Aircraft {model!r}; JSBSim's root is this directory.\n\n"
               f"Writes {csv_name} (JSBSim's units, one row every {plan.sample_s:g} s, columns named by property)\n"
               f"and ends after the last segment. uavflight/segment holds the segment number (0: initial trim).\n"
               f"Segments:\n{segs}\n"
               + ("Feed-forward values, from trims at the planned conditions:\n"
                  + "\n".join(f"  {n}" for n in plan.notes) if plan.notes else ""))
    xml = runscript_xml(name, model, init_name, dt, end_s, local, events,
                        Output(csv_name, 1.0 / plan.sample_s, props), comment, run_it)
    script_path = atomic_write_text(out / f"{name}.xml", xml)
    return ExportedScript(out, script_path, init_path, out / "aircraft" / model / f"{model}.xml", csv_name,
                          len(events))


def export_flights(flights: Mapping[str, FlightResult], spec: AircraftSpec, propulsion: Propulsion,
                   aircraft_root: str | Path, out_dir: str | Path) -> list[ExportedScript]:
    """Every flight that was flown from a plan (the main job's climb, cruise, loiter, glide and
    stall) as a plain JSBSim script in ``out_dir``, all sharing one copy of the aircraft."""
    written = []
    for key, flight in flights.items():
        if flight.plan is None or not len(flight.history):  # not flown (a loiter that is the cruise)
            continue
        written.append(export_plan(flight.plan, spec, propulsion, aircraft_root, out_dir,
                                   f"uavflight's {key} of {spec.name!r} ({flight.message})"))
    return written


def read_output_csv(path: str | Path) -> dict[str, np.ndarray]:
    """A JSBSim CSV output as columns keyed by property name (JSBSim's units)."""
    with Path(path).open(newline="") as fh:
        rows = list(csv.reader(fh))
    header = [h.strip().removeprefix("/fdm/jsbsim/") for h in rows[0]]
    data = np.array([[float(x) for x in row] for row in rows[1:]])
    return {h: data[:, i] for i, h in enumerate(header)}


def fly_exported(exported: ExportedScript) -> tuple[float, dict[str, np.ndarray]]:
    """Fly an exported script in plain JSBSim: the time it ended at [s], and its CSV columns."""
    end_s = run_jsbsim_script(exported.directory, exported.script_xml.name)
    return end_s, read_output_csv(exported.directory / exported.output_csv)
