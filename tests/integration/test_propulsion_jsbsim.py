"""The generated propulsion in real JSBSim: eta, power, brake SFC, fuel, battery, trim.

Most checks fly a test-only "wind tunnel" aircraft: the generated propulsion element on a body
held by ``forces/hold-down`` (accelerations zeroed) in a steady head wind, so the propeller sees
a fixed airspeed for as long as needed. The rest go through ``generate_aircraft``.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import jsbsim
import numpy as np
import pytest

from bundled_aircraft import spec_of
from thrust_stand import held_stand, write_stand
from uavflight import propulsion as pm
from uavflight.propulsion.piston import _piston_terms
from uavflight.units import FOOT, HORSEPOWER, KILOWATT_HOUR, POUND_FORCE, POUND_MASS

DT = 1.0 / 120.0


def write_tunnel(spec, root: Path) -> None:
    """A thrust stand: the generated propulsion on a point mass, no aerodynamics."""
    write_stand(spec, root)


def new_fdm(root: Path, name: str, dt: float = DT) -> jsbsim.FGFDMExec:
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.set_dt(dt)  # before load: FCS components take the step when built
    fdm.set_aircraft_path(str(root))
    fdm.set_engine_path(str(root))
    fdm.set_systems_path(str(root))
    assert fdm.load_model(name)
    return fdm


class Tunnel:
    """The stand at one altitude and wind speed, engine started after run_ic."""

    def __init__(self, root: Path, spec, airspeed_mps: float, altitude_m: float = 0.0,
                 throttle: float = 0.5, dt: float = DT):
        self.spec = spec
        self.fdm = held_stand(root, spec, airspeed_mps, altitude_m, throttle, dt)

    def run(self, seconds: float) -> None:
        for _ in range(round(seconds / self.fdm.get_delta_t())):
            self.fdm.run()

    @property
    def shaft_power_w(self) -> float:
        return self.fdm["propulsion/engine/power-hp"] * HORSEPOWER

    @property
    def thrust_n(self) -> float:
        return self.fdm["propulsion/engine/thrust-lbs"] * POUND_FORCE

    @property
    def axial_speed_mps(self) -> float:
        d = self.spec.propulsion.propeller.diameter_m
        return self.fdm["propulsion/engine/advance-ratio"] * self.fdm["propulsion/engine/propeller-rpm"] / 60 * d

    @property
    def eta(self) -> float:
        return self.thrust_n * self.axial_speed_mps / self.shaft_power_w


@pytest.fixture(scope="module")
def tunnel_root(tmp_path_factory):
    root = tmp_path_factory.mktemp("tunnel")
    for name in ("sentinel", "electric", "c172"):
        write_tunnel(spec_of(name), root)
    return root


@pytest.mark.parametrize("name", ["sentinel", "electric", "c172"])
def test_eta_at_the_design_point_in_jsbsim(tunnel_root, name):
    """eta = T V / P_shaft at J_design equals the spec's eta within 3 % (JSBSim's own T and P)."""
    spec = spec_of(name)
    prop = pm.build_propulsion(spec).model.propeller
    t = Tunnel(tunnel_root, spec, prop.design_speed_mps, throttle=0.5)
    t.run(3.0)
    # throttle to the design advance ratio (secant on J)
    th0, j0 = 0.5, t.fdm["propulsion/engine/advance-ratio"]
    th1 = 0.4
    for _ in range(12):
        t.fdm["fcs/throttle-cmd-norm"] = th1
        t.run(2.0)
        j1 = t.fdm["propulsion/engine/advance-ratio"]
        if abs(j1 - prop.design_advance_ratio) < 1e-4:
            break
        th0, th1, j0 = th1, float(np.clip(th1 + (prop.design_advance_ratio - j1) * (th1 - th0) / (j1 - j0),
                                          0.02, 1.0)), j1
    assert t.fdm["propulsion/engine/advance-ratio"] == pytest.approx(prop.design_advance_ratio, abs=2e-3)
    eta_spec = spec.propulsion.propeller.efficiency
    assert t.eta == pytest.approx(eta_spec, rel=0.03), f"eta {t.eta:.4f} vs spec {eta_spec}"
    # and the tables the book side reads give JSBSim's eta at the J it flew
    assert t.eta == pytest.approx(prop.efficiency(t.fdm["propulsion/engine/advance-ratio"]), rel=1e-3)


@pytest.mark.parametrize("altitude_m", [0.0, 2000.0, 4000.0])
def test_piston_power_matches_the_python_engine_model(tunnel_root, altitude_m):
    """JSBSim's FGPiston steady state equals piston_power_w at the rpm it runs (0.5 %)."""
    spec = spec_of("sentinel")
    built = pm.build_propulsion(spec)
    model = built.model
    for throttle in (1.0, 0.6):
        t = Tunnel(tunnel_root, spec, model.propeller.design_speed_mps, altitude_m, throttle)
        t.run(4.0)
        rpm = t.fdm["propulsion/engine/engine-rpm"]
        expected = pm.piston.piston_power_w(model.piston, altitude_m, rpm, throttle)
        assert t.shaft_power_w == pytest.approx(expected, rel=0.005)
        op = pm.operating_point(built, t.axial_speed_mps, altitude_m, throttle)
        assert rpm == pytest.approx(op.engine_rpm, rel=0.005)


@pytest.mark.parametrize("name", ["sentinel", "c172"])
def test_a_stopped_engine_absorbs_its_friction_while_the_propeller_windmills(tunnel_root, name):
    """Engine stopped (magnetos off, throttle closed) in a glide's head wind: FGPiston alone would
    charge the windmilling propeller only its pumping loss (it zeroes FMEP unless running); the
    generated power system puts the motoring friction back, so the shaft power is the Python
    model's pumping plus friction at the rpm the propeller windmills at (0.5 %, as the running
    engine's steady state is checked above)."""
    spec = spec_of(name)
    built = pm.build_propulsion(spec)
    model = built.model
    t = Tunnel(tunnel_root, spec, 0.6 * model.propeller.design_speed_mps, 1000.0, throttle=0.0)
    for prop, value in built.plant.stop():
        t.fdm[prop] = value
    t.run(20.0)
    assert t.fdm["propulsion/engine/set-running"] == 0  # (propulsion/set-running is write-only)
    rpm = t.fdm["propulsion/engine/engine-rpm"]
    assert rpm > 0.5 * model.piston.idle_rpm  # windmilling (the magnetos, not the rpm, keep it stopped)
    friction = pm.piston.friction_power_w(model.piston, rpm)
    # 1e-3: the system reads the rpm of the step before (systems run before propulsion), and the
    # heavy generated propeller is still settling towards its windmilling rpm (4e-5 measured)
    assert t.fdm["propulsion/engine/friction-hp"] * HORSEPOWER == pytest.approx(friction, rel=1e-3)
    _, pumping, _ = _piston_terms(model.piston, 1000.0, rpm, 0.0)
    assert t.shaft_power_w == pytest.approx(float(pumping) - friction, rel=0.005)
    assert t.thrust_n < 0  # the windmilling propeller drags
    # running again: FGPiston's own friction, none added on top
    for prop, value in built.plant.restart():
        t.fdm[prop] = value
    t.fdm["fcs/throttle-cmd-norm"] = 0.5
    t.run(2.0)
    assert t.fdm["propulsion/engine/set-running"] == 1 and t.shaft_power_w > 0  # it runs and drives
    assert t.fdm["propulsion/engine/friction-hp"] == 0.0


def test_piston_full_throttle_rpm_is_sensible(tunnel_root):
    spec = spec_of("sentinel")
    prop = pm.build_propulsion(spec).model.propeller
    for v in (prop.design_speed_mps, prop.max_level_speed_mps):
        t = Tunnel(tunnel_root, spec, v, 0.0, 1.0)
        t.run(4.0)
        assert t.fdm["propulsion/engine/engine-rpm"] <= 1.02 * prop.rated_rpm * spec.propulsion.gear_ratio
        assert t.fdm["propulsion/engine/helical-tip-Mach"] < 0.85


@pytest.mark.parametrize("fraction", [0.3, 0.5, 0.8])
def test_brake_sfc_is_the_spec_c_across_cruise_power(tunnel_root, fraction):
    """Fuel burnt / brake work = the spec's sfc_kg_per_kwh within 3 % at 30-80 % power."""
    spec = spec_of("sentinel")
    built = pm.build_propulsion(spec)
    model = built.model
    # a cruise speed where 80 % of rated power is within reach of the fixed-pitch propeller
    v = 0.5 * (model.propeller.design_speed_mps + model.propeller.max_level_speed_mps)
    # throttle for the wanted power from the Python model (rpm balance with the propeller)
    from scipy.optimize import brentq
    target = fraction * spec.propulsion.max_power_w
    throttle = brentq(lambda th: pm.operating_point(built, v, 0.0, th).shaft_power_w - target, 0.02, 1.0)
    t = Tunnel(tunnel_root, spec, v, 0.0, throttle)
    t.run(3.0)
    fuel0 = t.fdm["propulsion/total-fuel-lbs"] * POUND_MASS
    work = 0.0
    for _ in range(round(60.0 / DT)):
        t.fdm.run()
        work += t.shaft_power_w * DT
    burnt = fuel0 - t.fdm["propulsion/total-fuel-lbs"] * POUND_MASS
    sfc = burnt / work * KILOWATT_HOUR
    assert t.shaft_power_w == pytest.approx(target, rel=0.02)
    assert sfc == pytest.approx(spec.propulsion.sfc_kg_per_kwh, rel=0.03), f"{sfc:.4f} kg/kWh"
    flow = t.fdm["systems/fuel/flow-kgps"]
    assert flow == pytest.approx(spec.propulsion.sfc_kg_per_kwh / KILOWATT_HOUR * t.shaft_power_w, rel=2e-3)
    assert t.fdm["propulsion/engine/AFR"] == pytest.approx(14.7 / (14.7 * 0.083), rel=1e-3)


def test_engine_stops_when_the_fuel_is_gone(tmp_path):
    spec = spec_of("sentinel")
    spec = dataclasses.replace(spec, mass=dataclasses.replace(spec.mass, fuel_kg=0.005))
    write_tunnel(spec, tmp_path)
    t = Tunnel(tmp_path, spec, 30.0, 0.0, 1.0)
    t.run(10.0)  # ~4 g/s at full power: empty within two seconds
    assert t.fdm["propulsion/total-fuel-lbs"] == pytest.approx(0.0, abs=1e-9)
    assert t.fdm["systems/fuel/available"] == 0
    assert t.fdm["fcs/throttle-pos-norm"] == 0
    assert t.shaft_power_w <= 0.0


def test_battery_energy_after_ten_minutes_is_the_integral_of_drawn_power(tunnel_root):
    """Energy used after 600 s at fixed throttle = sum of P_shaft/eta_m dt from power-hp (0.5 %)."""
    spec = spec_of("electric")
    eta_m = spec.propulsion.motor_efficiency
    t = Tunnel(tunnel_root, spec, 15.0, 0.0, 0.6)
    t.run(1.0)
    t.fdm["systems/battery/reset"] = 1
    t.fdm.run()
    node = t.fdm.get_property_manager().get_node("propulsion/engine/power-hp", False)
    integral = 0.0
    for _ in range(round(600.0 / DT)):
        t.fdm.run()
        integral += node.get_double_value() * HORSEPOWER / eta_m * DT
    used = t.fdm["systems/battery/energy-used-j"]
    assert used == pytest.approx(integral, rel=0.005), f"{used:.1f} J vs {integral:.1f} J"
    assert t.fdm["systems/battery/energy-used-wh"] == pytest.approx(used / 3600.0)
    b = spec.propulsion.battery
    assert t.fdm["systems/battery/state-of-charge"] == pytest.approx(1 - used / (b.energy_wh * 3600.0))
    p_drawn = t.fdm["systems/battery/power-drawn-w"]
    assert t.fdm["systems/battery/current-a"] == pytest.approx(p_drawn / b.voltage_v)
    assert t.fdm["systems/battery/voltage-v"] == pytest.approx(b.voltage_v)


def test_battery_count_does_not_depend_on_dt(tmp_path):
    spec = spec_of("electric")
    write_tunnel(spec, tmp_path)
    used = []
    for dt in (1.0 / 60.0, 1.0 / 240.0):
        t = Tunnel(tmp_path, spec, 15.0, 0.0, 1.0, dt=dt)
        t.run(30.0)
        used.append(t.fdm["systems/battery/energy-used-j"])
    # full throttle: P_shaft is the rated power from the first step on
    expected = spec.propulsion.max_power_w / spec.propulsion.motor_efficiency * 30.0
    assert used == pytest.approx([expected, expected], rel=0.005)


def test_battery_cuts_the_throttle_at_the_usable_limit(tmp_path):
    spec = spec_of("electric")
    battery = dataclasses.replace(spec.propulsion.battery, energy_wh=1.0)
    spec = dataclasses.replace(spec, propulsion=dataclasses.replace(spec.propulsion, battery=battery))
    write_tunnel(spec, tmp_path)
    t = Tunnel(tmp_path, spec, 15.0, 0.0, 1.0)
    t.run(20.0)
    usable = battery.energy_wh * battery.usable_fraction * 3600.0
    assert t.fdm["systems/battery/available"] == 0
    assert t.fdm["fcs/throttle-pos-norm"] == 0
    assert t.fdm["systems/battery/energy-used-j"] == pytest.approx(usable, rel=0.01)
    assert t.fdm["systems/battery/energy-remaining-j"] == 0


# ---------------------------------------------------------------------------------------------
# Through the aircraft generator: trim, and the battery through trim and reset
# ---------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    from uavflight.generate import generate_aircraft

    root = tmp_path_factory.mktemp("generated")
    for name in ("sentinel", "electric"):
        generate_aircraft(spec_of(name), root)
    return root


def flight(root: Path, spec, airspeed_mps: float, altitude_m: float = 1000.0) -> jsbsim.FGFDMExec:
    fdm = new_fdm(root, spec.name)
    fdm["ic/h-sl-ft"] = altitude_m / FOOT
    fdm["ic/terrain-elevation-ft"] = altitude_m / FOOT - 1000.0
    fdm["ic/vt-fps"] = airspeed_mps / FOOT
    assert fdm.run_ic()
    for prop, value in pm.build_propulsion(spec).plant.start(0.5):
        fdm[prop] = value
    return fdm


@pytest.mark.parametrize("name", ["sentinel", "electric"])
def test_full_trim_passes_powered(generated, name):
    spec = spec_of(name)
    prop = pm.build_propulsion(spec).model.propeller
    for v in np.linspace(1.1 * prop.design_speed_mps, 0.85 * prop.max_level_speed_mps, 3):
        fdm = flight(generated, spec, float(v))
        fdm["simulation/do_simple_trim"] = 1  # raises if the trim fails
        assert 0.0 < fdm["fcs/throttle-pos-norm"] < 1.0
        if spec.propulsion.type == "electric":
            assert fdm["systems/battery/energy-used-j"] == 0.0


def test_battery_counts_through_trim_and_reset(generated):
    spec = spec_of("electric")
    eta_m = spec.propulsion.motor_efficiency
    built = pm.build_propulsion(spec)
    prop, pack = built.model.propeller, built.store
    fdm = flight(generated, spec, 1.3 * prop.design_speed_mps)
    fdm["simulation/do_simple_trim"] = 1
    assert fdm["systems/battery/energy-used-j"] == 0.0  # trim and run_ic count nothing

    def fly(seconds: float) -> float:
        total = 0.0
        for _ in range(round(seconds / DT)):
            fdm.run()
            total += fdm["propulsion/engine/power-hp"] * HORSEPOWER / eta_m * DT
        return total

    first = fly(20.0)
    assert fdm["systems/battery/energy-used-j"] == pytest.approx(first, rel=0.005)
    fdm["simulation/do_simple_trim"] = 1  # a second trim mid-flight adds nothing
    assert fdm["systems/battery/energy-used-j"] == pytest.approx(first, rel=0.005)
    fdm.reset_to_initial_conditions(0)
    assert fdm["systems/battery/energy-used-j"] == 0.0
    fdm["fcs/throttle-cmd-norm"] = 0.5
    again = fly(20.0)
    assert fdm["systems/battery/energy-used-j"] == pytest.approx(again, rel=0.005)
    for prop, value in pack.hold_counters(True):
        fdm[prop] = value
    held = fdm["systems/battery/energy-used-j"]
    fly(5.0)
    assert fdm["systems/battery/energy-used-j"] == held
    for prop, value in pack.hold_counters(False):
        fdm[prop] = value
    fdm[pack.reset_counters_prop] = 1
    fdm.run()
    assert fdm["systems/battery/energy-used-j"] == 0.0
    assert fdm["systems/battery/reset"] == 0.0  # one-shot
    fdm.run()
    assert fdm["systems/battery/energy-used-j"] > 0.0


def test_piston_fuel_falls_at_c_times_power_in_flight(generated):
    spec = spec_of("sentinel")
    prop = pm.build_propulsion(spec).model.propeller
    fdm = flight(generated, spec, prop.design_speed_mps * 1.2)
    fdm["simulation/do_simple_trim"] = 1
    fuel0 = fdm["propulsion/total-fuel-lbs"]
    assert fuel0 * POUND_MASS == pytest.approx(spec.mass.fuel_kg, rel=1e-4)  # trim burnt nothing
    work = 0.0
    for _ in range(round(30.0 / DT)):
        fdm.run()
        work += fdm["propulsion/engine/power-hp"] * HORSEPOWER * DT
    burnt = (fuel0 - fdm["propulsion/total-fuel-lbs"]) * POUND_MASS
    assert burnt / work * KILOWATT_HOUR == pytest.approx(spec.propulsion.sfc_kg_per_kwh, rel=0.01)
    assert not math.isnan(fdm["velocities/vt-fps"])
