"""Every maneuver is a plan, so every maneuver exports: climb, cruise, loiter, glide and stall as
plain JSBSim scripts, flown with ``FGFDMExec.load_script`` (no uavflight in the loop), give the
trajectory uavflight's own flight recorded, sample for sample.

Both runs are one program on one generated aircraft (the plan's sets and end tests applied by
Python between steps, or by JSBSim's events at the same steps), and the executor samples on the
session's step grid as JSBSim's ``<output>`` writes its rows, so every row falls on a sample.
A piston and an electric aircraft: the electric's trim needs a spin-up and its battery counter
is held and reset around it, which the script does with events.
"""

from pathlib import Path

import numpy as np
import pytest

from uavflight import maneuvers
from uavflight import units as u
from uavflight.export import export_flights, fly_exported
from uavflight.model import Aircraft
from uavflight.results import FlightResult, TimeHistory
from uavflight.spec import load_spec

ROOT = Path(__file__).resolve().parents[2]
# The same arithmetic on the same doubles in both runs; JSBSim prints its CSV with 18 significant
# digits. Measured: 0 to 2e-9 m and 5e-11 m/s; 1 um and 1 um/s leave room only for the last digit
# of a printed number.
EXACT_M, EXACT_MPS = 1e-6, 1e-6


def _flights(ac: Aircraft) -> dict:
    vs = ac.stall_speed_mps(0.0)
    return {
        "climb": maneuvers.climb(ac, 0.0, 120.0, 1.3 * vs),
        "cruise": maneuvers.cruise(ac, 1000.0, max_time_s=300.0),
        "loiter": maneuvers.cruise(ac, 1000.0, cl=maneuvers.loiter_lift_coefficient(ac), max_time_s=200.0,
                                   maneuver="loiter"),
        "glide": maneuvers.glide(ac, 1500.0, duration_s=40.0),
        "stall": maneuvers.stall(ac, 1000.0),
    }


@pytest.fixture(scope="module", params=["c172", "electric"])
def exported(request, tmp_path_factory):
    tmp = tmp_path_factory.mktemp(f"export-maneuvers-{request.param}")
    ac = Aircraft.generate(load_spec(ROOT / "aircraft" / f"{request.param}.yaml"), tmp / "uavflight")
    flights = _flights(ac)
    scripts = {e.script_xml.stem: e for e in export_flights(flights, ac.spec, ac.propulsion, ac.root, tmp / "jsbsim")}
    return flights, scripts


@pytest.mark.parametrize("name", ["climb", "cruise", "loiter", "glide", "stall"])
def test_an_exported_maneuver_flies_uavflights_trajectory(exported, name):
    flights, scripts = exported
    flight = flights[name]
    assert flight.plan is not None and len(flight.history) > 10, flight.message
    end_time, rows = fly_exported(scripts[name])
    t, h, v = flight.history["time_s"], flight.history["altitude_m"], flight.history["tas_mps"]
    tj = rows["simulation/sim-time-sec"]
    hj, vj = rows["position/h-sl-ft"] * u.FOOT, rows["velocities/vt-fps"] * u.FOOT
    # JSBSim's rows while the maneuver flies (before it: the initialisation file's state and the
    # trim); each must be one of uavflight's samples
    during = (tj >= t[0] - 1e-9) & (tj <= t[-1] + 1e-9)
    assert during.sum() >= len(t) - 2  # uavflight adds a sample where the maneuver starts and ends
    i = np.minimum(np.searchsorted(t, tj[during] - 1e-9), len(t) - 1)
    assert np.all(np.abs(t[i] - tj[during]) < 1e-9), "a JSBSim row fell between uavflight's samples"
    dh, dv = np.max(np.abs(h[i] - hj[during])), np.max(np.abs(v[i] - vj[during]))
    assert dh <= EXACT_M, f"{name}: altitude differs by {dh:.3g} m"
    assert dv <= EXACT_MPS, f"{name}: airspeed differs by {dv:.3g} m/s"
    # the script ends itself (simulation/terminate) one step after uavflight's maneuver ended
    assert end_time == pytest.approx(t[-1] + flight.plan.dt_s, abs=1e-6)


def test_a_loiter_that_is_the_cruise_is_not_exported_twice(tmp_path):
    ac = Aircraft.generate(load_spec(ROOT / "aircraft" / "sentinel.yaml"), tmp_path / "uavflight")
    glide = maneuvers.glide(ac, 1500.0, duration_s=5.0)
    not_flown = FlightResult("loiter", "ok", "the cruise's figures", TimeHistory({}), None)
    written = export_flights({"glide": glide, "loiter": not_flown}, ac.spec, ac.propulsion, ac.root,
                             tmp_path / "jsbsim")
    assert [e.script_xml.name for e in written] == ["glide.xml"]
    assert (tmp_path / "jsbsim" / "aircraft" / "sentinel" / "sentinel.xml").is_file()


def test_an_exported_constant_speed_cruise_sets_the_lever_back(tmp_path):
    """A constant-speed propeller's cruise: the exported script sets the lever back for its trim
    as the executor does, so JSBSim alone flies uavflight's trajectory at the cruise rpm."""
    import dataclasses


    spec = load_spec(ROOT / "aircraft" / "sentinel.yaml")
    prop = dataclasses.replace(spec.propulsion.propeller, kind="constant_speed")
    spec = dataclasses.replace(spec, propulsion=dataclasses.replace(spec.propulsion, propeller=prop))
    ac = Aircraft.generate(spec, tmp_path / "uavflight")
    flight = maneuvers.cruise(ac, 1000.0, max_time_s=120.0)
    (script,) = export_flights({"cruise": flight}, ac.spec, ac.propulsion, ac.root, tmp_path / "jsbsim")
    _, rows = fly_exported(script)
    t, v = flight.history["time_s"], flight.history["tas_mps"]
    tj, vj = rows["simulation/sim-time-sec"], rows["velocities/vt-fps"] * u.FOOT
    during = (tj >= t[0] - 1e-9) & (tj <= t[-1] + 1e-9)
    i = np.minimum(np.searchsorted(t, tj[during] - 1e-9), len(t) - 1)
    assert np.max(np.abs(v[i] - vj[during])) <= EXACT_MPS
    cruise_rpm = ac.propulsion.model.propeller.cruise_governor_rpm
    assert flight.history["propeller_rpm"][-1] == pytest.approx(cruise_rpm, rel=0.01)
