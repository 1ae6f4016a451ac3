"""One builder, two callers: a flight-test script's climb, cruise, cruise-climb, glide or stall
segment and the main job's maneuver at the same condition are the same stages.

Each side enters the maneuver its own way - the main job from the trim at its condition (the
trimmed attitude, the planned altitude, the trim's throttle), a script from the segment before it
(feed-forward attitude and throttle, the altitude where the segment starts) - and adds its own
bookkeeping. Leaving those properties out, both set the same modes, targets and clocks and end on
the same tests, because both take their stages from the maneuver's builder in
:mod:`uavflight.maneuvers`.
"""

from pathlib import Path

import pytest

from uavflight import maneuvers as m
from uavflight import properties as p
from uavflight.flighttest import load_script
from uavflight.flighttest.language import DT_S
from uavflight.flighttest.plan import plan_flight
from uavflight.model import Aircraft
from uavflight.plan import SEGMENT_PROP, STALL_FLOOR_FT, Stage
from uavflight.propulsion.parts import ADVANCE_CMD
from uavflight.spec import load_spec

ROOT = Path(__file__).resolve().parents[2]

#: How a stage takes over (the reference attitude, the altitude held, the feed-forward throttle,
#: the stall entry's floor below it) and each side's own sets: the script's segment number, its
#: fixed heading and centred stick; the main job's trimmed heading and propeller lever.
ENTRY = {p.AP_THETA_REF_RAD, p.AP_ALTITUDE_CMD_FT, p.THROTTLE_CMD, STALL_FLOOR_FT, SEGMENT_PROP, p.ELEVATOR_CMD,
         p.AP_WINGS_LEVEL_ON, p.AP_ROLL_CMD_RAD, p.AP_HEADING_HOLD_ON, p.AP_HEADING_CMD_RAD, p.AP_YAW_DAMPER_ON,
         ADVANCE_CMD}


def _sets(stage: Stage, leave_out: set[str] = ENTRY) -> dict:
    targets = [s.prop for s in stage.sets]
    assert len(targets) == len(set(targets)), f"a property set twice in one stage: {targets}"
    return {s.prop: s.value for s in stage.sets if s.prop not in leave_out}


def _ends(stage: Stage) -> list:
    return [(e.status, e.test, e.message) for e in stage.ends]


@pytest.fixture(scope="module", params=["sentinel", "electric", "target-jet"])
def aircraft(request, tmp_path_factory) -> Aircraft:
    tmp = tmp_path_factory.mktemp(f"builders-{request.param}")
    return Aircraft.generate(load_spec(ROOT / "aircraft" / f"{request.param}.yaml"), tmp / "aircraft")


def _script_stages(ac: Aircraft, tmp: Path, altitude_m: float, tas_mps: float, segments: str) -> list:
    """The stages of every program of a script flown from a level trim at the condition."""
    path = tmp / "script.yaml"
    path.write_text(f"aircraft: {ROOT / 'aircraft' / (ac.spec.name + '.yaml')}\n"
                    f"initial: {{altitude_m: {altitude_m}, tas_mps: {tas_mps}}}\nsegments:\n{segments}")
    return [pr.stages for pr in plan_flight(load_script(path), ac).plan.programs]


def test_a_climb_segment_is_the_main_jobs_climb(aircraft, tmp_path):
    v = round(1.3 * aircraft.stall_speed_mps(0.0), 2)
    (script,) = _script_stages(aircraft, tmp_path, 100.0, v,
                               f"  - climb: {{to_altitude_m: 400, tas_mps: {v}, max_time_s: 900}}\n")
    (main,) = m.climb_plan(aircraft, 100.0, 400.0, v, 0.05, max_time_s=900.0).programs[0].stages
    assert _sets(script[0]) == _sets(main)
    ceiling = [e for e in _ends(main) if e[0] == "ceiling"]  # the main job's own: its climb may end at a ceiling
    assert len(ceiling) == 1 and _ends(script[0]) == [e for e in _ends(main) if e[0] != "ceiling"]


@pytest.mark.parametrize("leg", ["cruise", "cruise_climb"])
def test_a_cruise_segment_to_a_reserve_is_the_main_jobs_cruise(aircraft, tmp_path, leg):
    if leg == "cruise_climb" and not aircraft.propulsion.thruster.flies_cruise_climb:
        pytest.skip(f"{aircraft.spec.name} flies no cruise-climb (a jet's, eq. 4.17)")
    v = round(1.6 * aircraft.stall_speed_mps(1000.0), 2)
    (script,) = _script_stages(aircraft, tmp_path, 1000.0, v,
                               f"  - {leg}: {{tas_mps: {v}, reserve_fraction: 0.5, max_time_s: 3600}}\n")
    build = m.cruise_plan if leg == "cruise" else m.cruise_climb_plan
    args = (None,) if leg == "cruise" else ()
    (main,) = build(aircraft, 1000.0, v, *args, 0.5, 3600.0, dt_s=DT_S).programs[0].stages  # at the script's step
    assert _sets(script[0]) == _sets(main)
    assert _ends(script[0]) == _ends(main)


def test_a_glide_segment_is_the_main_jobs_glide(aircraft, tmp_path):
    v = round(1.5 * aircraft.stall_speed_mps(1500.0), 2)
    (script,) = _script_stages(aircraft, tmp_path, 1500.0, v,
                               f"  - glide: {{to_altitude_m: 1000, tas_mps: {v}, max_time_s: 120}}\n")
    (main,) = m.glide_plan(aircraft, 1500.0, v, 120.0).programs[0].stages
    assert _sets(script[0]) == _sets(main)
    # the main job glides for a time, the script down to an altitude: the builder's two ends
    assert [e[0] for e in _ends(main)] == ["ok"] and [e[0] for e in _ends(script[0])] == ["ok", "time_limit"]


def test_a_stall_segment_is_the_main_jobs_stall(aircraft, tmp_path):
    v = round(1.3 * aircraft.stall_speed_mps(1000.0), 2)
    _trim, script = _script_stages(aircraft, tmp_path, 1000.0, v, "  - trim: {hold_s: 5}\n  - stall: {}\n")
    main = m.stall_plan(aircraft, 1000.0, v).programs[0].stages
    assert len(script) == len(main) == 2
    # after the trim segment the altitude hold carries on (bumpless): the script engages no pitch mode
    carried = ENTRY | {p.AP_PITCH_MODE}
    for s, mn in zip(script, main, strict=True):
        assert _sets(s, carried) == _sets(mn, carried)
        assert _ends(s) == _ends(mn)
