"""Propulsion models without JSBSim: propeller tables, engine power and lapse, fuel, XML structure."""

from __future__ import annotations

import dataclasses
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from uavflight import propulsion as pm
from uavflight.atmosphere import RHO0, isa
from uavflight.errors import GenerationError
from uavflight.jsbsim_xml.propulsion import BATTERY_PROPERTIES, FUEL_PROPERTIES, propulsion_xml
from uavflight.spec import load_spec

AIRCRAFT = sorted(p.stem for p in (Path(__file__).parents[2] / "aircraft").glob("*.yaml"))


def spec_of(name: str):
    return load_spec(Path(__file__).parents[2] / "aircraft" / f"{name}.yaml")


@pytest.mark.parametrize("name", AIRCRAFT)
def test_eta_at_design_advance_ratio_is_the_spec_eta(name):
    # the requirement is 3 %; the tables are scaled to give it exactly
    spec = spec_of(name)
    prop = pm.build_propulsion(spec).propeller
    eta = prop.efficiency(prop.design_advance_ratio)
    assert eta == pytest.approx(spec.propulsion.propeller.efficiency, rel=1e-6), (
        f"eta(J_d) {eta:.4f} vs spec {spec.propulsion.propeller.efficiency}")
    assert 0.55 <= prop.installation_factor <= 1.15


@pytest.mark.parametrize("name", AIRCRAFT)
def test_propeller_curves_are_physical(name):
    prop = pm.build_propulsion(spec_of(name)).propeller
    j = np.asarray(prop.advance_ratio)
    ct = np.asarray(prop.thrust_coefficient_table)
    cp = np.asarray(prop.power_coefficient_table)
    assert j[0] == 0.0 and ct[0] > 0 and cp[0] > 0, "static thrust region"
    j0 = prop.zero_thrust_advance_ratio
    assert prop.design_advance_ratio < j0
    assert ct[-1] < 0 and cp[-1] < 0, "windmilling at high J"
    beyond = j > j0
    assert np.all(ct[beyond] < 0)
    eta = np.asarray(prop.efficiency(np.linspace(0, j0, 200)))
    assert eta[0] == 0.0 and eta.max() < 0.95
    # fall-off away from the design point, on both sides
    jd, eta_d = prop.design_advance_ratio, prop.efficiency(prop.design_advance_ratio)
    assert prop.efficiency(0.5 * jd) < eta_d - 0.05
    assert prop.efficiency(0.5 * (jd + j0) + 0.5 * (j0 - jd) * 0.5) < eta_d
    assert prop.efficiency(j0) < 0.2


@pytest.mark.parametrize("name", AIRCRAFT)
def test_eta_below_the_actuator_disk_limit(name):
    # momentum theory: eta <= 2 / (1 + sqrt(1 + 8 C_T / (pi J^2))) (Glauert)
    prop = pm.build_propulsion(spec_of(name)).propeller
    j = np.linspace(0.05, prop.zero_thrust_advance_ratio * 0.98, 60)
    ct = np.asarray(prop.thrust_coefficient(j))
    ideal = 2.0 / (1.0 + np.sqrt(1.0 + 8.0 * ct / (math.pi * j**2)))
    assert np.all(np.asarray(prop.efficiency(j)) <= ideal + 1e-9)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_full_throttle_rpm_is_sensible(name):
    spec = spec_of(name)
    model = pm.build_propulsion(spec)
    prop = model.propeller
    rated_engine = prop.rated_rpm * spec.propulsion.gear_ratio
    for v in (prop.design_speed_mps, 0.5 * (prop.design_speed_mps + prop.max_level_speed_mps),
              prop.max_level_speed_mps):
        op = pm.operating_point(spec, v, 0.0, 1.0)
        assert op.engine_rpm <= 1.02 * rated_engine, f"{v:.1f} m/s: {op.engine_rpm:.0f} rpm"
        assert op.helical_tip_mach < 0.85


def test_bem_static_and_windmill_signs():
    ct, cp = pm.bem_coefficients([0.0, 0.5, 2.0], pitch_ratio=0.8, chord_scale=1.0, blades=2)
    assert ct[0] > ct[1] > 0 > ct[2]
    assert cp[0] > 0 > cp[2]


@pytest.mark.parametrize("name", [n for n in AIRCRAFT if spec_of(n).propulsion.type == "piston"])
def test_piston_rated_power_and_gagg_ferrar_lapse(name):
    spec = spec_of(name)
    e = pm.build_propulsion(spec).piston
    assert pm.piston_power_w(e, 0.0, e.rated_rpm) == pytest.approx(spec.propulsion.max_power_w, rel=1e-9)
    for h in (1000.0, 3000.0, 6000.0):
        sigma = float(isa(h).density_kgm3) / RHO0
        gagg = spec.propulsion.max_power_w * (1.132 * sigma - 0.132)
        assert pm.shaft_power_available_w(spec, h) == pytest.approx(gagg, rel=0.01)
    # part throttle gives less, and power falls with rpm below rated
    assert pm.piston_power_w(e, 0.0, e.rated_rpm, 0.5) < 0.8 * spec.propulsion.max_power_w
    assert pm.piston_power_w(e, 0.0, 0.8 * e.rated_rpm) < spec.propulsion.max_power_w


def test_brake_sfc_is_the_spec_c():
    spec = spec_of("sentinel")
    assert pm.brake_sfc_kg_per_kwh(spec) == spec.propulsion.sfc_kg_per_kwh
    # c kg/kWh at 10 kW is 10 c kg/h
    c = spec.propulsion.sfc_kg_per_kwh
    assert pm.fuel_flow_kgps(spec, 10e3) == pytest.approx(10.0 * c / 3600.0, rel=1e-12)
    assert pm.fuel_flow_kgps(spec, -500.0) == 0.0
    with pytest.raises(ValueError):
        pm.brake_sfc_kg_per_kwh(spec_of("electric"))


def test_design_speed_defaults_to_max_l_over_d():
    spec = spec_of("sentinel")  # no design_speed_mps in the file
    w, s = spec.gross_weight_n, spec.wing.area_m2
    k = math.pi * spec.wing.aspect_ratio * spec.wing.oswald_efficiency * spec.drag.cd0
    assert pm.design_speed_mps(spec) == pytest.approx(math.sqrt(2 * w / (1.225 * s)) * k**-0.25, rel=1e-12)


def test_electric_has_no_lapse_and_a_battery():
    spec = spec_of("electric")
    m = pm.build_propulsion(spec)
    assert pm.shaft_power_available_w(spec, 4000.0) == spec.propulsion.max_power_w
    b = spec.propulsion.battery
    assert m.battery.usable_energy_j == pytest.approx(b.energy_wh * b.usable_fraction * 3600.0)
    assert m.battery.capacity_ah == pytest.approx(b.energy_wh / b.voltage_v)


@pytest.mark.parametrize("name", AIRCRAFT)
def test_inertia_at_least_the_trim_steady_state_minimum(name):
    prop = pm.build_propulsion(spec_of(name)).propeller
    assert prop.ixx_kgm2 >= prop.ixx_steady_state_kgm2 > 0
    assert prop.ixx_kgm2 >= prop.ixx_physical_kgm2 > 0


def test_unreachable_efficiency_is_a_generation_error():
    spec = spec_of("sentinel")
    bad = dataclasses.replace(spec, propulsion=dataclasses.replace(
        spec.propulsion, propeller=dataclasses.replace(spec.propulsion.propeller, efficiency=0.92,
                                                       diameter_m=0.4)))
    with pytest.raises(GenerationError, match="propeller"):
        pm.build_propulsion(bad)


@pytest.mark.parametrize("name", ["sentinel", "electric"])
def test_xml_files_parse_and_expose_the_properties(name):
    spec = spec_of(name)
    px = propulsion_xml(spec, (1.0, 0.0, 0.0), (2.0, 0.0, 0.1), (0.9, 0.0, 0.0))
    assert set(px.files) == {f"Engines/{name}_engine.xml", f"Engines/{name}_prop.xml",
                             f"Systems/{name}_power.xml"}
    assert px.system_files == [f"{name}_power"]
    for text in px.files.values():
        ET.fromstring(text.split("?>", 1)[1])
    root = ET.fromstring(px.propulsion_element)
    assert root.tag == "propulsion"
    thruster = root.find("engine/thruster")
    assert thruster.get("file") == f"{name}_prop"
    assert [float(thruster.find(f"location/{a}").text) for a in "xyz"] == [2.0, 0.0, 0.1]
    prop = ET.fromstring(px.files[f"Engines/{name}_prop.xml"].split("?>", 1)[1])
    rows = prop.find("table[@name='C_THRUST']/tableData").text.split("\n")
    assert len([r for r in rows if r.strip()]) == len(pm.build_propulsion(spec).propeller.advance_ratio)
    system = ET.fromstring(px.files[f"Systems/{name}_power.xml"].split("?>", 1)[1])
    names = {c.get("name") for c in system.iter() if c.get("name")}
    declared = {p.text for p in system.findall("property")}
    assert "ap/throttle-cmd-norm" in declared
    outputs = {o.text for o in system.iter("output")}
    assert "fcs/throttle-pos-norm" in outputs
    if spec.propulsion.is_electric:
        assert set(BATTERY_PROPERTIES) <= names | declared
        assert root.find("tank") is None
    else:
        assert set(FUEL_PROPERTIES) <= names
        assert {"fcs/mixture-pos-norm", "propulsion/fuel_freeze",
                "propulsion/tank[0]/external-flow-rate-pps"} <= outputs
        tank = root.find("tank")
        assert float(tank.find("contents").text) == spec.mass.fuel_kg
    assert all(" = " in line for line in px.header_lines)


def test_friction_power_is_fmep_times_swept_volume_per_two_revolutions():
    """A four-stroke's friction power is FMEP V_d N/120 [W], FMEP = static + dynamic x 2 S N/60
    (hand formula in SI; FGPiston writes the same with its own hp constant)."""
    e = pm.build_propulsion(spec_of("c172")).piston
    for rpm in (0.0, 1000.0, e.rated_rpm):
        piston_speed = 2 * e.stroke_m * rpm / 60
        fmep = e.static_fmep_pa + e.dynamic_fmep_pa_per_mps * piston_speed
        # 1e-6: FGPiston's hp constant takes 745.7 W/hp, the exact horsepower is 745.69987 (1.7e-7)
        assert pm.friction_power_w(e, rpm) == pytest.approx(fmep * e.displacement_m3 * rpm / 120, rel=1e-6, abs=1e-9)
    # the running engine's steady state carries the same friction
    _, _, friction = pm._piston_terms(e, 0.0, e.rated_rpm, 1.0)
    assert -float(friction) == pytest.approx(pm.friction_power_w(e, e.rated_rpm), rel=1e-12)
