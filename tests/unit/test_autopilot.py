"""Autopilot loop design: closed-loop poles where the design puts them, signs from the derivatives."""

import math
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from uavflight.aero import build_aero_model
from uavflight.autopilot import AutopilotPlant, design_gains
from uavflight.geometry import build_geometry
from uavflight.jsbsim_xml.autopilot import autopilot_plant, autopilot_system_xml
from uavflight.propulsion import build_propulsion
from uavflight.spec import load_spec

ROOT = Path(__file__).resolve().parents[2]

PLANT = AutopilotPlant(
    mass_kg=150.0, ixx_kgm2=72.0, iyy_kgm2=52.0, izz_kgm2=120.0, wing_area_m2=3.5, span_m=5.6, chord_m=0.625,
    design_tas_mps=29.0, design_density_kgm3=1.225, cm_alpha=-0.54, cm_q=-14.0, cm_delta_e=-1.36,
    elevator_max_rad=0.436, cl_p=-0.55, cl_delta_a=0.46, aileron_max_rad=0.349, cn_beta=0.05, cn_r=-0.07,
    cn_delta_r=-0.048, rudder_max_rad=0.436, max_thrust_n=400.0,
)


def _roll_poles(p: AutopilotPlant) -> np.ndarray:
    g = design_gains(p)
    q = p.design_qbar_pa
    l_delta = q * p.wing_area_m2 * p.span_m * p.cl_delta_a * p.aileron_max_rad / p.ixx_kgm2
    l_p = q * p.wing_area_m2 * p.span_m * p.cl_p * p.span_m / (2 * p.design_tas_mps) / p.ixx_kgm2
    # phi'' = L_p phi' + L_delta (K_p (phi_c - phi) - K_d phi'): s^2 + (K_d L_delta - L_p) s + K_p L_delta
    return np.roots([1.0, g.roll_kd * l_delta - l_p, g.roll_kp * l_delta])


def test_roll_loop_places_its_slow_pole_at_the_design_bandwidth():
    poles = _roll_poles(PLANT)
    assert np.all(poles.real < 0)
    # the design bandwidth is 1.5 rad/s: the slowest pole sits there (within the root finder's rounding)
    assert min(abs(poles.real)) == pytest.approx(1.5, rel=1e-6)


def test_roll_loop_with_heavy_roll_damping_is_not_sluggish():
    # a 6 kg aircraft: Ixx 0.77 kg m^2 makes -L_p ~ 10 /s, far above 2 zeta omega = 2.7 /s
    light = replace(PLANT, mass_kg=6.35, ixx_kgm2=0.77, wing_area_m2=0.6, span_m=2.8, chord_m=0.22,
                    design_tas_mps=13.3)
    poles = _roll_poles(light)
    assert min(abs(poles.real)) == pytest.approx(1.5, rel=1e-6)  # not 0.23 /s, which crept into a spiral


def test_signs_follow_the_control_derivatives():
    g = design_gains(PLANT)
    assert g.elevator_sign == -1.0  # positive elevator pitches nose-down (Cm_de < 0)
    assert g.aileron_sign == 1.0  # positive aileron rolls right (Cl_da > 0)
    assert g.rudder_sign == -1.0  # positive rudder yaws nose-left (Cn_dr < 0)
    flipped = design_gains(replace(PLANT, cm_delta_e=1.36, cl_delta_a=-0.46, cn_delta_r=0.048))
    assert (flipped.elevator_sign, flipped.aileron_sign, flipped.rudder_sign) == (1.0, -1.0, 1.0)


def test_speed_loops_scale_with_mass_and_thrust():
    g = design_gains(PLANT)
    heavier = design_gains(replace(PLANT, mass_kg=300.0))
    # dV/dt = T_max dthrottle / m: twice the mass needs twice the throttle gain for the same response
    assert heavier.throttle_kp == pytest.approx(2 * g.throttle_kp, rel=1e-12)
    # heading: psi-dot = g tan(phi) / V, a 10 s time constant
    assert g.heading_k == pytest.approx(29.0 / (9.80665 * 10.0), rel=1e-12)


@pytest.mark.parametrize("name", ["sentinel", "electric", "c172"])
def test_system_xml_is_well_formed_and_declares_its_inputs(name):
    spec = load_spec(ROOT / "aircraft" / f"{name}.yaml")
    aero = build_aero_model(spec)
    propulsion = build_propulsion(spec)
    geometry = build_geometry(spec, aero.cg_fraction_mac, propulsion.thruster.radius_m)
    root = ET.fromstring(autopilot_system_xml(spec, aero, geometry, propulsion))
    assert root.tag == "system"
    declared = {p.text for p in root.findall("property")}
    for needed in ("ap/wings-level-on", "ap/heading-hold-on", "ap/pitch-mode", "ap/throttle-mode",
                   "ap/altitude-cmd-ft", "ap/airspeed-cmd-fps", "ap/cl-cmd", "ap/theta-ref-rad"):
        assert needed in declared
    outputs = {f.get("name") for f in root.iter("fcs_function")}
    assert {"ap/elevator-cmd-norm", "ap/aileron-cmd-norm", "ap/rudder-cmd-norm", "ap/throttle-cmd-norm"} <= outputs
    plant = autopilot_plant(spec, aero, geometry, propulsion)
    assert plant.design_tas_mps > math.sqrt(2 * plant.mass_kg * 9.80665 / (1.225 * spec.wing.area_m2 * aero.cl_max))
