"""The bundled aircraft (``aircraft/*.yaml``) as the tests read them: their names and specs."""

from __future__ import annotations

from pathlib import Path

from uavflight.spec import AircraftSpec, load_spec

AIRCRAFT_DIR = Path(__file__).resolve().parents[1] / "aircraft"
#: every bundled aircraft by name (its file's stem), sorted
AIRCRAFT = sorted(p.stem for p in AIRCRAFT_DIR.glob("*.yaml"))


def spec_of(name: str) -> AircraftSpec:
    """The bundled aircraft ``name``'s spec, ``aircraft/<name>.yaml`` loaded as any spec is."""
    return load_spec(AIRCRAFT_DIR / f"{name}.yaml")
