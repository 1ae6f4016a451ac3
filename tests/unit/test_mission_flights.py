"""A main-job flight carries its comparison rows and its report segments beside how it flies, so
adding a flight is one entry in :func:`uavflight.mission.flights_for`."""

import dataclasses
from pathlib import Path

import pytest

from uavflight import mission
from uavflight.mission import MissionPlan, comparisons_of, flights_for
from uavflight.model import Aircraft
from uavflight.predict import book_aircraft_from_spec, predict
from uavflight.results import FlightResult, GlideSearch, TimeHistory
from uavflight.spec import load_spec

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module", params=["electric", "target-jet"])
def aircraft(request, tmp_path_factory) -> Aircraft:
    tmp = tmp_path_factory.mktemp(f"flights-{request.param}")
    return Aircraft.generate(load_spec(ROOT / "aircraft" / f"{request.param}.yaml"), tmp / "aircraft")


def _result(name: str) -> FlightResult:
    return FlightResult(name, "ok", name, TimeHistory({}), None)


@pytest.mark.parametrize("plan", [MissionPlan(), MissionPlan(climb_altitudes_m=(0.0, 1000.0, 2000.0, 3000.0))])
def test_every_flight_but_the_trims_gives_comparison_rows(aircraft, plan):
    flights = flights_for(aircraft, plan)
    # the trims have a table of their own in the report; every other flight is set beside the book
    assert [n for n, f in flights.items() if f.rows is mission._no_rows] == ["trims"]
    n_curves = len(plan.climb_altitudes_m or (0, 1, 2))
    assert sum(n.startswith("climb curve ") for n in flights) == n_curves


def test_the_report_segments_come_from_the_flights(aircraft):
    flights = flights_for(aircraft, MissionPlan())
    one_glide = _result("glide")
    results = {n: (GlideSearch("ok", "", 1500.0, (one_glide,), 20.0, 25.0), one_glide) if n == "glides"
               else _result(n) for n in flights}
    segments = {seg: r for n, f in flights.items() for seg, r in f.segments(results[n]).items()}
    jet = aircraft.propulsion.thruster.flies_cruise_climb
    assert list(segments) == ["climb", "cruise", "loiter", *(["cruise_climb"] if jet else []), "glide", "stall"]
    assert segments["glide"] is one_glide  # the glide flown nearest the book's best-glide speed


def test_comparisons_are_each_flights_rows_in_the_jobs_order(aircraft, monkeypatch):
    real = flights_for(aircraft, MissionPlan())

    def tagged(ac, plan):  # each flight's rows say which flight and which result gave them
        return {n: dataclasses.replace(f, rows=lambda ac, book_ac, pred, r, flown, n=n: [(n, r)])
                for n, f in real.items()}

    monkeypatch.setattr(mission, "flights_for", tagged)
    prediction = predict(book_aircraft_from_spec(aircraft.spec), 0.0)
    flown = {n: f"result of {n}" for n in ["climb", "stall", "climb curve 0"]}  # in any order
    assert comparisons_of(aircraft, prediction, flown) == [
        ("climb curve 0", "result of climb curve 0"), ("climb", "result of climb"), ("stall", "result of stall")]
    with pytest.raises(KeyError, match="no flight 'landing'"):
        comparisons_of(aircraft, prediction, {"landing": None})
