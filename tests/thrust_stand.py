"""A thrust stand for the propulsion tests: a kind's generated propulsion files on a point mass
with no aerodynamics, written as a JSBSim aircraft."""

from __future__ import annotations

from pathlib import Path
from typing import Any


def write_stand(spec: Any, root: Path, px: Any = None) -> None:
    """``root/<spec.name>/``: ``px`` (a propulsion writer's output; default the spec's kind's,
    :func:`uavflight.jsbsim_xml.propulsion.propulsion_xml`, at the origin) on a point mass of the
    spec's empty mass."""
    if px is None:
        from uavflight.jsbsim_xml.propulsion import propulsion_xml
        from uavflight.propulsion import build_propulsion

        px = propulsion_xml(spec, build_propulsion(spec), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    d = root / spec.name
    for rel, text in px.files.items():
        (d / rel).parent.mkdir(parents=True, exist_ok=True)
        (d / rel).write_text(text)
    systems = "\n".join(f'  <system file="{f}"/>' for f in px.system_files)
    (d / f"{spec.name}.xml").write_text(f"""<?xml version="1.0"?>
<fdm_config name="{spec.name}" version="2.0" release="ALPHA">
  <fileheader><author>uavflight tests</author><description>thrust stand</description></fileheader>
  <metrics>
    <wingarea unit="M2">1</wingarea><wingspan unit="M">1</wingspan><chord unit="M">1</chord>
    <htailarea unit="M2">0</htailarea><htailarm unit="M">0</htailarm>
    <vtailarea unit="M2">0</vtailarea><vtailarm unit="M">0</vtailarm>
    <location name="AERORP" unit="M"><x>0</x><y>0</y><z>0</z></location>
  </metrics>
  <mass_balance>
    <ixx unit="KG*M2">1000</ixx><iyy unit="KG*M2">1000</iyy><izz unit="KG*M2">1000</izz>
    <emptywt unit="KG">{spec.mass.empty_kg}</emptywt>
    <location name="CG" unit="M"><x>0</x><y>0</y><z>0</z></location>
  </mass_balance>
{px.propulsion_element}
{systems}
  <ground_reactions/>
  <aerodynamics>
    <axis name="DRAG"><function name="aero/force/stand"><value>0</value></function></axis>
  </aerodynamics>
</fdm_config>
""")


def held_stand(root: Path, spec: Any, airspeed_mps: float, altitude_m: float = 0.0, throttle: float = 0.5,
               dt: float = 1.0 / 120.0, settle_s: float = 0.0) -> Any:
    """The stand written by :func:`write_stand` loaded in JSBSim, held down at ``altitude_m`` in
    a headwind of ``airspeed_mps`` (so the propulsion sees that airspeed while the mass stays
    put), the ground 1,000 ft below, and the kind's start sets applied after ``run_ic`` (which
    re-initialises the engines) at ``throttle``, then run ``settle_s`` (a turbine's spools settle)."""
    import jsbsim

    from uavflight import propulsion as pm
    from uavflight.units import FOOT

    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.set_dt(dt)  # before load: FCS components take the step when built
    for setter in (fdm.set_aircraft_path, fdm.set_engine_path, fdm.set_systems_path):
        setter(str(root))
    assert fdm.load_model(spec.name)
    fdm["ic/h-sl-ft"] = altitude_m / FOOT
    fdm["ic/terrain-elevation-ft"] = altitude_m / FOOT - 1000.0
    fdm["ic/vt-fps"] = 0.0
    fdm["forces/hold-down"] = 1
    assert fdm.run_ic()
    fdm["atmosphere/wind-north-fps"] = -airspeed_mps / FOOT
    for prop, value in pm.build_propulsion(spec).plant.start(throttle):
        fdm[prop] = value
    for _ in range(round(settle_s / dt)):
        fdm.run()
    return fdm
