"""The electric kind without JSBSim: the motor without lapse, the battery, and the flying hooks in
JSBSim's units as the flight sets them."""

from __future__ import annotations

import numpy as np
import pytest

from bundled_aircraft import AIRCRAFT_DIR, spec_of
from uavflight import propulsion as pm
from uavflight.propulsion.battery import BatteryFigures
from uavflight.results import TimeHistory

#: The bundled electric's propulsion, designed once: its parts are what the flight asks.
ELECTRIC = pm.build_propulsion(spec_of("electric"))
MOTOR, PACK = ELECTRIC.plant, ELECTRIC.store


def test_electric_has_no_lapse_and_a_battery():
    spec = spec_of("electric")
    m = ELECTRIC.model
    assert pm.shaft_power_available_w(ELECTRIC, 4000.0) == spec.propulsion.max_power_w
    b = spec.propulsion.battery
    assert m.battery.usable_energy_j == pytest.approx(b.energy_wh * b.usable_fraction * 3600.0)
    assert m.battery.capacity_ah == pytest.approx(b.energy_wh / b.voltage_v)


# ------------------------------------------------------------------------- the flying hooks
# The values are those maneuvers.py and flighttest/ set today (_start_propulsion,
# _hold_energy_counters, _reset_energy_counters, BATTERY_CHANNELS, _energy_out, _reserve_reached,
# the ENERGY_J restore around a mid-flight trim, segment_figures, _endurance_estimate_s).


def test_start_is_the_throttle_and_nothing_restarts_or_stops():
    assert MOTOR.start(0.5) == (("fcs/throttle-cmd-norm", 0.5),)
    assert MOTOR.restart() == MOTOR.stop() == ()
    assert MOTOR.spinup_s == 2.0 and not MOTOR.starts_running


def test_the_battery_counter_is_held_through_trim_reset_after_it_and_restored_mid_flight():
    assert PACK.hold_counters(True) == (("systems/battery/hold", 1.0),)
    assert PACK.hold_counters(False) == (("systems/battery/hold", 0.0),)
    assert PACK.reset_counters_prop == "systems/battery/reset"
    assert PACK.counter_prop == "systems/battery/energy-used-j"


def test_channels_are_the_battery_state():
    assert [(c.name, c.prop, c.to_si) for c in ELECTRIC.channels][:5] == [
        ("battery_energy_used_j", "systems/battery/energy-used-j", 1.0),
        ("battery_state_of_charge", "systems/battery/state-of-charge", 1.0),
        ("battery_power_w", "systems/battery/power-drawn-w", 1.0),
        ("battery_current_a", "systems/battery/current-a", 1.0),
        ("battery_voltage_v", "systems/battery/voltage-v", 1.0),
    ]
    # then a catalogue pack's charge, losses and limits (declared 0 by an ideal power system)
    names = [c.name for c in ELECTRIC.channels]
    assert {"battery_charge_used_ah", "battery_cutoff", "motor_current_a", "motor_limit",
            "battery_catalogue"} <= set(names[5:])


@pytest.mark.parametrize("fraction", [0.0, 0.2, 0.35])
def test_end_conditions_on_the_energy_used_in_joules(fraction):
    spec = spec_of("electric")
    usable = spec.propulsion.battery.usable_energy_j
    assert PACK.energy_out() == ("systems/battery/energy-used-j", "ge", usable)
    assert PACK.reserve_reached(fraction) == ("systems/battery/energy-used-j", "ge", usable * (1.0 - fraction))
    assert (PACK.energy_word, PACK.stored_energy_word, PACK.energy_out_message) == (
        "energy", "battery energy", "the usable battery energy ran out")


def _history(m: int = 40) -> TimeHistory:
    rng = np.random.default_rng(11)
    return TimeHistory({"time_s": np.linspace(5.0, 3000.0, m), "battery_energy_used_j": np.linspace(1e3, 4e5, m),
                        "battery_power_w": 140 + rng.normal(0, 3, m), "drag_n": 6 + rng.normal(0, 0.1, m),
                        "tas_mps": 17 + rng.normal(0, 0.1, m), "lift_n": np.full(m, 62.0)})


def test_energy_figures_are_the_battery_energy_drawn():
    h = _history()
    used = h["battery_energy_used_j"]
    assert PACK.energy_figures(h) == {"energy_used_j": float(used[-1] - used[0])}


def test_cruise_energy_figures_are_the_counted_and_integrated_energy_and_time_means():
    h = _history()
    t = h["time_s"] - h["time_s"][0]
    ld = h["lift_n"] / np.maximum(h["drag_n"], 1e-9)
    f, weighted = ELECTRIC.cruise_energy_figures(h, t, 3.5e5, ld)
    assert f == BatteryFigures(
        energy_used_j=float(h["battery_energy_used_j"][-1] - h["battery_energy_used_j"][0]),
        battery_energy_j=float(np.trapezoid(h["battery_power_w"], t)),
        mean_drag_power_w=float(np.trapezoid(h["drag_n"] * h["tas_mps"], t) / t[-1]),
    )
    assert weighted == float(np.trapezoid(ld, t) / t[-1])  # the weight is constant: a time mean


def test_endurance_estimate_is_usable_energy_times_motor_efficiency_over_power():
    spec = spec_of("electric")
    p = spec.propulsion
    drag, v = 5.0, 30.0  # 150 W of drag power, P = D V / eta with the spec's eta
    assert ELECTRIC.endurance_estimate_drag_s(drag, v) == pytest.approx(
        p.battery.usable_energy_j * p.motor_efficiency * p.propeller.efficiency / 150.0, rel=1e-12)


def test_book_quantities_are_the_battery_and_no_lapse():
    spec = spec_of("electric")
    b = pm.ELECTRIC.book(spec)
    assert (b.usable_energy_j, b.motor_efficiency) == (spec.propulsion.battery.usable_energy_j,
                                                       spec.propulsion.motor_efficiency)
    assert b.power_lapse(0.3) == 1.0 and b.lapse_source == "power lapse: none (electric)"


def test_payload_power_in_the_book_by_hand():
    """E = energy / (P_R / (eta_m eta) + P_payload): 100 Wh through eta_m 0.8 and eta 0.7 for
    P_R 50 W draws 89.2857 W at the pack; 20 W of avionics make it 109.2857 W, 3294.1 s; with
    none it is the book's energy eta_m eta / P_R, 4032 s."""
    from uavflight import book

    e = 100 * 3600.0
    assert book.endurance_electric(e, 0.8, 0.7, 50.0) == pytest.approx(e * 0.8 * 0.7 / 50.0, rel=1e-12)
    assert book.endurance_electric(e, 0.8, 0.7, 50.0, 20.0) == pytest.approx(e / (50.0 / 0.56 + 20.0), rel=1e-12)
    assert book.endurance_electric(e, 0.8, 0.7, 50.0, 20.0) == pytest.approx(3294.12, abs=0.01)
    assert book.range_electric(e, 0.8, 0.7, 50.0, 12.0, 20.0) == pytest.approx(12.0 * e / (50.0 / 0.56 + 20.0))


def test_payload_power_is_read_checked_and_reaches_the_book_and_the_files():
    import dataclasses

    import yaml

    from uavflight.errors import SpecError
    from uavflight.jsbsim_xml.electric import _catalogue_system_xml, _system_xml
    from uavflight.spec import parse_spec

    raw = yaml.safe_load((AIRCRAFT_DIR / "electric.yaml").read_text())
    assert parse_spec(raw, "e.yaml").propulsion.payload_power_w == 0.0
    raw["propulsion"]["payload_power_w"] = 25
    spec = parse_spec(raw, "e.yaml")
    assert spec.propulsion.payload_power_w == 25.0
    assert pm.ELECTRIC.book(spec).payload_power_w == 25.0
    built = pm.build_propulsion(spec)
    eta = spec.propulsion.propeller.efficiency
    assert built.endurance_estimate_drag_s(100.0 * eta, 1.0) == pytest.approx(
        spec.propulsion.battery.usable_energy_j / (100.0 / spec.propulsion.motor_efficiency + 25.0))
    assert "<value>25</value>" in _system_xml(built.model)
    raw["propulsion"]["payload_power_w"] = -1
    with pytest.raises(SpecError) as info:
        parse_spec(raw, "e.yaml")
    assert info.value.problems == ["propulsion.payload_power_w: must be between 0 and 100000 W, got -1"]
    cat = spec_of("electric-catalogue")
    cat = dataclasses.replace(cat, propulsion=dataclasses.replace(cat.propulsion, payload_power_w=30.0))
    model = pm.build_propulsion(cat).model
    assert 'name="systems/battery/payload-power-w"' in _catalogue_system_xml(model, model.catalogue)
