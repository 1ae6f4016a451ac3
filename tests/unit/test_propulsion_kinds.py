"""The propulsion kinds as the other stages see them: the registry, the protocol every kind
implements, and the stages asking the kind instead of branching on the type."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from bundled_aircraft import AIRCRAFT, spec_of
from uavflight import compare
from uavflight import propulsion as pm
from uavflight.aero import build_aero_model
from uavflight.errors import SpecError
from uavflight.figures import cruise_figures
from uavflight.geometry import build_geometry
from uavflight.model import Aircraft
from uavflight.predict import book_aircraft_from_spec
from uavflight.propulsion.protocol import PropulsionKind
from uavflight.results import FlightResult, TimeHistory


def aircraft_of(name: str) -> Aircraft:
    """The aircraft's models without its files (nothing here flies)."""
    spec = spec_of(name)
    aero = build_aero_model(spec)
    return Aircraft(spec, Path("/nonexistent"), aero, build_geometry(spec, aero.cg_fraction_mac))


def test_the_registry_holds_each_kind_under_its_name():
    assert list(pm.KINDS) == ["piston", "electric", "turbojet", "turbofan"]
    assert all(k.kind == name for name, k in pm.KINDS.items())
    assert pm.KINDS["piston"] is pm.PISTON and pm.KINDS["electric"] is pm.ELECTRIC
    assert pm.KINDS["turbojet"] is pm.TURBOJET


@pytest.mark.parametrize("kind", list(pm.KINDS.values()), ids=list(pm.KINDS))
def test_every_kind_implements_the_whole_protocol(kind):
    members = {n for n in dir(PropulsionKind) if not n.startswith("_")} | set(PropulsionKind.__annotations__)
    missing = sorted(n for n in members if not hasattr(kind, n))
    assert not missing, f"{kind.kind} lacks {missing}"
    assert kind.xml_writer.startswith("uavflight.jsbsim_xml.")


@pytest.mark.parametrize("name", AIRCRAFT)
def test_a_spec_section_belongs_to_its_kind(name):
    spec = spec_of(name)
    kind = pm.kind_of(spec)
    assert spec.propulsion.type == kind.kind
    assert type(pm.build_propulsion(spec)).type == kind.kind
    assert aircraft_of(name).propulsion_kind is kind
    assert book_aircraft_from_spec(spec).propulsion == kind.book_propulsion(spec)


def test_an_unknown_kind_is_a_clear_error():
    @dataclasses.dataclass(frozen=True)
    class Ramjet:
        type: str = "ramjet"

    spec = dataclasses.replace(spec_of("sentinel"), propulsion=Ramjet())
    with pytest.raises(SpecError, match=r"propulsion.type: no propulsion kind 'ramjet' \(the kinds are "
                                        r"piston, electric, turbojet, turbofan\)"):
        pm.kind_of(spec)


def _cruise_history(spec, m: int = 60) -> TimeHistory:
    rng = np.random.default_rng(5)
    w = np.linspace(spec.mass.gross_kg, spec.mass.zero_fuel_kg + 0.4 * spec.mass.fuel_kg, m) * 9.80665
    return TimeHistory({
        "time_s": np.linspace(30.0, 6000.0, m), "tas_mps": 25 + rng.normal(0, 0.2, m),
        "gamma_rad": rng.normal(0, 0.005, m), "thrust_n": 40 + rng.normal(0, 1, m),
        "shaft_power_w": 1300 + rng.normal(0, 10, m), "weight_n": w, "lift_n": w * (1 + rng.normal(0, 0.005, m)),
        "drag_n": 40 + rng.normal(0, 1, m), "distance_m": np.cumsum(np.full(m, 2500.0)),
        "altitude_m": 1000 + rng.normal(0, 0.5, m), "density_kgm3": np.full(m, 1.11),
        "qbar_pa": np.full(m, 350.0), "advance_ratio": np.full(m, 0.6),
        "fuel_kg": np.linspace(spec.mass.fuel_kg, 0.4 * spec.mass.fuel_kg, m),
        "battery_energy_used_j": np.linspace(0.0, 6e5, m), "battery_power_w": 1500 + rng.normal(0, 10, m)})


@pytest.mark.parametrize("name", ["sentinel", "electric"])
def test_cruise_figures_take_their_energy_part_from_the_kind(name):
    ac = aircraft_of(name)
    h = _cruise_history(ac.spec)
    f = cruise_figures(ac, h)
    t = h["time_s"] - h["time_s"][0]
    own = ac.propulsion_kind.cruise_energy_figures(h, t, f.shaft_energy_j,
                                                   h["lift_n"] / np.maximum(h["drag_n"], 1e-9))
    doc = f.to_json()
    assert {k: doc[k] for k in own} == own
    assert list(doc)[-len(own):] == list(own)  # after the common figures, as before


@pytest.mark.parametrize(("name", "rows"), [("sentinel", ["range", "fuel burned", "endurance"]),
                                            ("electric", ["endurance", "range", "battery energy used"])])
def test_the_cruise_comparison_rows_are_the_kinds(name, rows):
    ac = aircraft_of(name)
    book_ac = book_aircraft_from_spec(ac.spec)
    h = _cruise_history(ac.spec)
    f = cruise_figures(ac, h)
    out = compare.compare_cruise(ac, book_ac, FlightResult("cruise", "ok", "", h, f), "cruise")
    assert [c.quantity for c in out] == rows
    assert all(c.condition.startswith("cruise, ") for c in out)


def test_the_spec_reads_a_section_for_every_kind_and_no_other():
    """The section rules (spec stage) and the kinds (models stage) are registered by the same names,
    in the same order, and a kind's section is the class its rules read a spec into."""
    from uavflight.spec import SECTIONS

    assert list(SECTIONS) == list(pm.KINDS)
    for name in AIRCRAFT:
        spec = spec_of(name)
        assert type(spec.propulsion) is pm.kind_of(spec).section


def test_the_kinds_speak_jsbsims_engine_names_as_properties_spells_them():
    """The kinds come before the JSBSim boundary, so they spell the generic engine names and the
    recorded-channel record themselves; these must stay what uavflight.properties says."""
    import dataclasses as dc

    from uavflight import properties
    from uavflight.propulsion import protocol

    # JSBSim 1.3's names (FGFCS, FGPropulsion), spelled out: a typo in either module fails here
    expected = {"THROTTLE_CMD": "fcs/throttle-cmd-norm", "MIXTURE_CMD": "fcs/mixture-cmd-norm",
                "ADVANCE_CMD": "fcs/advance-cmd-norm",
                "MAGNETO_CMD": "propulsion/magneto_cmd", "SET_RUNNING": "propulsion/set-running",
                "TOTAL_FUEL_LBS": "propulsion/total-fuel-lbs",
                "TANK_CONTENTS_LBS": "propulsion/tank[{}]/contents-lbs"}
    for name, prop in expected.items():
        assert getattr(protocol, name) == prop, name
        assert getattr(properties, name) == prop, name
    # a kind's recorded channel is read by the recorder as a Channel: the same fields, in order
    assert [f.name for f in dc.fields(protocol.RecordedChannel)] == [f.name for f in dc.fields(properties.Channel)]
