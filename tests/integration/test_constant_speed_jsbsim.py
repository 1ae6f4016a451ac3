"""The constant-speed propeller in real JSBSim: FGPropeller's governor holds the rated rpm at
full throttle over the climb speeds, trimmed and flown, and the full shaft power is there at every
speed, which is what the book's P_A = eta P_e with rated power assumes."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from uavflight.maneuvers import climb, climb_curve
from uavflight.model import Aircraft
from uavflight.spec import load_spec

ROOT = Path(__file__).resolve().parents[2]


def constant_speed(name: str, tmp_path_factory) -> Aircraft:
    """The bundled spec ``name`` with its propeller made constant-speed, generated."""
    spec = load_spec(ROOT / "aircraft" / f"{name}.yaml")
    prop = dataclasses.replace(spec.propulsion.propeller, kind="constant_speed")
    spec = dataclasses.replace(spec, propulsion=dataclasses.replace(spec.propulsion, propeller=prop))
    return Aircraft.generate(spec, tmp_path_factory.mktemp(f"{name}-cs"))


@pytest.fixture(scope="module")
def sentinel_cs(tmp_path_factory):
    return constant_speed("sentinel", tmp_path_factory)


def test_the_governor_holds_the_rpm_over_the_climb_speeds(sentinel_cs):
    """Every steady full-throttle climb of the sea-level climb curve (1.15 V_stall to near V_max)
    turns the governor's rpm within 1 % (the issue's figure; JSBSim's steady state settles far
    closer) and draws the rated power within 1 % (FGPiston at rated rpm and full throttle)."""
    ac = sentinel_cs
    prop = ac.propulsion.model.propeller
    curve = climb_curve(ac, altitude_m=0.0)
    assert curve.status == "ok", curve.message
    speeds = [p.tas_mps for p in curve.points]
    assert max(speeds) / min(speeds) > 1.6
    for p in curve.points:
        t = p.trim
        assert t.propeller_rpm == pytest.approx(prop.governor_rpm, rel=0.01), f"{p.tas_mps:.1f} m/s"
        assert t.shaft_power_w == pytest.approx(ac.spec.propulsion.max_power_w, rel=0.01), f"{p.tas_mps:.1f} m/s"


@pytest.mark.parametrize("speed_factor", [1.25, 1.9])
def test_the_governor_holds_the_rpm_in_a_flown_climb(sentinel_cs, speed_factor):
    """A flown full-throttle climb of 200 m at a slow and a fast climb speed: every sample after
    the first 5 s within 1 % of the governor's rpm (the loop's slowest time constant is 2 s by
    the governor scale's design, and the density falls 2 % over the climb)."""
    ac = sentinel_cs
    prop = ac.propulsion.model.propeller
    v = speed_factor * float(np.sqrt(2 * ac.spec.gross_weight_n / (1.225 * ac.spec.wing.area_m2 * ac.aero.cl_max)))
    r = climb(ac, 300.0, 500.0, v)
    assert r.ok, r.message
    h = r.history
    late = h["time_s"] - h["time_s"][0] >= 5.0
    rpm = h["propeller_rpm"][late]
    assert np.max(np.abs(rpm / prop.governor_rpm - 1)) < 0.01, (rpm.min(), rpm.max(), prop.governor_rpm)


@pytest.fixture(scope="module")
def electric_cs(tmp_path_factory):
    return constant_speed("electric", tmp_path_factory)


@pytest.mark.parametrize("which", ["sentinel_cs", "electric_cs"])
def test_the_cruise_rpm_saves_power_by_the_propellers_efficiency(which, request):
    """Level trims at the range and endurance C_L at 1,000 m, the lever forward (rated rpm) and
    back (cruise rpm): the governor holds each rpm within 1 %, and at the same speed (so the same
    drag and thrust power) the shaft power falls by the ratio of the propeller efficiencies, to
    within 1 % (thrust equals drag to trim's tolerance; the thrust line's small inclination differs
    a little with the throttle). The gain is the physical one: at part power the rated rpm puts
    the blades at a fine pitch and a low advance ratio, below the peak of eta(J); at the cruise
    rpm eta is at least 0.05 higher at the range C_L (measured: 0.56 to 0.81 on the sentinel)."""
    from uavflight.executor import trimmed_session
    from uavflight.maneuvers import cruise_lift_coefficient, loiter_lift_coefficient

    ac = request.getfixturevalue(which)
    prop = ac.propulsion.model.propeller
    for cl in (cruise_lift_coefficient(ac), loiter_lift_coefficient(ac)):
        v = ac.speed_for_cl_mps(cl, 1000.0)
        _, rated = trimmed_session(ac, 1000.0, v)
        _, back = trimmed_session(ac, 1000.0, v, cruise_rpm=True)
        assert rated.success and back.success, (rated.message, back.message)
        assert rated.propeller_rpm == pytest.approx(prop.governor_rpm, rel=0.01)
        assert back.propeller_rpm == pytest.approx(prop.cruise_governor_rpm, rel=0.01)
        eta_rated = rated.thrust_n * v / rated.shaft_power_w
        eta_back = back.thrust_n * v / back.shaft_power_w
        assert back.shaft_power_w / rated.shaft_power_w == pytest.approx(eta_rated / eta_back, rel=0.01)
        if cl == cruise_lift_coefficient(ac):
            assert eta_back > eta_rated + 0.05, (eta_rated, eta_back)


def test_a_flown_cruise_holds_the_cruise_rpm(sentinel_cs):
    """Ten minutes of the range cruise flown at 1,000 m: every sample after the first 5 s within
    1 % of the cruise rpm (the issue's figure for the governor), and the as-flown eta within 0.01
    of the cruise trim's (the leg is the trim, flown)."""
    from uavflight.maneuvers import cruise

    prop = sentinel_cs.propulsion.model.propeller
    r = cruise(sentinel_cs, 1000.0, max_time_s=600.0)
    assert r.status == "time_limit", r.message
    h = r.history
    late = h["time_s"] - h["time_s"][0] >= 5.0
    rpm = h["propeller_rpm"][late]
    assert np.max(np.abs(rpm / prop.cruise_governor_rpm - 1)) < 0.01, (rpm.min(), rpm.max())
    eta = h["thrust_n"][late] * h["tas_mps"][late] / h["shaft_power_w"][late]
    t = r.trim
    assert np.median(eta) == pytest.approx(t.thrust_n * t.tas_mps / t.shaft_power_w, abs=0.01)


def test_an_engine_out_glide_pulls_the_lever_back(sentinel_cs):
    """Power off, the lever goes back as a pilot pulls it to low rpm to stretch a glide: the
    governor coarsens the windmilling blades to hold the cruise rpm (its lowest setting) within
    1 % over the glide's last half, and the windmilling drag falls below the airframe's (measured
    on the sentinel at 1,000 m: 86 N against 107 N; with the lever left forward the blades stayed
    fine and windmilled at 3,775 rpm for 254 N, a glide ratio of 3.9 against 7.5). The glide row
    is set beside the as-flown book (the propeller's drag added) within its tolerance."""
    from uavflight.compare import compare_glide
    from uavflight.maneuvers import glide
    from uavflight.predict import book_aircraft_from_spec

    prop = sentinel_cs.propulsion.model.propeller
    r = glide(sentinel_cs, 1000.0)
    assert r.ok, r.message
    h = r.history
    last = h["time_s"] >= h["time_s"][-1] - 60.0
    rpm = h["propeller_rpm"][last]
    assert np.max(np.abs(rpm / prop.cruise_governor_rpm - 1)) < 0.01, (rpm.min(), rpm.max())
    f = r.figures
    assert -f.thrust_n < f.drag_n, (f.thrust_n, f.drag_n)
    ratio, _ = compare_glide(sentinel_cs, book_aircraft_from_spec(sentinel_cs.spec), r)
    assert ratio.passed, ratio
