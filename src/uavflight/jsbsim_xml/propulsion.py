"""JSBSim propulsion files from :func:`uavflight.propulsion.build_propulsion`.

Writes the engine (FGPiston or FGElectric), the fixed-pitch propeller (C_T(J), C_P(J) tables) and
one power system per aircraft, ``Systems/<name>_power.xml``:

Throttle (both types)
    ``fcs/throttle-cmd-norm`` + ``ap/throttle-cmd-norm`` (declared here, value 0; the autopilot's
    delta), clipped to 0-1 -> ``systems/throttle/demand-norm`` -> x the energy-available flag ->
    ``fcs/throttle-pos-norm`` (engine 0). Electric only: x ``systems/throttle/soft-start-norm``,
    a constant-torque soft start below 20 % of rated propeller rpm, so a motor at rest spins up
    by itself (and trim can start it) without FGPropeller's power/0.01 torque impulse.
Piston: mixture and fuel
    ``fcs/mixture-pos-norm`` is automatic: it holds FGPiston's fuel/air ratio at 0.083 (AFR 12,
    best power, mixture efficiency 1) at every altitude, so ``fcs/mixture-cmd-norm`` has no
    effect. JSBSim's own fuel consumption is frozen (``propulsion/fuel_freeze`` is written 1 every
    frame) because FGPiston's ``<bsfc>`` is indicated, not brake; instead the tank is drained
    through ``propulsion/tank[0]/external-flow-rate-pps`` at c x max(P_brake, 0), c being the
    spec's ``sfc_kg_per_kwh``. JSBSim does not drain tanks while trimming (dt is 0). With the
    tank empty, throttle and mixture go to 0 and the engine stops.
Piston: a stopped engine
    FGPiston applies its friction MEP only while the engine runs. While it is stopped and cannot
    restart by itself (magnetos off, or the fuel out), the system writes the same friction
    (:func:`uavflight.propulsion.friction_power_w` at the current rpm) to
    ``propulsion/engine/friction-hp``, so a propeller windmilling a stopped engine turns it
    against its friction as well as its pumping, as a motored engine does.
Electric: battery
    ``systems/battery/power-drawn-w`` = shaft power / motor efficiency, integrated with
    ``simulation/dt`` (0 while JSBSim trims or initialises, so neither counts), into
    ``systems/battery/energy-used-j``; zeroed while ``simulation/sim-time-sec`` is 0 (after
    ``run_ic`` and ``reset_to_initial_conditions``) and by ``systems/battery/reset`` (one-shot);
    ``systems/battery/hold`` 1 stops the count. The throttle is cut when the usable energy is used.

Units are written in SI where JSBSim's reader converts exactly enough (``unit="M"``, ``"KG"``,
``"KG*M2"``, ``"WATTS"``); FGPiston's inputs it only reads in its own units are converted with
:mod:`uavflight.units`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..propulsion import (
    BEST_POWER_FUEL_AIR,
    GAGG_FERRAR_A,
    GAGG_FERRAR_B,
    JSBSIM_STEADY_STATE_DT_S,
    PEAK_PISTON_SPEED_FPS,
    PropulsionModel,
    build_propulsion,
    friction_power_w,
    piston_power_w,
)
from ..spec import AircraftSpec
from ..units import (
    HORSEPOWER,
    INCH,
    INCH_OF_MERCURY,
    KILOWATT_HOUR,
    POUND_MASS,
    POUND_PER_HORSEPOWER_HOUR,
    PSF,
    WATT_HOUR,
)

Vec3 = tuple[float, float, float]

# Properties the generated files expose (documented for the harness and the book side).
THROTTLE_DEMAND = "systems/throttle/demand-norm"
SOFT_START = "systems/throttle/soft-start-norm"
#: FGPiston's static friction, which the power system sets to the motoring friction while the
#: engine is stopped with its ignition off or its fuel out [HP].
STOPPED_FRICTION_HP = "propulsion/engine/friction-hp"
#: The power system's record of the ignition: JSBSim's propulsion/magneto_cmd can be written but
#: not read, so the harness writes both, through :func:`ignition` [-].
IGNITION_ON = "systems/engine/ignition-on"
SOFT_START_FRACTION = 0.2  # electric soft-start speed / rated propeller rpm [-]
AP_THROTTLE = "ap/throttle-cmd-norm"
FUEL_PROPERTIES = (
    "systems/fuel/brake-power-w", "systems/fuel/flow-kgps", "systems/fuel/flow-pps",
    "systems/fuel/available", "systems/fuel/sfc-kg_per_kwh", "systems/fuel/mixture-norm",
)
BATTERY_PROPERTIES = (
    "systems/battery/power-drawn-w", "systems/battery/energy-used-j", "systems/battery/energy-used-wh",
    "systems/battery/energy-remaining-j", "systems/battery/state-of-charge", "systems/battery/voltage-v",
    "systems/battery/current-a", "systems/battery/charge-used-ah", "systems/battery/available",
    "systems/battery/hold", "systems/battery/reset",
)


@dataclass(frozen=True)
class PropulsionXml:
    """The propulsion part of a generated aircraft."""

    propulsion_element: str  # full "<propulsion>...</propulsion>" text for the aircraft file
    files: dict[str, str]  # relative path under the aircraft dir -> file text
    system_files: list[str]  # names for <system file="..."/> in the aircraft file
    header_lines: list[str]  # "quantity = value  (formula/source)" for the header comment


def ignition(on: bool) -> tuple[tuple[str, float], ...]:
    """The properties, with their values, that switch a generated piston engine's ignition.

    JSBSim's magnetos (both, or off) and the power system's record of them; switching on also
    clears the stopped engine's friction at once, because a trim may run the engine's steady state
    before any system sees the ignition on. Starting the engine (``propulsion/set-running``) is
    the caller's.
    """
    if on:
        return (("propulsion/magneto_cmd", 3.0), (IGNITION_ON, 1.0), (STOPPED_FRICTION_HP, 0.0))
    return (("propulsion/magneto_cmd", 0.0), (IGNITION_ON, 0.0))


def _g(x: float) -> str:
    return f"{x:.10g}"


def _loc(tag: str, xyz: Vec3, indent: str) -> str:
    x, y, z = xyz
    return (f'{indent}<{tag} unit="M">\n{indent}  <x>{_g(x)}</x>\n{indent}  <y>{_g(y)}</y>\n'
            f'{indent}  <z>{_g(z)}</z>\n{indent}</{tag}>')


def _orient(indent: str) -> str:
    return (f'{indent}<orient unit="DEG">\n{indent}  <roll>0</roll>\n{indent}  <pitch>0</pitch>\n'
            f'{indent}  <yaw>0</yaw>\n{indent}</orient>')


def _table(name: str, j: tuple[float, ...], values: tuple[float, ...]) -> str:
    rows = "\n".join(f"        {a:8.4f}  {b: .6f}" for a, b in zip(j, values, strict=True))
    return (f'  <table name="{name}" type="internal">\n'
            f'    <tableData>\n{rows}\n    </tableData>\n  </table>')


def _propeller_xml(model: PropulsionModel) -> str:
    p = model.propeller
    return f"""<?xml version="1.0"?>
<!-- {model.name} fixed-pitch propeller, generated by uavflight from a blade-element/momentum model
     (Ning 2014 BEM with Prandtl tip loss): {p.blades} blades, geometric pitch/diameter {p.pitch_ratio:.3f},
     chord scale {p.chord_scale:.3f}; C_T scaled by the installation factor {p.installation_factor:.4f} so that
     eta(J = {p.design_advance_ratio:.4f}) = {p.design_efficiency:.4f} (spec);
     bare BEM eta there {p.bem_design_efficiency:.4f}.
     ixx: physical estimate {p.ixx_physical_kgm2:.4g} kg m2, JSBSim trim steady-state minimum
     {p.ixx_steady_state_kgm2:.4g} kg m2 (explicit Euler at {JSBSIM_STEADY_STATE_DT_S} s); written the larger. -->
<propeller name="{model.name}_prop">
  <ixx unit="KG*M2">{_g(p.ixx_kgm2)}</ixx>
  <diameter unit="M">{_g(p.diameter_m)}</diameter>
  <numblades>{p.blades}</numblades>
  <gearratio>{_g(p.gear_ratio)}</gearratio>
{_table("C_THRUST", p.advance_ratio, p.thrust_coefficient_table)}
{_table("C_POWER", p.advance_ratio, p.power_coefficient_table)}
</propeller>
"""


def _piston_xml(model: PropulsionModel) -> str:
    e = model.piston
    isfc_lb_hph = e.indicated_sfc_kg_per_j / POUND_PER_HORSEPOWER_HOUR
    return f"""<?xml version="1.0"?>
<!-- {model.name} piston engine, generated by uavflight: FGPiston parameters giving {e.max_power_w:g} W
     brake power at full throttle, sea level, {e.rated_rpm:.0f} rpm, and the Gagg-Ferrar lapse
     P/P_SL = {GAGG_FERRAR_A} sigma - {GAGG_FERRAR_B} at that rpm. <bsfc> is FGPiston's indicated SFC; the fuel the
     aircraft burns is drawn by Systems/{model.name}_power.xml at the brake SFC of the spec. -->
<piston_engine name="{model.name}_engine">
  <minmp unit="INHG">{_g(e.min_manifold_pressure_pa / INCH_OF_MERCURY)}</minmp>
  <maxmp unit="INHG">{_g(e.max_manifold_pressure_pa / INCH_OF_MERCURY)}</maxmp>
  <man-press-lag>0.1</man-press-lag>
  <displacement unit="IN3">{_g(e.displacement_m3 / INCH**3)}</displacement>
  <maxhp unit="HP">{_g(e.max_power_w / HORSEPOWER)}</maxhp>
  <static-friction unit="HP">0</static-friction>
  <cycles>4</cycles>
  <idlerpm>{_g(e.idle_rpm)}</idlerpm>
  <maxrpm>{_g(e.rated_rpm)}</maxrpm>
  <bsfc unit="LBS/HP*HR">{_g(isfc_lb_hph)}</bsfc>
  <volumetric-efficiency>{_g(e.volumetric_efficiency)}</volumetric-efficiency>
  <compression-ratio>{_g(e.compression_ratio)}</compression-ratio>
  <bore unit="IN">{_g(e.bore_m / INCH)}</bore>
  <stroke unit="IN">{_g(e.stroke_m / INCH)}</stroke>
  <cylinders>{e.cylinders}</cylinders>
  <ram-air-factor>0</ram-air-factor>
  <peak-piston-speed>{_g(PEAK_PISTON_SPEED_FPS)}</peak-piston-speed>
  <static-fmep unit="PA">{_g(e.static_fmep_pa)}</static-fmep>
  <dynamic-fmep unit="PA">{_g(e.dynamic_fmep_pa_per_mps)}</dynamic-fmep>
</piston_engine>
"""


def _electric_xml(model: PropulsionModel) -> str:
    m = model.motor
    return f"""<?xml version="1.0"?>
<!-- {model.name} electric motor, generated by uavflight: FGElectric, shaft power = throttle x rated power
     at any rpm; the battery is Systems/{model.name}_power.xml. -->
<electric_engine name="{model.name}_engine">
  <power unit="WATTS">{_g(m.max_power_w)}</power>
</electric_engine>
"""


def _throttle_channel(available: str, soft_start_rpm: float | None = None) -> str:
    factors = [THROTTLE_DEMAND, available]
    soft = ""
    if soft_start_rpm is not None:
        # Electric soft start (a controller's current limit): below soft_start_rpm the power is
        # throttle x rpm/soft_start_rpm, i.e. constant torque. The floor 0.01/omega_s makes the
        # torque at rest (FGPropeller divides power by max(omega, 0.01)) equal that same torque,
        # so a propeller at rest spins up by itself without the impulse a full-power start gives.
        omega_s = soft_start_rpm * 2 * math.pi / 60
        soft = f"""
    <fcs_function name="{SOFT_START}">
      <function><min><value>1</value><max>
        <value>{_g(0.01 / omega_s)}</value>
        <quotient><property>propulsion/engine/propeller-rpm</property><value>{_g(soft_start_rpm)}</value></quotient>
      </max></min></function>
    </fcs_function>"""
        factors.append(SOFT_START)
    props = "\n".join(f"        <property>{f}</property>" for f in factors)
    return f"""  <channel name="throttle">
    <summer name="{THROTTLE_DEMAND}">
      <input>fcs/throttle-cmd-norm</input>
      <input>{AP_THROTTLE}</input>
      <clipto><min>0</min><max>1</max></clipto>
    </summer>{soft}
    <fcs_function name="systems/throttle/position-norm">
      <function><product>
{props}
      </product></function>
      <output>fcs/throttle-pos-norm</output>
    </fcs_function>
  </channel>"""


def _piston_system(model: PropulsionModel) -> str:
    e = model.piston
    c_kg_per_j = e.brake_sfc_kg_per_j
    mixture_per_psf = e.mixture_per_pa * PSF
    # friction_power_w is rpm (a + b rpm) (FMEP linear in piston speed, power FMEP x rpm): its
    # coefficients in HP from two speeds, P(1) = a + b and P(2) = 2 a + 4 b
    p1, p2 = (float(friction_power_w(e, n)) / HORSEPOWER for n in (1.0, 2.0))
    b_hp = (p2 - 2 * p1) / 2
    a_hp = p1 - b_hp
    return f"""<?xml version="1.0"?>
<!-- {model.name} power system, generated by uavflight: throttle, automatic mixture, fuel at the brake SFC.
     Fuel flow = c max(P_brake, 0), c = {c_kg_per_j * KILOWATT_HOUR:g} kg/kWh (spec sfc_kg_per_kwh), drained from
     tank 0 through propulsion/tank[0]/external-flow-rate-pps; JSBSim's own consumption is frozen because
     FGPiston's bsfc is indicated (friction and pumping come on top). -->
<system name="{model.name}_power">
  <property value="0">{AP_THROTTLE}</property>
  <property value="1">{IGNITION_ON}</property>
  <channel name="fuel">
    <switch name="systems/fuel/available">
      <default value="0"/>
      <test value="1">propulsion/total-fuel-lbs gt 0</test>
    </switch>
    <switch name="systems/fuel/jsbsim-consumption-frozen">
      <default value="1"/>
      <output>propulsion/fuel_freeze</output>
    </switch>
    <fcs_function name="systems/fuel/mixture-norm">
      <function><product>
        <value>{_g(mixture_per_psf)}</value>
        <property>atmosphere/P-psf</property>
        <property>systems/fuel/available</property>
      </product></function>
      <clipto><min>0</min><max>1</max></clipto>
      <output>fcs/mixture-pos-norm</output>
    </fcs_function>
    <fcs_function name="systems/fuel/brake-power-w">
      <function><max>
        <value>0</value>
        <product><property>propulsion/engine/power-hp</property><value>{_g(HORSEPOWER)}</value></product>
      </max></function>
    </fcs_function>
    <fcs_function name="systems/fuel/sfc-kg_per_kwh">
      <function><value>{_g(c_kg_per_j * KILOWATT_HOUR)}</value></function>
    </fcs_function>
    <fcs_function name="systems/fuel/flow-kgps">
      <function><product>
        <value>{_g(c_kg_per_j)}</value>
        <property>systems/fuel/brake-power-w</property>
        <property>systems/fuel/available</property>
      </product></function>
    </fcs_function>
    <fcs_function name="systems/fuel/flow-pps">
      <function><quotient><property>systems/fuel/flow-kgps</property><value>{_g(POUND_MASS)}</value></quotient></function>
    </fcs_function>
    <pure_gain name="systems/fuel/tank-drain-pps">
      <input>systems/fuel/flow-pps</input>
      <gain>-1</gain>
      <output>propulsion/tank[0]/external-flow-rate-pps</output>
    </pure_gain>
  </channel>
  <channel name="stopped-engine">
    <!-- FGPiston applies its friction MEP only while the engine runs (doEnginePower sets FMEP to 0
         otherwise). Friction MEP is what motoring an unfired engine measures, so a stopped engine
         turned by its windmilling propeller still absorbs it: while the engine is not running, the
         same FMEP = {_g(e.static_fmep_pa)} Pa + {_g(e.dynamic_fmep_pa_per_mps)} Pa/(m/s) x mean piston speed is
         put back through FGPiston's static friction, friction HP = rpm ({_g(a_hp)} + {_g(b_hp)} rpm).
         Only while the engine cannot start again by itself (magnetos off or no fuel): FGPiston
         restarts a windmilling engine with spark and fuel, and that friction would then be
         charged to the restart as well and hold it stopped. -->
    <fcs_function name="systems/engine/stopped-friction-hp">
      <function><product>
        <difference><value>1</value><property>propulsion/engine/set-running</property></difference>
        <or><lt><property>{IGNITION_ON}</property><value>0.5</value></lt>
          <lt><property>systems/fuel/available</property><value>0.5</value></lt></or>
        <max><value>0</value><property>propulsion/engine/engine-rpm</property></max>
        <sum><value>{_g(a_hp)}</value>
          <product><value>{_g(b_hp)}</value><property>propulsion/engine/engine-rpm</property></product></sum>
      </product></function>
      <output>{STOPPED_FRICTION_HP}</output>
    </fcs_function>
  </channel>
{_throttle_channel("systems/fuel/available")}
</system>
"""


def _electric_system(model: PropulsionModel) -> str:
    m, b = model.motor, model.battery
    return f"""<?xml version="1.0"?>
<!-- {model.name} power system, generated by uavflight: throttle and battery.
     power drawn = shaft power / motor efficiency ({m.efficiency:g}); energy used = sum of power drawn x simulation/dt
     (dt is 0 while JSBSim initialises or trims, so neither counts); zeroed while simulation/sim-time-sec is 0
     (run_ic, reset) and when systems/battery/reset is set (one-shot, cleared here); systems/battery/hold 1 stops
     the count. Ideal pack at the nominal {b.voltage_v:g} V. Throttle cut when {b.usable_energy_j:g} J are used. -->
<system name="{model.name}_power">
  <property value="0">{AP_THROTTLE}</property>
  <property value="0">systems/battery/hold</property>
  <property value="0">systems/battery/reset</property>
  <channel name="battery">
    <fcs_function name="systems/battery/power-drawn-w">
      <function><quotient>
        <max><value>0</value>
          <product><property>propulsion/engine/power-hp</property><value>{_g(HORSEPOWER)}</value></product>
        </max>
        <value>{_g(m.efficiency)}</value>
      </quotient></function>
    </fcs_function>
    <fcs_function name="systems/battery/energy-used-j">
      <function><ifthen>
        <or>
          <gt><property>systems/battery/reset</property><value>0</value></gt>
          <le><property>simulation/sim-time-sec</property><value>0</value></le>
        </or>
        <value>0</value>
        <sum>
          <property>systems/battery/energy-used-j</property>
          <product>
            <property>systems/battery/power-drawn-w</property>
            <property>simulation/dt</property>
            <difference><value>1</value><property>systems/battery/hold</property></difference>
          </product>
        </sum>
      </ifthen></function>
    </fcs_function>
    <switch name="systems/battery/reset-clear">
      <default value="0"/>
      <output>systems/battery/reset</output>
    </switch>
    <fcs_function name="systems/battery/energy-used-wh">
      <function><quotient><property>systems/battery/energy-used-j</property><value>{_g(WATT_HOUR)}</value></quotient></function>
    </fcs_function>
    <fcs_function name="systems/battery/energy-remaining-j">
      <function><max><value>0</value>
        <difference><value>{_g(b.usable_energy_j)}</value><property>systems/battery/energy-used-j</property></difference>
      </max></function>
    </fcs_function>
    <fcs_function name="systems/battery/state-of-charge">
      <function><difference><value>1</value>
        <quotient><property>systems/battery/energy-used-j</property><value>{_g(b.energy_j)}</value></quotient>
      </difference></function>
    </fcs_function>
    <switch name="systems/battery/available">
      <default value="0"/>
      <test value="1">systems/battery/energy-remaining-j gt 0</test>
    </switch>
    <fcs_function name="systems/battery/voltage-v">
      <function><value>{_g(b.voltage_v)}</value></function>
    </fcs_function>
    <fcs_function name="systems/battery/current-a">
      <function><quotient><property>systems/battery/power-drawn-w</property><value>{_g(b.voltage_v)}</value></quotient></function>
    </fcs_function>
    <fcs_function name="systems/battery/charge-used-ah">
      <function><quotient><property>systems/battery/energy-used-j</property>
        <value>{_g(b.voltage_v * 3600.0)}</value></quotient></function>
    </fcs_function>
  </channel>
{_throttle_channel("systems/battery/available", SOFT_START_FRACTION * model.propeller.rated_rpm)}
</system>
"""


def _propulsion_element(model: PropulsionModel, thrust_loc: Vec3, tank_loc: Vec3) -> str:
    # JSBSim 1.3 places the engine's force and moments at the thruster and warns that an engine
    # <location>/<orient> is ignored, so neither is written; the engine's mass is the airframe's.
    feed = "" if model.is_electric else "    <feed>0</feed>\n"
    tank = ""
    if not model.is_electric:
        tank = f"""
  <tank type="FUEL" number="0">
{_loc("location", tank_loc, "    ")}
    <capacity unit="KG">{_g(model.fuel_kg)}</capacity>
    <contents unit="KG">{_g(model.fuel_kg)}</contents>
    <type>AVGAS</type>
  </tank>"""
    return f"""<propulsion>
  <engine file="{model.name}_engine">
{feed}    <thruster file="{model.name}_prop">
{_loc("location", thrust_loc, "      ")}
{_orient("      ")}
      <sense>1</sense>
    </thruster>
  </engine>{tank}
</propulsion>"""


def _header(spec: AircraftSpec, model: PropulsionModel) -> list[str]:
    p = model.propeller
    lines = [
        f"propeller diameter = {p.diameter_m:g} m  (spec)",
        f"propeller blades = {p.blades}  (BEM design: fewest blades with chord scale <= 3)",
        f"propeller pitch/diameter = {p.pitch_ratio:.4f}  (BEM: eta peaks at the design J)",
        f"design speed = {p.design_speed_mps:.3f} m/s  (spec, or V for (L/D)max at SL, eq. 4.14)",
        f"design advance ratio J = {p.design_advance_ratio:.4f}  (level flight at the design speed, SL, gross)",
        f"eta(J_design) = {float(p.efficiency(p.design_advance_ratio)):.4f}  (tables; spec {p.design_efficiency:g})",
        f"bare BEM eta(J_design) = {p.bem_design_efficiency:.4f}; installation factor on C_T = "
        f"{p.installation_factor:.4f}  (spec eta / BEM eta)",
        f"propeller rpm at design point = {p.design_rpm:.0f}  (level flight, SL)",
        f"rated propeller rpm = {p.rated_rpm:.0f}  (spec rated_rpm / gear, or helical tip Mach 0.65 at V_max)",
        f"full-throttle level speed at rated rpm = {p.max_level_speed_mps:.2f} m/s  (SL, book polar)",
        f"propeller ixx = {p.ixx_kgm2:.4g} kg m2  (max of physical {p.ixx_physical_kgm2:.4g} and trim "
        f"steady-state minimum {p.ixx_steady_state_kgm2:.4g})",
    ]
    if model.is_electric:
        m, b = model.motor, model.battery
        lines += [
            f"motor power = {m.max_power_w:g} W  (spec max_power_w; FGElectric, no lapse)",
            f"motor rated rpm = {m.rated_rpm:.0f}  (propeller rpm x gear ratio {spec.propulsion.gear_ratio:g})",
            f"motor efficiency = {m.efficiency:g}  (spec; power drawn = shaft power / efficiency)",
            f"battery energy = {b.energy_j / WATT_HOUR:g} Wh, usable {b.usable_energy_j / WATT_HOUR:g} Wh  (spec)",
            f"battery voltage = {b.voltage_v:g} V  (spec nominal; constant, ideal pack)",
        ]
    else:
        e = model.piston
        sl = float(piston_power_w(e, 0.0, e.rated_rpm))
        lines += [
            f"engine rated rpm = {e.rated_rpm:.0f}  (propeller rated rpm x gear ratio {spec.propulsion.gear_ratio:g})",
            f"full-throttle SL power at rated rpm = {sl:.1f} W  (FGPiston steady state; spec {e.max_power_w:g})",
            f"power lapse = {GAGG_FERRAR_A} sigma - {GAGG_FERRAR_B}  (Gagg & Ferrar, NACA TN 483: friction + pumping "
            f"= {GAGG_FERRAR_B} P_max at SL)",
            f"displacement = {e.displacement_m3 * 1e6:.1f} cm3  (air flow for {GAGG_FERRAR_A} P_max indicated)",
            f"friction MEP = {e.static_fmep_pa:.0f} Pa + {e.dynamic_fmep_pa_per_mps:.0f} Pa/(m/s) x mean piston speed",
            f"mixture = automatic, fuel/air {BEST_POWER_FUEL_AIR} (best power) at every altitude",
            f"brake SFC burnt = {e.brake_sfc_kg_per_j * KILOWATT_HOUR:g} kg/kWh  (spec; fuel system draws c x P_brake, "
            "JSBSim's consumption frozen)",
            f"FGPiston indicated bsfc = {e.indicated_sfc_kg_per_j / POUND_PER_HORSEPOWER_HOUR:.4f} lb/(hp h)  "
            f"(c / {GAGG_FERRAR_A}: JSBSim's own, unused, flow equals c P at full power)",
            f"fuel = {model.fuel_kg:g} kg AVGAS in tank 0  (spec)",
        ]
    return lines


def propulsion_xml(spec: AircraftSpec, engine_location_m: Vec3, thrust_location_m: Vec3,
                   tank_location_m: Vec3) -> PropulsionXml:
    """The propulsion element, engine/propeller/system files and header lines for ``spec``.

    Parameters
    ----------
    spec
        A validated aircraft spec.
    engine_location_m, thrust_location_m, tank_location_m
        JSBSim structural-frame positions (x aft, y right, z up) [m]. JSBSim ignores an engine's
        own location (forces act at the thruster), so ``engine_location_m`` is not written.

    Raises
    ------
    GenerationError
        If the propeller or engine cannot be designed (see :func:`uavflight.propulsion.design_propeller`).
    """
    model = build_propulsion(spec)
    name = spec.name
    files = {
        f"Engines/{name}_engine.xml": _electric_xml(model) if model.is_electric else _piston_xml(model),
        f"Engines/{name}_prop.xml": _propeller_xml(model),
        f"Systems/{name}_power.xml": _electric_system(model) if model.is_electric else _piston_system(model),
    }
    return PropulsionXml(
        propulsion_element=_propulsion_element(model, thrust_location_m, tank_location_m),
        files=files,
        system_files=[f"{name}_power"],
        header_lines=_header(spec, model),
    )

