"""The piston kind without JSBSim: FGPiston's steady state and lapse, the fuel at the spec's c, and
the flying hooks in JSBSim's units as the flight sets them."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from bundled_aircraft import AIRCRAFT, spec_of
from uavflight import book
from uavflight import propulsion as pm
from uavflight.atmosphere import RHO0, isa
from uavflight.companions import companion_of
from uavflight.propulsion.piston import _piston_terms
from uavflight.results import TimeHistory
from uavflight.units import G0, KILOGRAM_PER_KILOWATT_HOUR, POUND_MASS, sfc_per_m_from_kg_per_kwh

#: The sentinel's propulsion, designed once: its parts are what the flight asks.
SENTINEL = pm.build_propulsion(spec_of("sentinel"))
ENGINE, TANKS = SENTINEL.plant, SENTINEL.store


@pytest.mark.parametrize("name", [n for n in AIRCRAFT if spec_of(n).propulsion.type == "piston"])
def test_piston_rated_power_and_gagg_ferrar_lapse(name):
    spec = spec_of(name)
    built = pm.build_propulsion(spec)
    e = built.model.piston
    assert pm.piston.piston_power_w(e, 0.0, e.rated_rpm) == pytest.approx(spec.propulsion.max_power_w, rel=1e-9)
    for h in (1000.0, 3000.0, 6000.0):
        sigma = float(isa(h).density_kgm3) / RHO0
        gagg = spec.propulsion.max_power_w * (1.132 * sigma - 0.132)
        assert pm.shaft_power_available_w(built, h) == pytest.approx(gagg, rel=0.01)
    # part throttle gives less, and power falls with rpm below rated
    assert pm.piston.piston_power_w(e, 0.0, e.rated_rpm, 0.5) < 0.8 * spec.propulsion.max_power_w
    assert pm.piston.piston_power_w(e, 0.0, 0.8 * e.rated_rpm) < spec.propulsion.max_power_w


def test_brake_sfc_is_the_spec_c():
    spec = spec_of("sentinel")
    assert pm.piston.brake_sfc_kg_per_kwh(spec) == spec.propulsion.sfc_kg_per_kwh
    # c kg/kWh at 10 kW is 10 c kg/h
    c = spec.propulsion.sfc_kg_per_kwh
    assert pm.piston.fuel_flow_kgps(spec, 10e3) == pytest.approx(10.0 * c / 3600.0, rel=1e-12)
    assert pm.piston.fuel_flow_kgps(spec, -500.0) == 0.0
    with pytest.raises(ValueError):
        pm.piston.brake_sfc_kg_per_kwh(spec_of("electric"))


def test_friction_power_is_fmep_times_swept_volume_per_two_revolutions():
    """A four-stroke's friction power is FMEP V_d N/120 [W], FMEP = static + dynamic x 2 S N/60
    (hand formula in SI; FGPiston writes the same with its own hp constant)."""
    e = pm.build_propulsion(spec_of("c172")).model.piston
    for rpm in (0.0, 1000.0, e.rated_rpm):
        piston_speed = 2 * e.stroke_m * rpm / 60
        fmep = e.static_fmep_pa + e.dynamic_fmep_pa_per_mps * piston_speed
        # 1e-6: FGPiston's hp constant takes 745.7 W/hp, the exact horsepower is 745.69987 (1.7e-7)
        assert pm.piston.friction_power_w(e, rpm) == pytest.approx(fmep * e.displacement_m3 * rpm / 120,
                                                                   rel=1e-6, abs=1e-9)
    # the running engine's steady state carries the same friction
    _, _, friction = _piston_terms(e, 0.0, e.rated_rpm, 1.0)
    assert -float(friction) == pytest.approx(pm.piston.friction_power_w(e, e.rated_rpm), rel=1e-12)


# ------------------------------------------------------------------------- the flying hooks
# The values are those maneuvers.py and flighttest/ set today (_start_propulsion, _set_ignition,
# _restart_engine, _energy_out, _reserve_reached, segment_figures, _endurance_estimate_s).


def test_start_sets_throttle_mixture_ignition_and_runs_the_engine():
    assert ENGINE.start(0.37) == (
        ("fcs/throttle-cmd-norm", 0.37), ("fcs/mixture-cmd-norm", 1.0), ("propulsion/magneto_cmd", 3.0),
        ("systems/engine/ignition-on", 1.0), ("propulsion/engine/friction-hp", 0.0),
        ("propulsion/set-running", -1.0))


def test_restart_and_stop_switch_the_ignition():
    assert ENGINE.restart() == (("propulsion/magneto_cmd", 3.0), ("systems/engine/ignition-on", 1.0),
                                ("propulsion/engine/friction-hp", 0.0), ("propulsion/set-running", -1.0))
    assert ENGINE.stop() == (("propulsion/magneto_cmd", 0.0), ("systems/engine/ignition-on", 0.0))
    assert ENGINE.stop() == pm.piston.ignition(False)


def test_no_counters_no_spin_up():
    assert TANKS.hold_counters(True) == TANKS.hold_counters(False) == ()
    assert TANKS.reset_counters_prop is None and TANKS.counter_prop is None
    assert ENGINE.spinup_s == 0.0 and ENGINE.starts_running
    assert [(c.name, c.prop, c.to_si) for c in SENTINEL.channels] == [("fuel_flow_kgps", "systems/fuel/flow-kgps", 1.0)]


@pytest.mark.parametrize("fraction", [0.0, 0.2, 0.35])
def test_end_conditions_on_the_tank_in_pounds(fraction):
    spec = spec_of("sentinel")
    assert TANKS.energy_out() == ("propulsion/total-fuel-lbs", "le", 0.0)
    assert TANKS.reserve_reached(fraction) == ("propulsion/total-fuel-lbs", "le",
                                               spec.mass.fuel_kg * fraction / POUND_MASS)
    assert (TANKS.energy_word, TANKS.stored_energy_word, TANKS.energy_out_message) == (
        "fuel", "fuel", "the fuel ran out")


def _history(m: int = 40) -> TimeHistory:
    rng = np.random.default_rng(7)
    w = np.linspace(1470.0, 1300.0, m) * (1 + rng.normal(0, 1e-4, m))
    return TimeHistory({"time_s": np.linspace(10.0, 4000.0, m), "fuel_kg": np.linspace(25.0, 8.0, m),
                        "weight_n": w, "lift_n": w, "drag_n": 90 + rng.normal(0, 2, m),
                        "tas_mps": 30 + rng.normal(0, 0.2, m)})


def test_energy_figures_are_the_fuel_burnt():
    h = _history()
    assert TANKS.energy_figures(h) == {"fuel_used_kg": float(h["fuel_kg"][0] - h["fuel_kg"][-1])}


def test_cruise_energy_figures_are_c_and_the_ln_w_weighted_lift_to_drag():
    h = _history()
    t = h["time_s"] - h["time_s"][0]
    shaft = 5.4e7
    ld = h["lift_n"] / np.maximum(h["drag_n"], 1e-9)
    f, weighted = SENTINEL.cruise_energy_figures(h, t, shaft, ld)
    fuel = float(h["fuel_kg"][0] - h["fuel_kg"][-1])
    d_ln_w = -np.diff(np.log(h["weight_n"]))
    assert (f.fuel_used_kg, f.tsfc_per_s) == (fuel, None)
    assert f.sfc_per_m == fuel * G0 / shaft  # eq. 4.7 integrated
    assert weighted == float(np.sum(0.5 * (ld[1:] + ld[:-1]) * d_ln_w) / np.sum(d_ln_w))
    # no weight change (a level history with no fuel burnt): the plain mean, and no c
    flat = TimeHistory({**h.channels, "weight_n": np.full(len(h), 1400.0)})
    f, weighted = SENTINEL.cruise_energy_figures(flat, t, 0.0, ld)
    assert weighted == float(np.mean(ld)) and math.isnan(f.sfc_per_m)


def test_endurance_estimate_is_fuel_over_c_times_power():
    spec = spec_of("sentinel")
    drag, v = 150.0, 40.0  # P = D V / eta with the spec's eta
    power = drag * v / spec.propulsion.propeller.efficiency
    assert SENTINEL.endurance_estimate_drag_s(drag, v) == spec.mass.fuel_kg / (
        spec.propulsion.sfc_kg_per_kwh * KILOGRAM_PER_KILOWATT_HOUR * power)


def test_book_quantities_are_c_and_gagg_ferrar():
    spec = spec_of("sentinel")
    b = pm.PISTON.book(spec)
    assert b.sfc_per_m == sfc_per_m_from_kg_per_kwh(spec.propulsion.sfc_kg_per_kwh)
    assert b.power_lapse(0.7) == book.piston_power_lapse(0.7)
    assert b.lapse_source.startswith("power lapse: Gagg-Ferrar")


def test_book_lapse_by_the_spec_keeps_the_simulated_engine():
    """``propulsion.power_lapse: density_ratio`` changes the book's lapse only: the generated
    FGPiston keeps Gagg and Ferrar's (its displacement and friction are the same)."""
    spec = spec_of("sentinel")
    chosen = dataclasses.replace(spec, propulsion=dataclasses.replace(spec.propulsion, power_lapse="density_ratio"))
    b = pm.PISTON.book(chosen)
    assert b.power_lapse(0.7) == 0.7 and b.power_lapse(1.0) == 1.0
    assert b.lapse_source.startswith("power lapse: density ratio")
    assert pm.build_propulsion(chosen).model.piston == pm.build_propulsion(spec).model.piston
    assert ("book power lapse", "density ratio, P/P_SL = sigma (Anderson's CP-1, Introduction to Flight ch. 6)") \
        in companion_of("piston").spec_rows(chosen, str)
