"""The electric kind: JSBSim's FGElectric motor and a generated battery, and what the spec, the
flight, the book and the report mean by them.

Spec section
    ``propulsion: {type: electric, max_power_w, propeller, motor_efficiency, battery: {energy_wh,
    usable_fraction, voltage_v}, rated_rpm?, gear_ratio?}``, no ``mass.fuel_kg`` (the battery's
    mass is in ``mass.empty_kg``), read by :mod:`uavflight.spec.electric` (the spec stage comes
    first) into :class:`~uavflight.spec.electric.ElectricSection`; what the numbers mean is here.
Motor
    JSBSim's FGElectric delivers throttle x rated power to the shaft at any rpm and consumes
    nothing: it has no current, voltage or efficiency (``FGElectric::Calculate``, JSBSim's
    ``src/models/propulsion/FGElectric.cpp``).
Battery
    A generated ``<system>`` (:mod:`uavflight.jsbsim_xml.electric`) integrates shaft power /
    motor efficiency into the energy used, and cuts the throttle when the usable energy is used
    (:class:`BatteryModel`: an ideal pack at its nominal voltage).
Flying
    FGElectric has no starter and its propeller starts at rest after ``run_ic``, so the motor is
    run at the initial condition for :attr:`Electric.spinup_s` before the first trim; the battery
    counter is held while JSBSim trims and reset after it, so only the flown energy counts
    (``docs/jsbsim-behaviour.md``, "Initial conditions and trim").
Book
    The battery's usable energy and the motor efficiency (:class:`ElectricBook`), no power lapse,
    the weight constant (book ch. 6).

References
----------
Fahlstrom & Gleason, *Introduction to UAV Systems*, 4th ed., 2012, ch. 6 (electric propulsion:
endurance E eta_m eta / P_R and range at (L/D)max with the weight constant).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

import numpy as np
from scipy.optimize import brentq

from .. import book
from ..errors import GenerationError
from ..spec.electric import CatalogueBattery, ElectricSection, Motor
from ..units import HOUR, WATT_HOUR
from .battery import (
    TYPICAL_DISCHARGE,
    DischargeModel,
    ElectricState,
    discharge_model,
    electric_state,
    limit_power_w,
    peukert_endurance_s,
    peukert_exponent,
)
from .propeller import (
    PropellerDrivenKind,
    PropellerModel,
    design_propeller,
    propeller_driven_rows,
    thrust_inclination_terms,
    with_steady_state_inertia,
)
from .protocol import (
    THROTTLE_CMD,
    BookRangeEndurance,
    CruiseRow,
    EndCondition,
    RangeChart,
    RecordedChannel,
    Sets,
    Store,
)

if TYPE_CHECKING:
    from ..predict import BookAircraft, BookPrediction
    from ..results import CruiseFigures, FlightResult, TimeHistory
    from ..spec import AircraftSpec

# --- the generated battery's properties the flight sets and reads ---------------------------
# (written by :mod:`uavflight.jsbsim_xml.electric`; named here, where their meaning is kept, so
# that the writer and the flight use one spelling)
#: Energy drawn from the battery since the last reset [J].
ENERGY_USED_J = "systems/battery/energy-used-j"
#: 1 holds the energy count (while JSBSim trims) [-].
BATTERY_HOLD = "systems/battery/hold"
#: Set 1 to zero the energy count; the system clears it again after one step [-].
BATTERY_RESET = "systems/battery/reset"
STATE_OF_CHARGE = "systems/battery/state-of-charge"  # 1 - energy used / nominal energy [-]
POWER_DRAWN_W = "systems/battery/power-drawn-w"  # shaft power / motor efficiency, plus the payload's [W]
#: the avionics' and payload's electrical draw on the pack (spec propulsion.payload_power_w) [W]
PAYLOAD_POWER_W = "systems/battery/payload-power-w"
CURRENT_A = "systems/battery/current-a"  # power drawn / nominal voltage [A]
VOLTAGE_V = "systems/battery/voltage-v"  # the nominal voltage [V]
#: 1 while usable energy is left; the throttle is cut at 0 [-].
BATTERY_AVAILABLE = "systems/battery/available"

# --- the catalogue motor and pack's further properties (a catalogue spec's power system) ------
#: Charge drawn from the pack since the last reset [A h] (the catalogue pack's counter).
CHARGE_USED_AH = "systems/battery/charge-used-ah"
OPEN_CIRCUIT_V = "systems/battery/open-circuit-v"  # Tremblay-Dessaint open-circuit voltage [V]
PACK_RESISTANCE_OHM = "systems/battery/resistance-ohm"  # internal + polarisation resistance [ohm]
C_RATE = "systems/battery/c-rate"  # battery current / capacity [1/h]
PACK_HEAT_W = "systems/battery/heat-w"  # I_b^2 R_b [W]
PACK_HEAT_J = "systems/battery/heat-j"  # its integral [J]
CHEMICAL_ENERGY_J = "systems/battery/chemical-energy-j"  # integral of V_oc I_b [J]
#: 1 once the terminal voltage has fallen to the cut-off (latched until a reset) [-].
CUTOFF = "systems/battery/cutoff"
PACK_LIMITED_S = "systems/battery/limited-s"  # time the pack's current limit held [s]
MOTOR_CURRENT_A = "systems/motor/current-a"  # [A]
MOTOR_VOLTAGE_V = "systems/motor/voltage-v"  # back EMF + I R_m [V]
MOTOR_TORQUE_NM = "systems/motor/torque-nm"  # eq. 6.14, K_t (I - I_n), >= 0 [N m]
MOTOR_RPM = "systems/motor/rpm"  # propeller rpm x gear ratio [rpm]
#: 0 none, 1 the motor's maximum current, 2 the pack's maximum current, 3 full duty (voltage) [-]
MOTOR_LIMIT = "systems/motor/limit"
VOLTAGE_LIMITED_S = "systems/motor/voltage-limited-s"  # time full duty held [s]
MOTOR_LIMITED_S = "systems/motor/limited-s"  # time the motor's current limit held [s]
COPPER_LOSS_J = "systems/motor/copper-loss-j"  # integral of I^2 R_m [J]
NO_LOAD_LOSS_J = "systems/motor/no-load-loss-j"  # integral of E min(I, I_n) [J]
MOTOR_SHAFT_ENERGY_J = "systems/motor/shaft-energy-j"  # integral of J omega [J]
#: The charge counted as spent: that drawn, or the whole capacity once the cut-off is reached, so a
#: reserve's end test (charge spent >= capacity x (1 - reserve)) also ends the flight at the cut-off [A h].
CHARGE_SPENT_AH = "systems/battery/charge-spent-ah"
#: 1 in a catalogue power system, 0 in an ideal one (the flight's figures ask which) [-].
CATALOGUE_FLAG = "systems/battery/catalogue"
#: The counters a mid-flight trim restores besides :data:`ENERGY_USED_J` (an ideal power system
#: declares them 0, or computes them from its energy count).
MORE_COUNTERS = (CHARGE_USED_AH, CHEMICAL_ENERGY_J, PACK_HEAT_J, COPPER_LOSS_J, NO_LOAD_LOSS_J,
                 MOTOR_SHAFT_ENERGY_J, MOTOR_LIMITED_S, PACK_LIMITED_S, VOLTAGE_LIMITED_S, CUTOFF)
#: Catalogue-only properties an ideal power system declares as 0, so every electric model records
#: the same channels.
CATALOGUE_ONLY = (CHEMICAL_ENERGY_J, PACK_HEAT_J, COPPER_LOSS_J, NO_LOAD_LOSS_J, MOTOR_SHAFT_ENERGY_J,
                  MOTOR_LIMITED_S, PACK_LIMITED_S, VOLTAGE_LIMITED_S, CUTOFF, OPEN_CIRCUIT_V, C_RATE,
                  MOTOR_CURRENT_A, MOTOR_LIMIT, CATALOGUE_FLAG)

#: Motor run at the initial condition before the first trim: FGElectric has no starter and the
#: propeller starts at rest, and trim fails until some hundred 1/120 s steps have spun it up
#: (``docs/jsbsim-behaviour.md``, "Initial conditions and trim"); the battery counter is held [s].
SPINUP_S = 2.0

# --- tolerances of the cruise comparison, each with its physical reason ----------------------
TOL_ELECTRIC_ENDURANCE = 0.01  # weight constant: only the averaging of eta and P_R remains
TOL_BATTERY_ENERGY = 0.005  # the system's integral of drawn power against the history's


# =============================================================================================
# Models
# =============================================================================================


@dataclass(frozen=True)
class ElectricMotorModel:
    """JSBSim's FGElectric: shaft power = throttle x rated power at any rpm."""

    max_power_w: float  # rated shaft power [W]
    rated_rpm: float  # motor rpm at full throttle and maximum level speed [rpm]
    efficiency: float | None  # battery-to-shaft (motor and controller); None: a catalogue motor [-]


@dataclass(frozen=True)
class BatteryModel:
    """An ideal pack at constant nominal voltage: energy used = integral of shaft power / efficiency.

    No discharge curve is modelled, so charge = energy / nominal voltage and the book's capacity
    and C-rate arithmetic (ch. 6) hold exactly. (For a catalogue pack, the nominal figures the
    book's ideal row uses; the pack itself is :class:`CatalogueModel`'s.)
    """

    energy_j: float  # nominal stored energy [J]
    usable_energy_j: float  # energy that may be drawn before the throttle is cut [J]
    voltage_v: float  # nominal (and modelled) pack voltage [V]
    payload_power_w: float = 0.0  # the avionics' and payload's draw beside the motor, always on [W]

    @property
    def capacity_ah(self) -> float:
        """Nominal capacity [A h]."""
        return self.energy_j / (self.voltage_v * HOUR)


@dataclass(frozen=True)
class CatalogueModel:
    """A catalogue motor on a catalogue pack through an ideal controller
    (:mod:`uavflight.propulsion.battery`), as the generated power system flies them."""

    motor: Motor
    battery: CatalogueBattery
    pack: DischargeModel
    gear_ratio: float  # motor rpm / propeller rpm [-]

    @property
    def max_battery_current_a(self) -> float:
        """The pack's maximum continuous current, C-rate x capacity [A]."""
        return self.battery.max_current_a

    def state(self, demand_power_w: float, motor_rpm: float, charge_ah: float = 0.0) -> ElectricState:
        """Motor, controller and pack when ``demand_power_w`` is asked for at a motor rpm and charge
        drawn [A h]."""
        return electric_state(self.motor, self.pack, self.max_battery_current_a, self.battery.cutoff_v,
                              demand_power_w, motor_rpm * 2.0 * math.pi / 60.0, charge_ah)

    def limit_power_w(self, motor_rpm: float, charge_ah: float = 0.0) -> float:
        """The most shaft power the motor gives at a motor rpm (its lowest limit) [W]."""
        return limit_power_w(self.motor, self.pack, self.max_battery_current_a, self.battery.cutoff_v,
                             motor_rpm * 2.0 * math.pi / 60.0, charge_ah)

    def rpm_at_power(self, power_w: float) -> float:
        """The motor rpm at which its limits on a full pack allow just ``power_w`` on the shaft, on
        the fast side of its peak (where a propeller sized for that power runs) [rpm].

        Raises
        ------
        GenerationError
            When the motor's peak shaft power on a full pack is below ``power_w``.
        """
        no_load = float(self.pack.open_circuit_v(0.0)) / self.motor.kt_nm_per_a * 60.0 / (2.0 * math.pi)
        rpms = np.linspace(0.0, no_load, 2001)
        powers = np.array([self.limit_power_w(r) for r in rpms])
        k = int(np.argmax(powers))
        if powers[k] < power_w:
            raise GenerationError(
                f"propulsion.max_power_w {power_w:g} W is more than the catalogue motor gives: its peak on a full "
                f"pack is {powers[k]:.0f} W at {rpms[k]:.0f} rpm (K_v {self.motor.kv_rpm_per_v:.0f} rpm/V, "
                f"{self.motor.max_current_a:g} A, pack {self.battery.max_current_a:g} A); give at most that")
        return float(brentq(lambda r: self.limit_power_w(r) - power_w, rpms[k], no_load, xtol=1e-6))


@dataclass(frozen=True)
class ElectricPropulsion:
    """Everything an electric aircraft's JSBSim propulsion files are written from."""

    name: str  # the aircraft name [-]
    propeller: PropellerModel
    motor: ElectricMotorModel
    battery: BatteryModel
    catalogue: CatalogueModel | None = None  # a catalogue motor and pack; None: ideal
    type: ClassVar[str] = "electric"

    def shaft_power_w(self, altitude_m: float, engine_rpm: float, throttle: float) -> float:
        """Throttle x rated power, at any rpm and altitude (FGElectric is a constant-power source);
        a catalogue motor's shaft power at that rpm on a full pack [W]."""
        if self.catalogue is not None:
            return self.catalogue.state(throttle * self.motor.max_power_w, engine_rpm).shaft_power_w
        return throttle * self.motor.max_power_w

    def full_throttle_power_w(self, altitude_m: float) -> float:
        """The rated power: an electric motor has no lapse with altitude [W]."""
        return self.motor.max_power_w


def build_electric_propulsion(spec: AircraftSpec) -> ElectricPropulsion:
    """Design the propeller, the motor and the battery for an electric spec."""
    p = spec.propulsion
    b = p.battery
    if p.motor is not None:
        cat = CatalogueModel(motor=p.motor, battery=b, pack=discharge_model(b), gear_ratio=p.gear_ratio)
        try:
            rated = cat.rpm_at_power(p.max_power_w)
        except GenerationError as e:
            raise GenerationError(f"{spec.name}: {e}") from None
        # the propeller is designed to absorb max_power_w at the rpm the motor turns there
        design_spec = dataclasses.replace(spec, propulsion=dataclasses.replace(p, rated_rpm=rated))
        bare = design_propeller(design_spec)
        prop = with_steady_state_inertia(bare, lambda rpm: cat.state(p.max_power_w, rpm * p.gear_ratio).shaft_power_w)
        return ElectricPropulsion(
            name=spec.name, propeller=prop,
            motor=ElectricMotorModel(max_power_w=p.max_power_w, rated_rpm=rated, efficiency=None),
            battery=BatteryModel(energy_j=b.usable_energy_j, usable_energy_j=b.usable_energy_j,
                                 voltage_v=b.voltage_v, payload_power_w=p.payload_power_w),
            catalogue=cat)
    bare = design_propeller(spec)
    prop = with_steady_state_inertia(bare, lambda _rpm: p.max_power_w)
    return ElectricPropulsion(
        name=spec.name, propeller=prop,
        motor=ElectricMotorModel(max_power_w=p.max_power_w, rated_rpm=prop.rated_rpm * p.gear_ratio,
                                 efficiency=p.motor_efficiency),
        battery=BatteryModel(energy_j=b.energy_wh * WATT_HOUR,
                             usable_energy_j=b.energy_wh * b.usable_fraction * WATT_HOUR,
                             voltage_v=b.voltage_v, payload_power_w=p.payload_power_w))


# =============================================================================================
# Book
# =============================================================================================


@dataclass(frozen=True)
class CatalogueBook:
    """A catalogue pack as Traub's endurance with Peukert's effect reads it (Traub 2011)."""

    capacity_ah: float  # C [A h]
    voltage_v: float  # nominal [V]
    peukert_n: float  # from the pack's discharge model (uavflight.propulsion.battery.peukert_exponent) [-]
    hour_rating_h: float  # R_t, the hours of the rate C is rated at [h]
    pack: DischargeModel | None = None  # the pack's own model, for the note's capacity at the flown current
    cutoff_v: float = math.nan  # [V]


@dataclass(frozen=True)
class ElectricBook:
    """The book's electric quantities: the usable battery energy and the motor efficiency; no
    power lapse, the weight constant."""

    usable_energy_j: float  # [J]
    motor_efficiency: float  # battery to shaft [-]
    catalogue: CatalogueBook | None = None  # a catalogue pack's figures for Traub's row
    payload_power_w: float = 0.0  # the avionics' and payload's draw on the pack [W]
    kind: ClassVar[str] = "electric"
    lapse_source: ClassVar[str] = "power lapse: none (electric)"

    def power_lapse(self, sigma: float) -> float:
        """1 at every density: an electric motor's power does not fall with altitude [-]."""
        return 1.0

    def power_available_w(self, a: BookAircraft, altitude_m: float, tas_mps):
        """P_A = eta P_e at full throttle, constant with speed (eq. 4.5) [W]."""
        return book.power_available(a.propeller_efficiency, a.shaft_power_w(altitude_m))

    def range_endurance(self, a: BookAircraft, density_kgm3: float, cl_min_power: float,
                        max_lift_to_drag: float, speed_max_lift_to_drag_mps: float) -> BookRangeEndurance:
        """Endurance at the minimum power required (at ``cl_min_power``) and range at (L/D)max,
        E = energy eta_m eta / P_R, R = E V, the weight constant (book ch. 6)."""
        w, s, eta = a.weight_takeoff_n, a.wing_area_m2, a.propeller_efficiency
        cd_mp = book.drag_coefficient(cl_min_power, a.cd0, a.aspect_ratio, a.oswald_efficiency)
        v_end = math.sqrt(2.0 * w / (density_kgm3 * s * cl_min_power))
        p_end = w * cd_mp / cl_min_power * v_end
        pl = self.payload_power_w
        endurance = book.endurance_electric(self.usable_energy_j, self.motor_efficiency, eta, p_end, pl)
        v_ld = speed_max_lift_to_drag_mps
        range_m = book.range_electric(self.usable_energy_j, self.motor_efficiency, eta, w / max_lift_to_drag * v_ld,
                                      v_ld, pl)
        note = "electric: weight constant, range at (L/D)max, endurance at minimum power"
        if pl > 0:
            note += f"; the pack also gives the avionics and payload {pl:g} W (E = energy / (P_R / (eta_m eta) + P_pl))"
        if self.catalogue is not None:
            note += ("; a catalogue pack's ideal: its nominal energy (V x A h) through a lossless motor (the flight's "
                     "losses are in the cruise comparison)")
        return BookRangeEndurance(range_m, endurance, None, note)


# =============================================================================================
# The kind
# =============================================================================================


class Electric(PropellerDrivenKind):
    """The electric kind (see the module's docstring); :data:`ELECTRIC` is the one instance."""

    kind = "electric"
    section = ElectricSection
    xml_writer = "uavflight.jsbsim_xml.electric"
    spinup_s = SPINUP_S
    counter_prop = ENERGY_USED_J
    more_counter_props = MORE_COUNTERS
    reset_counters_prop = BATTERY_RESET
    energy_word = "energy"
    stored_energy_word = "battery energy"
    energy_out_message = "the usable battery energy ran out"
    starts_running = False  # FGElectric has no start: its power turns the propeller from rest
    fuel_flow_property = None  # it burns nothing

    # ------------------------------------------------------------------ models

    def build(self, spec: AircraftSpec) -> ElectricPropulsion:
        return build_electric_propulsion(spec)

    # ------------------------------------------------------------------ flying

    @property
    def channels(self) -> tuple[RecordedChannel, ...]:
        """The battery's counter, state of charge, power, current and voltage; a catalogue pack's
        charge, losses and limits (0 in an ideal power system)."""
        return (
            RecordedChannel("battery_energy_used_j", ENERGY_USED_J),
            RecordedChannel("battery_state_of_charge", STATE_OF_CHARGE),
            RecordedChannel("battery_power_w", POWER_DRAWN_W),
            RecordedChannel("battery_current_a", CURRENT_A),
            RecordedChannel("battery_voltage_v", VOLTAGE_V),
            RecordedChannel("battery_charge_used_ah", CHARGE_USED_AH),
            RecordedChannel("battery_open_circuit_v", OPEN_CIRCUIT_V),
            RecordedChannel("battery_c_rate", C_RATE),
            RecordedChannel("battery_cutoff", CUTOFF),
            RecordedChannel("battery_chemical_energy_j", CHEMICAL_ENERGY_J),
            RecordedChannel("battery_heat_j", PACK_HEAT_J),
            RecordedChannel("motor_current_a", MOTOR_CURRENT_A),
            RecordedChannel("motor_limit", MOTOR_LIMIT),
            RecordedChannel("motor_copper_loss_j", COPPER_LOSS_J),
            RecordedChannel("motor_no_load_loss_j", NO_LOAD_LOSS_J),
            RecordedChannel("motor_shaft_energy_j", MOTOR_SHAFT_ENERGY_J),
            RecordedChannel("motor_limited_s", MOTOR_LIMITED_S),
            RecordedChannel("pack_limited_s", PACK_LIMITED_S),
            RecordedChannel("voltage_limited_s", VOLTAGE_LIMITED_S),
            RecordedChannel("battery_catalogue", CATALOGUE_FLAG),
        )

    def start(self, throttle: float) -> Sets:
        """After ``run_ic``, as every kind's (``docs/jsbsim-behaviour.md``, "Initial conditions and
        trim"): the throttle; FGElectric turns its shaft whenever it has throttle."""
        return ((THROTTLE_CMD, throttle),)

    def restart(self) -> Sets:
        """Nothing: a motor with throttle turns."""
        return ()

    def stop(self) -> Sets:
        """Nothing: the throttle at 0 unpowers the motor and the propeller windmills."""
        return ()

    def hold_counters(self, hold: bool) -> Sets:
        """The battery counter held (1) or counting (0). JSBSim's trim runs the systems on every
        iteration (``FGTrim::DoTrim``, src/initialization/FGTrim.cpp), so the counter is held
        through a trim and reset after it (:attr:`reset_counters_prop`)."""
        return ((BATTERY_HOLD, 1.0 if hold else 0.0),)

    def energy_out(self, spec: AircraftSpec) -> EndCondition:
        """The usable energy is used [J]; a catalogue pack is at its cut-off voltage (latched) [-]."""
        if spec.propulsion.motor is not None:
            return (CUTOFF, "ge", 0.5)
        return (ENERGY_USED_J, "ge", spec.propulsion.battery.usable_energy_j)

    def reserve_reached(self, spec: AircraftSpec, fraction: float) -> EndCondition:
        """``fraction`` of the usable energy is left [J]; of a catalogue pack's capacity, or its cut-off
        is reached [A h]."""
        b = spec.propulsion.battery
        if spec.propulsion.motor is not None:
            return (CHARGE_SPENT_AH, "ge", b.capacity_ah * (1.0 - fraction))
        return (ENERGY_USED_J, "ge", b.usable_energy_j * (1.0 - fraction))

    def store(self, spec: AircraftSpec) -> Store | None:
        """The usable battery energy, drawn at the battery's power; the ideal battery's draw does
        not depend on what is left (shaft power over a constant motor efficiency), so nothing needs
        setting along it, and its counter restarts after every trim. None for a catalogue pack:
        its voltage sags with the charge drawn and its leg ends at the cut-off voltage, which a
        trim at a set charge does not reach (the leg is flown)."""
        if spec.propulsion.motor is not None:
            return None
        return Store(usable=spec.propulsion.battery.usable_energy_j, rate="battery_power_w",
                     sets=lambda left_j: (), used="battery_energy_used_j", weight_changes=False)

    def energy_figures(self, history: TimeHistory) -> dict[str, float]:
        """The battery energy drawn over a flown segment [J]."""
        used = history["battery_energy_used_j"]
        return {"energy_used_j": float(used[-1] - used[0])}

    def climb_limit_figures(self, history: TimeHistory) -> dict[str, float]:
        """A catalogue motor's time at each of its limits over a climb [s] (nothing for an ideal one)."""
        h = history
        if len(h) < 2 or "battery_catalogue" not in h or h["battery_catalogue"][-1] < 0.5:
            return {}
        return {k: float(h[k][-1] - h[k][0]) for k in ("motor_limited_s", "pack_limited_s", "voltage_limited_s")}

    def cruise_energy_figures(self, history: TimeHistory, time_s: np.ndarray, shaft_energy_j: float,
                              lift_to_drag: np.ndarray) -> dict[str, float]:
        """The energy the battery counted and the integral of the drawn power [J], the time-mean
        L/D (the weight is constant) and the mean drag power D V [W]; for a catalogue pack also its
        charge (counted and integrated from the current), the losses and the time at the limits."""
        h, t = history, time_s
        out = {
            "energy_used_j": float(h["battery_energy_used_j"][-1] - h["battery_energy_used_j"][0]),
            "battery_energy_j": float(np.trapezoid(h["battery_power_w"], t)),
            "lift_to_drag": float(np.trapezoid(lift_to_drag, t) / t[-1]),
            "mean_drag_power_w": float(np.trapezoid(h["drag_n"] * h["tas_mps"], t) / t[-1]),
        }
        if "battery_catalogue" in h and h["battery_catalogue"][-1] > 0.5:
            def delta(k: str) -> float:
                return float(h[k][-1] - h[k][0])
            out.update(
                charge_used_ah=delta("battery_charge_used_ah"),
                charge_integral_ah=float(np.trapezoid(h["battery_current_a"], t) / HOUR),
                chemical_energy_j=delta("battery_chemical_energy_j"),
                pack_heat_j=delta("battery_heat_j"),
                motor_copper_loss_j=delta("motor_copper_loss_j"),
                motor_no_load_loss_j=delta("motor_no_load_loss_j"),
                motor_shaft_energy_j=delta("motor_shaft_energy_j"),
                mean_battery_current_a=float(np.trapezoid(h["battery_current_a"], t) / t[-1]),
                end_voltage_v=float(h["battery_voltage_v"][-1]),
                motor_limited_s=delta("motor_limited_s"),
                pack_limited_s=delta("pack_limited_s"),
                voltage_limited_s=delta("voltage_limited_s"),
            )
        return out

    def endurance_estimate_s(self, spec: AircraftSpec, shaft_power_w: float) -> float:
        """The book's endurance with the spec's usable energy and motor efficiency at a constant
        shaft power [W] [s]."""
        p = spec.propulsion
        # a catalogue motor's is the book's ideal one (no motor loss): an upper bound
        eta_m = 1.0 if p.motor_efficiency is None else p.motor_efficiency
        return p.battery.usable_energy_j / (shaft_power_w / eta_m + p.payload_power_w)

    # ------------------------------------------------------------------ book

    def book_propulsion(self, spec: AircraftSpec) -> ElectricBook:
        """The usable energy and motor efficiency; a catalogue pack's nominal energy, an ideal
        (lossless) motor, and the pack's Peukert constants for Traub's row."""
        p = spec.propulsion
        if p.motor is None:
            return ElectricBook(usable_energy_j=p.battery.usable_energy_j, motor_efficiency=p.motor_efficiency,
                                payload_power_w=p.payload_power_w)
        cat = build_electric_propulsion(spec).catalogue
        assert cat is not None
        b = p.battery
        rate = (b.discharge or TYPICAL_DISCHARGE[b.chemistry]).rate_c
        return ElectricBook(usable_energy_j=b.usable_energy_j, motor_efficiency=1.0,
                            catalogue=CatalogueBook(capacity_ah=b.capacity_ah, voltage_v=b.voltage_v,
                                                    peukert_n=peukert_exponent(cat.pack, b.cutoff_v, rate),
                                                    hour_rating_h=1.0 / rate, pack=cat.pack, cutoff_v=b.cutoff_v),
                            payload_power_w=p.payload_power_w)

    # ------------------------------------------------------------------ comparison

    def cruise_comparisons(self, book_ac: BookAircraft, figures: CruiseFigures,
                           spec_tolerance: float | None, spec_note: str) -> tuple[CruiseRow, ...]:
        """Endurance and range of a cruise leg on the energy it drew, with the spec's eta and the
        book's polar, and with the eta and drag power flown; the battery's own count against the
        integral of the drawn power."""
        f = figures
        # an electric cruise's figures always carry its energy (cruise_energy_figures gives them)
        assert f.energy_used_j is not None and f.battery_energy_j is not None and f.mean_drag_power_w is not None
        if book_ac.propulsion.catalogue is not None:
            return self._catalogue_cruise_rows(book_ac, f, spec_note)
        energy = book_ac.propulsion.usable_energy_j
        eta_m = book_ac.propulsion.motor_efficiency
        eta = f.propeller_efficiency
        p_r = f.mean_drag_power_w
        cl = f.cl_mean
        rho = f.density_kgm3
        w = f.weight_start_n
        s = book_ac.wing_area_m2
        v = float(book.stall_speed(w, rho, s, cl))  # eq. 3.5 at the C_L flown
        cd_spec = book.drag_coefficient(cl, book_ac.cd0, book_ac.aspect_ratio, book_ac.oswald_efficiency)
        p_r_spec = 0.5 * rho * v**3 * s * cd_spec
        used = f.energy_used_j
        pl = book_ac.propulsion.payload_power_w
        e_spec = book.endurance_electric(used, eta_m, book_ac.propeller_efficiency, p_r_spec, pl)
        # the as-flown book with the thrust line's inclination to the path (alpha): only
        # T cos(alpha) balances the drag, and T sin(alpha) carries weight the wing does not
        eta_path, v_af, inclination = thrust_inclination_terms(f, eta, w, rho, s, cl, v)
        e_af = book.endurance_electric(used, eta_m, eta_path, p_r, pl)
        note = (f"as flown eta = {eta:.4f}, P_R = D V = {p_r:.2f} W (book polar {p_r_spec:.2f} W), "
                f"motor efficiency {eta_m:.3f}; energy drawn {used / WATT_HOUR:.2f} Wh of "
                f"{energy / WATT_HOUR:.2f} Wh usable"
                + (f", {pl:g} W of it to the avionics and payload ({pl * f.endurance_s / used:.1%} of the energy "
                   "drawn; E = energy / (P_R / (eta_m eta) + P_pl))" if pl > 0 else "")
                + f"{inclination}")
        return (
            CruiseRow("endurance", "s", f.endurance_s, float(e_spec), float(e_af), TOL_ELECTRIC_ENDURANCE,
                      note + spec_note, spec_tolerance),
            CruiseRow("range", "m", f.range_m, float(e_spec * v), float(e_af * v_af), TOL_ELECTRIC_ENDURANCE,
                      f"R = E V with V = sqrt(2 W / (rho S C_L)) = {v:.3f} m/s at the C_L and density flown (weight "
                      f"constant); as flown, sqrt(2 (W - T sin alpha) / (rho S C_L)) = {v_af:.3f} m/s{inclination}"
                      + spec_note, spec_tolerance),
            CruiseRow("battery energy used", "J", used, energy, f.battery_energy_j, TOL_BATTERY_ENERGY,
                      "the battery system's integral against the integral of drawn power (shaft power / motor "
                      "efficiency, plus the payload's); the spec column is the usable energy the leg was flown to"),
        )

    def _catalogue_cruise_rows(self, book_ac: BookAircraft, f: CruiseFigures, spec_note: str) -> tuple[CruiseRow, ...]:
        """A catalogue pack's leg: the book's ideal endurance and range (nominal energy, lossless
        motor, the spec's eta and polar) and Traub's with Peukert's effect, beside the flight; the
        as-flown book with the flown motor-and-controller efficiency, eta and drag power; every loss
        as its share of the pack's nominal energy, measured in the flight."""
        cat = book_ac.propulsion.catalogue
        assert cat is not None and f.charge_used_ah is not None and f.motor_shaft_energy_j is not None
        assert f.mean_drag_power_w is not None and f.energy_used_j is not None and f.chemical_energy_j is not None
        assert f.pack_heat_j is not None and f.motor_copper_loss_j is not None and f.motor_no_load_loss_j is not None
        assert f.mean_battery_current_a is not None and f.charge_integral_ah is not None
        nominal = book_ac.propulsion.usable_energy_j  # V_nom x C
        eta_spec, eta = book_ac.propeller_efficiency, f.propeller_efficiency
        cl, rho, w, s = f.cl_mean, f.density_kgm3, f.weight_start_n, book_ac.wing_area_m2
        v = float(book.stall_speed(w, rho, s, cl))  # eq. 3.5 at the C_L flown
        cd_spec = book.drag_coefficient(cl, book_ac.cd0, book_ac.aspect_ratio, book_ac.oswald_efficiency)
        p_r_spec = 0.5 * rho * v**3 * s * cd_spec
        p_r = f.mean_drag_power_w
        used = f.energy_used_j  # at the terminals
        pl = book_ac.propulsion.payload_power_w
        payload_j = pl * f.endurance_s  # the avionics' and payload's constant draw over the leg
        # motor and controller, as flown: the shaft's energy over what the terminals gave the motor
        eta_m = f.motor_shaft_energy_j / (used - payload_j) if used > payload_j else math.nan
        e_ideal = float(book.endurance_electric(nominal, 1.0, eta_spec, p_r_spec, pl))
        e_af = float(book.endurance_electric(used, eta_m, eta, p_r, pl))
        # Traub 2011: the current the book's power needs from the pack at its nominal voltage
        i_book = (p_r_spec / eta_spec + pl) / cat.voltage_v
        e_peukert = peukert_endurance_s(cat.capacity_ah, i_book, cat.peukert_n, cat.hour_rating_h)
        e_peukert_af = peukert_endurance_s(cat.capacity_ah, f.mean_battery_current_a, cat.peukert_n, cat.hour_rating_h)

        def share(x: float) -> str:
            return f"{100.0 * x / nominal:.1f} %"

        left = nominal * (1.0 - f.charge_used_ah / cat.capacity_ah)  # the charge the cut-off left in the pack
        sag = cat.voltage_v * f.charge_used_ah * HOUR - f.chemical_energy_j  # open-circuit voltage below nominal
        losses = (f"of the pack's nominal {nominal / WATT_HOUR:.1f} Wh ({cat.voltage_v:g} V x {cat.capacity_ah:g} A h) "
                  f"the flight left {share(left)} in the pack at the cut-off ({f.charge_used_ah:.3f} A h drawn, "
                  f"{f.end_voltage_v:.2f} V at the end), lost {share(sag)} to the open-circuit voltage's sag below "
                  f"nominal "
                  f"(negative: above it on average over the charge drawn), "
                  f"{share(f.pack_heat_j)} to the pack's I^2 R, {share(f.motor_copper_loss_j)} to the motor's I^2 R, "
                  f"{share(f.motor_no_load_loss_j)} to its no-load current, "
                  + (f"gave {share(payload_j)} to the avionics and payload ({pl:g} W), " if pl > 0 else "")
                  + f"and put {share(f.motor_shaft_energy_j)} on the shaft; the propeller at J = "
                  f"{f.advance_ratio_mean:.3f} gave eta {eta:.4f} (spec "
                  f"{eta_spec:.2f}), and the drag power was {p_r:.2f} W (book polar {p_r_spec:.2f} W)")
        limits = ""
        held = {"the motor's current": f.motor_limited_s, "the pack's current": f.pack_limited_s,
                "full duty": f.voltage_limited_s}
        if any(t for t in held.values()):
            limits = "; limits held: " + ", ".join(f"{k} {t:.0f} s" for k, t in held.items() if t)
        ideal = "nominal energy / (P_R / eta + P_pl)" if pl > 0 else "nominal energy x eta / P_R"
        af_note = (f"spec column: the book's ideal endurance, {ideal}, lossless motor and pack; "
                   f"as flown: energy at the terminals {used / WATT_HOUR:.2f} Wh x motor and controller "
                   f"{eta_m:.4f} x eta / P_R; " + losses + limits)
        peukert_note = (f"Traub (J. Aircraft 48(2), 2011): E = R_t^(1-n) (C / I)^n with n = {cat.peukert_n:.4f} (the "
                        f"pack's discharge model at 0.2 C and 1 C), R_t = {cat.hour_rating_h:g} h, C = "
                        f"{cat.capacity_ah:g} A h; spec column at the book's current {i_book:.3f} A (lossless motor), "
                        f"as flown at the mean current {f.mean_battery_current_a:.3f} A")
        if cat.pack is not None:
            i_mean = f.mean_battery_current_a
            peukert_ah = e_peukert_af / HOUR * i_mean
            model_ah = cat.pack.capacity_to_cutoff_ah(i_mean, cat.cutoff_v)
            peukert_note += (f"; at that current Peukert's law gives {peukert_ah:.3f} A h, the pack's discharge model "
                             f"at a constant current {model_ah:.3f} A h to the cut-off, and the flight drew "
                             f"{f.charge_used_ah:.3f} A h (its current rose as the voltage sagged at constant "
                             f"power)")
        return (
            CruiseRow("endurance", "s", f.endurance_s, e_ideal, e_af, TOL_ELECTRIC_ENDURANCE, af_note + spec_note),
            # information, not a check: Peukert's law is a two-constant fit of a pack's capacity against a
            # constant current, and the note shows by how much it differs from the pack flown
            CruiseRow("endurance (Peukert)", "s", f.endurance_s, e_peukert, e_peukert_af, 0.0, peukert_note,
                      checked=False),
            CruiseRow("range", "m", f.range_m, e_ideal * v, e_af * v, TOL_ELECTRIC_ENDURANCE,
                      f"R = E V with V = sqrt(2 W / (rho S C_L)) = {v:.3f} m/s at the C_L and density flown (weight "
                      f"constant)" + spec_note),
            CruiseRow("battery energy used", "J", used, nominal, f.battery_energy_j, TOL_BATTERY_ENERGY,
                      "the power system's integral of V_t I_b against the integral of the recorded power; the spec "
                      "column is the pack's nominal energy"),
            CruiseRow("battery charge used", "A h", f.charge_used_ah, cat.capacity_ah, f.charge_integral_ah,
                      TOL_BATTERY_ENERGY, "the power system's charge count against the integral of the recorded "
                      "battery current; the spec column is the pack's capacity"),
        )

    # ------------------------------------------------------------------ report

    def spec_rows(self, spec: AircraftSpec, num: Callable[[float], str]) -> list[tuple[str, str]]:
        p = spec.propulsion
        b = p.battery
        payload = [("payload power", f"{num(p.payload_power_w)} W from the pack beside the motor")] \
            if p.payload_power_w > 0 else []
        if p.motor is not None:
            m = p.motor
            return [*propeller_driven_rows(p, self.kind, num), *payload,
                    ("motor", f"K_v {num(m.kv_rpm_per_v)} rpm/V (K_t {num(m.kt_nm_per_a)} N m/A), I_n "
                              f"{num(m.no_load_current_a)} A, R {num(m.resistance_ohm)} ohm, "
                              f"max {num(m.max_current_a)} A"),
                    ("battery", f"{b.chemistry} {b.cells_series}S{b.cells_parallel}P, {num(b.voltage_v)} V, "
                                f"{num(b.capacity_ah)} A h ({num(b.energy_wh)} Wh), "
                                f"{num(b.internal_resistance_ohm)} ohm, "
                                f"{num(b.max_c_rate)} C, cut-off {num(b.cutoff_v)} V")]
        return [*propeller_driven_rows(p, self.kind, num), *payload,
                ("battery", f"{num(b.energy_wh)} Wh x {num(b.usable_fraction)} usable "
                            f"({num(b.usable_energy_j / WATT_HOUR)} Wh), "
                            f"{num(b.voltage_v)} V; motor efficiency {num(p.motor_efficiency)}")]

    def range_chart(self, cruise: FlightResult | None, book_ac: BookAircraft,
                    prediction: BookPrediction) -> RangeChart:
        """None: the Breguet chart is a fuel-burning aircraft's."""
        return RangeChart("", None, "not drawn for an electric aircraft: its weight does not change, so the "
                                    "Breguet range chart (fig. 4.4) does not apply")


#: The electric kind.
ELECTRIC = Electric()
