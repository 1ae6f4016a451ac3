"""The typed figure sets: their JSON is today's dict (None fields left out), and ``value`` finds a
figure a user names in text, a flight-test segment's part included. No JSBSim."""

import json
import math
from dataclasses import FrozenInstanceError, fields, is_dataclass

import pytest

from uavflight.propulsion.tanks import FuelFigures
from uavflight.results import (
    ClimbFigures,
    CruiseFigures,
    FlightResult,
    GlideFigures,
    SegmentFigures,
    StallFigures,
    TimeHistory,
)

CLIMB = ClimbFigures(time_to_climb_s=240.0, from_altitude_m=0.0, to_altitude_m=1000.0, tas_mps=30.0,
                     fuel_used_kg=0.5)
#: a piston cruise: no electric field, no loiter field, a held C_L
CRUISE = CruiseFigures(range_m=1.2e6, ground_distance_m=1.19e6, endurance_s=36000.0, propeller_efficiency=0.76,
                       mean_shaft_power_w=600.0, shaft_energy_j=2.16e7, weight_start_n=130.0, weight_end_n=100.0,
                       altitude_mean_m=1000.0, altitude_max_dev_m=0.5, tas_start_mps=40.0, tas_end_mps=36.0,
                       tas_mean_mps=38.0, density_kgm3=1.1117, cl_mean=0.6, advance_ratio_mean=0.55,
                       energy=FuelFigures(fuel_used_kg=3.0, sfc_per_m=1.2e-6), lift_to_drag=12.5, cl_cmd=0.6)
GLIDE = GlideFigures(glide_ratio=12.4, sink_rate_mps=2.8, tas_mps=35.0, altitude_mean_m=1300.0, density_kgm3=1.0,
                     lift_n=200.0, drag_n=16.0, thrust_n=-0.5, weight_n=200.0)
STALL = StallFigures(cl_max=1.45, alpha_at_cl_max_rad=0.26, stall_speed_mps=20.0, tas_at_cl_max_mps=20.5,
                     weight_n=130.0, density_kgm3=1.1, load_factor_at_cl_max=0.96, minimum_tas_mps=19.8,
                     minimum_eas_mps=18.9, density_at_minimum_kgm3=1.1, deceleration_mps2=0.4,
                     peak_deceleration_mps2=0.5)


def _segment(**part) -> SegmentFigures:
    return SegmentFigures(duration_s=100.0, altitude_start_m=1000.0, altitude_end_m=1001.0, tas_start_mps=40.0,
                          tas_end_mps=36.0, ground_distance_m=1.19e6, fuel_used_kg=3.0, **part)


def _flat_names(figures) -> list[str]:
    """Every set field's name in order, a propulsion group's own fields in its place."""
    out = []
    for f in fields(figures):
        v = getattr(figures, f.name)
        if v is None:
            continue
        out += [g.name for g in fields(v) if getattr(v, g.name) is not None] if is_dataclass(v) else [f.name]
    return out


@pytest.mark.parametrize("figures", [CLIMB, CRUISE, GLIDE, STALL], ids=lambda f: type(f).__name__)
def test_to_json_is_every_set_field_in_order_and_round_trips(figures):
    doc = figures.to_json()
    assert list(doc) == _flat_names(figures)
    back = json.loads(json.dumps(doc))
    if isinstance(figures, CruiseFigures):  # the propulsion's group stands flat among the figures
        group = {f.name for f in fields(FuelFigures)}
        back = {**{k: v for k, v in back.items() if k not in group},
                "energy": FuelFigures(**{k: v for k, v in back.items() if k in group})}
    assert type(figures)(**back) == figures


def test_fields_that_do_not_apply_are_left_out():
    doc = CRUISE.to_json()
    # the electric kind's and the loiter's figures are None on a piston cruise
    assert not {"energy_used_j", "battery_energy_j", "mean_drag_power_w", "cl_book_endurance"} & doc.keys()
    assert doc["cl_cmd"] == 0.6 and doc["fuel_used_kg"] == 3.0
    # the piston's energy part sits where cruise_figures put it, after the common figures
    assert list(doc)[-4:] == ["fuel_used_kg", "sfc_per_m", "lift_to_drag", "cl_cmd"]
    assert "energy_used_j" not in CLIMB.to_json()


def test_segment_json_is_its_own_figures_then_its_parts():
    doc = _segment(cruise=CRUISE).to_json()
    assert list(doc)[:7] == ["duration_s", "altitude_start_m", "altitude_end_m", "tas_start_mps", "tas_end_mps",
                             "ground_distance_m", "fuel_used_kg"]
    assert {k: doc[k] for k in CRUISE.to_json()} == CRUISE.to_json()  # the part's value where both have one
    assert "cruise" not in doc and "climb" not in doc
    assert _segment().to_json() == {"duration_s": 100.0, "altitude_start_m": 1000.0, "altitude_end_m": 1001.0,
                                    "tas_start_mps": 40.0, "tas_end_mps": 36.0, "ground_distance_m": 1.19e6,
                                    "fuel_used_kg": 3.0}


def test_value_finds_own_and_nested_figures_and_none_for_unknown_names():
    seg = _segment(stall=STALL)
    assert seg.value("duration_s") == 100.0
    assert seg.value("peak_deceleration_mps2") == 0.5  # the stall part's
    assert seg.value("no_such_figure") is None
    assert seg.value("stall") is None  # a part is not a figure
    assert seg.value("energy_used_j") is None  # a piston's segment: not measured
    assert _segment().value("cl_max") is None
    assert CRUISE.value("range_m") == 1.2e6 and CRUISE.value("cl_book_endurance") is None


def test_figures_are_frozen_and_flight_result_reads_a_part_as_its_type():
    with pytest.raises(FrozenInstanceError):
        CRUISE.range_m = 0.0  # type: ignore[misc]
    seg = FlightResult("glide", "ok", "", TimeHistory({}), _segment(glide=GLIDE))
    assert seg.figures_of(GlideFigures) is GLIDE and seg.figures_of(StallFigures) is None
    assert FlightResult("cruise", "ok", "", TimeHistory({}), CRUISE).cruise_figures is CRUISE
    none = FlightResult("stall", "trim_failed", "", TimeHistory({}), None)
    assert none.figures_of(StallFigures) is None and none.figures_json() == {}
    assert math.isinf(GlideFigures(**{**GLIDE.to_json(), "glide_ratio": math.inf}).glide_ratio)
