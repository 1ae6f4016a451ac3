"""Export a flight-test script to plain JSBSim: its plan as a JSBSim ``<runscript>``
(:func:`uavflight.export.export_plan`), with the aircraft generated beside it."""

from __future__ import annotations

from pathlib import Path

from ..export import ExportedScript, export_plan, plan_events
from ..jsbsim_xml.script import Event
from ..model import Aircraft
from .language import FlightTestScript
from .plan import FlightPlan, plan_flight


def script_events(plan: FlightPlan, ac: Aircraft) -> tuple[list[Event], dict[str, float]]:
    """The script's plan as JSBSim events, and the script-local properties they use."""
    return plan_events(plan.plan, ac.propulsion, ac.spec)


def export_jsbsim_script(script: FlightTestScript, out_dir: str | Path) -> ExportedScript:
    """Write ``script`` as a plain JSBSim run: ``out_dir/<name>.xml`` (the ``<runscript>``),
    the generated aircraft under ``out_dir/aircraft/<model>/`` with the initialisation file
    ``<name>-init.xml`` beside it, and an ``<output type="CSV">`` of the recorded properties.

    ``jsbsim --root=out_dir --script=<name>.xml`` or ``FGFDMExec(out_dir).load_script("<name>.xml")``
    then flies the same flight as :func:`~uavflight.flighttest.run_script`.
    """
    out = Path(out_dir).resolve()
    ac = Aircraft.generate(script.aircraft, out / "aircraft")
    plan = plan_flight(script, ac)
    description = (f"uavflight flight-test script {script.name!r} ({script.source_path}), aircraft generated "
                   f"from {script.aircraft_path},")
    return export_plan(plan.plan, ac.spec, ac.propulsion, ac.root, out, description)


__all__ = ["ExportedScript", "export_jsbsim_script", "script_events"]
