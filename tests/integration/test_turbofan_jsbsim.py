"""The generated turbofan in real JSBSim: FGTurbine's thrust against Mattingly's high-bypass lapse,
and the fuel it burns against c_t(M, h) x the thrust JSBSim reports (book eq. 4.8), on the thrust
stand of the turbojet's tests; and the compressible airframe's Mach terms in a trim."""

from __future__ import annotations

from pathlib import Path

import jsbsim
import numpy as np
import pytest

from thrust_stand import held_stand, write_stand
from uavflight import propulsion as pm
from uavflight.spec import load_spec
from uavflight.units import G0, POUND_FORCE, POUND_MASS

DT = 1.0 / 120.0
SPEC = Path(__file__).parents[2] / "aircraft" / "hale.yaml"


@pytest.fixture(scope="module")
def stand(tmp_path_factory):
    spec = load_spec(SPEC)
    root = tmp_path_factory.mktemp("stand")
    write_stand(spec, root)
    return root, spec


def held(root: Path, spec, airspeed_mps: float, altitude_m: float, throttle: float) -> jsbsim.FGFDMExec:
    return held_stand(root, spec, airspeed_mps, altitude_m, throttle, DT, settle_s=5.0)


def thrust_n(fdm) -> float:
    return fdm["propulsion/engine/thrust-lbs"] * POUND_FORCE


# the cruise thrusts the HALE flies (throttle 0.4-0.8) and full throttle, sea level to the
# stratosphere (11-18 km), Mach 0.2 to 0.6
CONDITIONS = [(0.0, 70.0, 0.5), (0.0, 200.0, 1.0), (5000.0, 150.0, 0.7), (11000.0, 170.0, 0.8),
              (15000.0, 160.0, 1.0), (18000.0, 150.0, 0.9)]


@pytest.mark.parametrize(("altitude_m", "tas_mps", "throttle"), CONDITIONS)
def test_fuel_burnt_is_mattinglys_c_t_times_the_thrust_jsbsim_reports(stand, altitude_m, tas_mps, throttle):
    """Fuel weight burnt / int(T dt) = c_t,SL (1 + 1.2 M) sqrt(theta) at the condition within 1 %
    (the issue's figure; what remains is JSBSim's Mach and temperature against our ISA's, about
    1e-4, and the step)."""
    root, spec = stand
    fdm = held(root, spec, tas_mps, altitude_m, throttle)
    fuel0 = fdm["propulsion/total-fuel-lbs"] * POUND_MASS
    impulse = 0.0
    for _ in range(round(60.0 / DT)):
        fdm.run()
        impulse += thrust_n(fdm) * DT
    burnt = fuel0 - fdm["propulsion/total-fuel-lbs"] * POUND_MASS
    c_t = burnt * G0 / impulse
    c_model = float(pm.build_propulsion(spec).model.tsfc_at(altitude_m, tas_mps))
    assert c_t == pytest.approx(c_model, rel=0.01), f"c_t {c_t:.6g} 1/s against {c_model:.6g}: {c_t / c_model - 1:+.3%}"


@pytest.mark.parametrize(("altitude_m", "tas_mps", "throttle"), CONDITIONS)
def test_thrust_is_mattinglys_lapse_at_every_throttle(stand, altitude_m, tas_mps, throttle):
    """FGTurbine's steady thrust = T_SL alpha(M, h) (f + (1 - f) x^2) within 0.5 % (JSBSim's ISA
    and ours differ by under 0.1 %; the spools settle to 1e-4 in 5 s)."""
    root, spec = stand
    fdm = held(root, spec, tas_mps, altitude_m, throttle)
    expected = pm.build_propulsion(spec).model.thrust_n(altitude_m, throttle, tas_mps)
    assert thrust_n(fdm) == pytest.approx(expected, rel=0.005)


def test_the_compressible_airframe_trims_at_altitude_and_speed(tmp_path):
    """The HALE at Mach 0.56 at 11 km trims at a smaller alpha (from the aircraft's zero-lift angle)
    than the incompressible trimmed lift curve needs for the C_L JSBSim flew, by about the wing's
    compressible Helmbold ratio a(M)/a(0) (1.15 at AR 25): within 3 %, what the tail's share of the
    lift at its own ratio (AR 4) and the trimmed elevator leave."""
    from uavflight.aero import lift_slope_mach_ratio
    from uavflight.maneuvers import trim
    from uavflight.model import Aircraft

    ac = Aircraft.generate(load_spec(SPEC), tmp_path)
    t = trim(ac, 11000.0, 165.0)
    assert t.status == "ok", t.message
    a = ac.aero
    grid = a.alpha_table_rad
    attached = (grid > a.alpha_attached_min_rad) & (grid < a.alpha_attached_max_rad)
    alpha_incompressible = float(np.interp(t.cl_aero, a.lift_coefficient(grid[attached]), grid[attached]))
    ratio = (alpha_incompressible - a.alpha_zero_lift_rad) / (t.alpha_rad - a.alpha_zero_lift_rad)
    expected = float(lift_slope_mach_ratio(a.wing_section_cl_alpha_per_rad, a.aspect_ratio, 165.0 / 295.07))
    assert expected > 1.1
    assert ratio == pytest.approx(expected, rel=0.03), f"alpha ratio {ratio:.4f} against a(M)/a(0) {expected:.4f}"
    (xml,) = tmp_path.rglob("hale.xml")
    text = xml.read_text()
    assert "aero/coefficient/CD-wave" in text and "aero/function/mach-lift-ratio-wing" in text


@pytest.mark.slow  # 2,500 s of flight on a 11,600 kg aircraft, about 15 s
def test_the_bundled_stratosphere_script_passes(tmp_path):
    """scripts/hale-stratosphere.yaml: a climb through the tropopause, a cruise at 11.3 km and a
    cruise-climb in the isothermal layer, each check with the tolerance the script states; the
    cruise-climb ends above 11 km, where the ISA temperature is constant."""
    from uavflight.flighttest.parse import load_script
    from uavflight.flighttest.run import run_script

    script = Path(__file__).parents[2] / "scripts" / "hale-stratosphere.yaml"
    run = run_script(load_script(script), tmp_path)
    assert all(c.passed for c in run.checks), [c.message for c in run.checks if not c.passed]
    h = run.flights["cruise_climb"].history["altitude_m"]
    assert h[0] > 11000.0 and h[-1] > h[0] + 50.0  # the altitude rose in the stratosphere as the fuel burnt
    # the autopilot's target is the isothermal layer's altitude of sigma_start W / W_start: within
    # 0.1 % (its tracking; the troposphere's formula alone put it 0.5 % high here, 3.7 % from 11 km
    # to 16.3 km)
    (final,) = [c for c in run.checks if c.name.startswith("final_altitude_m")]
    assert abs(final.error) < 0.001, final.message
