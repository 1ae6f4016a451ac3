"""The constant-speed propeller without JSBSim: the spec key, its tables over the pitch, its
governor's loop and the file FGPropeller reads."""

from __future__ import annotations

import copy
import dataclasses
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

from uavflight import propulsion as pm
from uavflight.errors import SpecError
from uavflight.jsbsim_xml.propulsion import propeller_xml
from uavflight.propulsion.propeller import GOVERNOR_RATIO, blade_angle_deg
from uavflight.spec import load_spec, parse_spec

ROOT = Path(__file__).resolve().parents[2]


def constant_speed(name: str):
    spec = load_spec(ROOT / "aircraft" / f"{name}.yaml")
    prop = dataclasses.replace(spec.propulsion.propeller, kind="constant_speed")
    return dataclasses.replace(spec, propulsion=dataclasses.replace(spec.propulsion, propeller=prop))


def test_the_kind_is_fixed_pitch_unless_the_spec_says_constant_speed():
    raw = yaml.safe_load((ROOT / "aircraft" / "sentinel.yaml").read_text())
    assert parse_spec(raw, "s.yaml").propulsion.propeller.kind == "fixed_pitch"
    raw["propulsion"]["propeller"]["kind"] = "constant_speed"
    assert parse_spec(raw, "s.yaml").propulsion.propeller.kind == "constant_speed"
    bad = copy.deepcopy(raw)
    bad["propulsion"]["propeller"]["kind"] = "variable"
    with pytest.raises(SpecError) as info:
        parse_spec(bad, "s.yaml")
    assert info.value.problems == [
        "propulsion.propeller.kind: must be 'fixed_pitch' or 'constant_speed', got 'variable'"]


@pytest.mark.parametrize("name", ["sentinel", "electric"])
def test_the_design_pitch_column_is_the_fixed_pitch_propeller(name):
    """The same blades: at the design blade angle the 2-D tables are the fixed-pitch design's
    (the same BEM at the same pitch, the same installation factor), so eta at the design point
    is the spec's there too (to the linear interpolation between J rows, 0.5 %)."""
    cs = pm.build_propulsion(constant_speed(name)).model.propeller
    fp = pm.propeller.design_propeller(load_spec(ROOT / "aircraft" / f"{name}.yaml"))
    assert cs.constant_speed and not fp.constant_speed
    assert cs.design_blade_angle_deg == pytest.approx(blade_angle_deg(fp.pitch_ratio), rel=1e-12)
    assert cs.design_blade_angle_deg in cs.blade_angles_deg
    ct, cp = cs.coefficients_at_pitch(fp.design_advance_ratio, cs.design_blade_angle_deg)
    eta = fp.design_advance_ratio * ct / cp
    assert eta == pytest.approx(fp.design_efficiency, rel=5e-3)
    # from the design pitch up, coarser pitch absorbs more power at the same J (until the blades
    # stall); the finest columns windmill there (C_P < 0)
    cp_grid = np.asarray(cs.power_coefficient_grid)
    j = np.asarray(cs.advance_ratio_grid)
    i = int(np.searchsorted(j, fp.design_advance_ratio))
    k = cs.blade_angles_deg.index(cs.design_blade_angle_deg)
    assert np.all(np.diff(cp_grid[i, k:k + 5]) > 0)
    assert cp_grid[i, 0] < 0


@pytest.mark.parametrize("name", ["sentinel", "electric"])
def test_full_power_is_absorbed_at_the_governor_rpm_over_the_climb_speeds(name):
    """What makes it a constant-speed propeller: from 1.15 V_stall to the fixed-pitch design's
    V_max, some blade angle of the range absorbs the rated power at the governor rpm."""
    spec = constant_speed(name)
    model = pm.build_propulsion(spec).model
    prop = model.propeller
    p_max = spec.propulsion.max_power_w
    for v in np.linspace(0.55 * prop.design_speed_mps, prop.max_level_speed_mps, 8):
        beta = prop.governed_blade_angle_deg(float(v), 1.225, p_max)
        assert beta is not None, f"{v:.1f} m/s"
        n = prop.governor_rpm / 60
        cp = float(prop.coefficients_at_pitch(v / (n * prop.diameter_m), beta)[1])
        assert cp * 1.225 * n**3 * prop.diameter_m**5 == pytest.approx(p_max, rel=1e-7)
    assert prop.governor_rpm == pytest.approx(pm.propeller.design_propeller(load_spec(
        ROOT / "aircraft" / f"{name}.yaml")).rated_rpm, rel=1e-12)


def test_the_governor_scale_makes_the_loop_converge_at_the_trim_step():
    """b / a = GOVERNOR_RATIO at the stiffest condition: recomputed here from the tables with the
    written scale, the explicit Euler loop of FGPropulsion::GetSteadyState (0.5 s) settles."""
    spec = constant_speed("sentinel")
    model = pm.build_propulsion(spec).model
    prop = model.propeller
    assert prop.governor_scale_per_deg > 1.0  # one degree per rpm-second would be far too stiff
    rho, d, i = 1.225, prop.diameter_m, prop.ixx_kgm2
    v = 0.6 * prop.design_speed_mps
    p_e = spec.propulsion.max_power_w
    beta = prop.governed_blade_angle_deg(v, rho, p_e)

    def q_prop(rpm: float, b: float) -> float:
        n = rpm / 60
        return float(prop.coefficients_at_pitch(v / (n * d), b)[1]) * rho * n**3 * d**5 / (2 * math.pi * n)

    # march FGPropeller's two updates at 0.5 s from a 5 % rpm error (engine power constant over
    # this small range: the piston's own slope only adds damping)
    rpm, table_pitch = 1.05 * prop.governor_rpm, beta * prop.governor_scale_per_deg
    for _ in range(600):
        table_pitch -= (prop.governor_rpm - rpm) * 0.5
        b = table_pitch / prop.governor_scale_per_deg
        q_e = p_e / (2 * math.pi * rpm / 60)
        rpm += (q_e - q_prop(rpm, b)) / i / (2 * math.pi) * 0.5 * 60
    assert rpm == pytest.approx(prop.governor_rpm, rel=1e-6)
    assert GOVERNOR_RATIO < 2.0  # b dt < a at dt 0.5 s


def test_the_file_is_fgpropellers_constant_speed_mode():
    spec = constant_speed("sentinel")
    prop = pm.build_propulsion(spec).model.propeller
    root = ET.fromstring(propeller_xml("sentinel", prop))
    # FGPropeller: <maxrpm> sets constant-speed mode; the governor asks for minrpm + (maxrpm -
    # minrpm) x advance: the rated rpm at advance 1, the cruise rpm at advance 0
    assert float(root.findtext("maxrpm")) == pytest.approx(prop.governor_rpm)
    assert float(root.findtext("minrpm")) == pytest.approx(prop.cruise_governor_rpm)
    assert root.findtext("constspeed").strip() == "1"
    lo, hi = float(root.findtext("minpitch")), float(root.findtext("maxpitch"))
    assert lo == pytest.approx(prop.blade_angles_deg[0] * prop.governor_scale_per_deg, rel=1e-9)
    assert hi == pytest.approx(prop.blade_angles_deg[-1] * prop.governor_scale_per_deg, rel=1e-9)
    for table in root.findall("table"):
        lines = table.findtext("tableData").strip().splitlines()
        cols = [float(x) for x in lines[0].split()]
        assert cols[0] == pytest.approx(lo, rel=1e-6) and cols[-1] == pytest.approx(hi, rel=1e-6)
        assert len(lines) - 1 == len(prop.advance_ratio_grid)
        assert all(len(line.split()) == len(cols) + 1 for line in lines[1:])


def test_the_cruise_rpm_defaults_to_the_design_point_rpm_and_the_spec_may_set_it():
    """Without ``cruise_rpm`` the lever goes back to the design-point rpm (where the fixed-pitch
    design's blade angle gives the spec's eta in level flight), below the rated rpm; the spec's
    figure is engine rpm (over the gear ratio for the propeller)."""
    prop = pm.build_propulsion(constant_speed("sentinel")).model.propeller
    assert prop.cruise_governor_rpm == pytest.approx(prop.design_rpm)
    assert prop.cruise_governor_rpm < 0.7 * prop.governor_rpm
    raw = yaml.safe_load((ROOT / "aircraft" / "sentinel.yaml").read_text())
    raw["propulsion"]["propeller"].update(kind="constant_speed", cruise_rpm=3000)
    spec = parse_spec(raw, "s.yaml")
    assert spec.propulsion.propeller.cruise_rpm == 3000
    governed = pm.build_propulsion(spec).model.propeller.cruise_governor_rpm
    assert governed == pytest.approx(3000 / spec.propulsion.gear_ratio)


def test_a_cruise_rpm_needs_a_constant_speed_propeller_below_the_rated_rpm():
    from uavflight.errors import GenerationError

    raw = yaml.safe_load((ROOT / "aircraft" / "sentinel.yaml").read_text())
    raw["propulsion"]["propeller"]["cruise_rpm"] = 3000
    with pytest.raises(SpecError) as info:
        parse_spec(raw, "s.yaml")
    assert info.value.problems == ["propulsion.propeller.cruise_rpm: only with kind: constant_speed (a governed "
                                   "propeller's cruise rpm), got kind 'fixed_pitch'"]
    raw["propulsion"]["propeller"]["kind"] = "constant_speed"
    raw["propulsion"]["propeller"]["cruise_rpm"] = 100
    with pytest.raises(SpecError) as info:
        parse_spec(raw, "s.yaml")
    assert info.value.problems == ["propulsion.propeller.cruise_rpm: must be between 300 and 30000 rpm, "
                                   "got 100"]
    raw["propulsion"]["propeller"]["cruise_rpm"] = 29000
    with pytest.raises(GenerationError, match="cruise_rpm 29000 is above the rated"):
        pm.build_propulsion(parse_spec(raw, "s.yaml"))


def test_the_lever_is_set_for_a_constant_speed_propeller_only():
    from uavflight.propulsion.propeller import propeller_lever

    cs = constant_speed("sentinel")
    assert propeller_lever(cs) == (("fcs/advance-cmd-norm", 1.0),)
    assert propeller_lever(cs, cruise=True) == (("fcs/advance-cmd-norm", 0.0),)
    assert propeller_lever(load_spec(ROOT / "aircraft" / "sentinel.yaml"), cruise=True) == ()
