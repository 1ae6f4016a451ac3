"""Scripted flight tests: a YAML test card flown in one JSBSim session, its checks, their verdicts.

A script names an aircraft spec, an initial condition, an ordered list of segments and the
checks to make on what was flown. Every key names its unit; values are SI (angles ``_deg``).

.. code-block:: yaml

    name: sentinel-climb-cruise        # optional, default the file name: letters, digits, - and _
    description: climb, cruise leg and glide
    aircraft: ../aircraft/sentinel.yaml  # the spec, relative to this file
    initial: {altitude_m: 300, tas_mps: 31}   # optional gamma_deg (default 0)
    sample_s: 0.1                      # optional: recording interval [s] (default 0.1)
    segments:
      - trim: {hold_s: 5}
      - climb: {to_altitude_m: 600, tas_mps: 31}
      - cruise: {time_s: 60, tas_mps: 36}
      - glide: {to_altitude_m: 400}
    checks:
      - {quantity: time_to_climb_s, segment: climb, within_percent_of_book: 2}
      - {quantity: altitude_m, segment: cruise, after_s: 20, between: [595, 610]}
      - {quantity: trim, at: {altitude_m: 500, tas_mps: 20}, expect: beyond_stall}

**Segments** (each a one-key mapping: the kind, then its parameters; every kind takes an optional
``name``, default the kind, numbered from the second: ``cruise``, ``cruise-2``):

``trim``
    ``altitude_m``, ``tas_mps`` (default: the current ones), ``gamma_deg`` (default 0),
    ``hold_s`` (default 5). JSBSim's trim at the condition, then held for ``hold_s`` (altitude with
    elevator and airspeed with throttle; a non-zero path angle holds airspeed with elevator at the
    trimmed throttle). The flight always starts trimmed at ``initial``; a first ``trim`` without
    an altitude or airspeed is that trim. Later in the flight a trim re-initialises position,
    speed and attitude (JSBSim trims from an initial condition); fuel and battery energy carry on.
``climb``
    ``to_altitude_m``; ``tas_mps`` (default: the current airspeed), ``max_time_s`` (1800). Full
    throttle, airspeed held with elevator.
``cruise``
    One end: ``time_s``, ``distance_m`` (ground distance) or ``reserve_fraction`` (until the fuel
    or battery energy is down to that fraction of the usable); and ``cl`` or ``tas_mps`` (default:
    the (L/D)max lift coefficient, capped at 0.9 C_Lmax); ``max_time_s``. Altitude held with
    elevator, airspeed (or the speed for the lift coefficient at the current weight) with throttle.
``loiter``
    As cruise, at the book's endurance lift coefficient (C_Di = 3 C_D0, capped at 0.9 C_Lmax).
``glide``
    ``to_altitude_m``; ``tas_mps`` (default: the (L/D)max speed at the start altitude),
    ``max_time_s`` (1800). Engine stopped (electric: unpowered), airspeed held with elevator.
``stall``
    ``max_time_s`` (180). The certification entry (14 CFR 23.201), as :func:`~uavflight.maneuvers.stall`
    flies it: the throttle closes over 10 s and the altitude hold flies the gentle descent that
    slows the aircraft at 0.9 kt/s, until 3 s after alpha passes the stall angle (or 3 deg past
    it). Losing 250 m first ends it with ``stall_not_reached``. It follows a ``trim`` (near
    1.3 V_S: the attitude loop is proportional, so it reaches only so far in alpha from the last
    trim), and only a ``trim`` may follow.
``elevator_doublet``
    ``amplitude_deg`` (elevator deflection; positive: trailing edge down first), ``duration_s``
    (both halves), ``hold_s`` (free response after it, default 5). Stick and throttle frozen at
    their values when it starts, the pitch autopilot off, wings held level.
``throttle_step``
    ``to`` (throttle 0-1), ``duration_s``, ``pitch_hold`` (``altitude``, default, or
    ``airspeed``).

**Checks**: ``quantity``, where (``segment`` and/or ``at``) and one criterion:
``within_percent_of_book: P`` (optional ``book: as_flown`` (default) or ``spec``, the two
columns of :mod:`uavflight.compare`), ``between: [lo, hi]``, ``at_least: x`` or ``at_most: x``,
in the quantity's unit. Optional ``name``. See :data:`QUANTITIES` for each quantity's unit,
where it is measured and whether the book predicts it. ``altitude_m`` and ``tas_mps`` are bands:
every sample of the segment (after ``after_s``) must meet the criterion. ``trim`` takes
``expect`` (a trim status, default ``ok``) instead of a criterion.

Running a script (:func:`run_script`) generates the aircraft, flies every segment in one JSBSim
session with the in-JSBSim autopilot (:mod:`uavflight.jsbsim_xml.autopilot`), each segment's end
tested after every step, and returns a :class:`ScriptRun` with one :class:`CheckResult` per check.
The flight is planned first (:func:`plan_flight`) as the properties each segment sets and the tests
that end it; :func:`export_jsbsim_script` writes the same plan as a JSBSim ``<runscript>``.

The package, one module per stage, each importing only earlier ones: :mod:`.language` (the
dataclasses), :mod:`.parse` (validation and loading), :mod:`.plan`, :mod:`.fly`, :mod:`.checks`,
:mod:`.run`, :mod:`.verdicts` (terminal lines, JUnit XML) and :mod:`.export` (plain JSBSim).
"""

from .checks import CheckResult, evaluate_checks
from .export import ExportedScript, export_jsbsim_script, script_events
from .fly import fly_plan, segment_figures
from .language import (
    CRITERIA,
    QUANTITIES,
    SEGMENT_KINDS,
    Check,
    ClimbSegment,
    Conditions,
    Criterion,
    CruiseSegment,
    ElevatorDoublet,
    FlightTestScript,
    GlideSegment,
    InitialCondition,
    StallSegment,
    ThrottleStep,
    TrimSegment,
)
from .parse import is_flight_test_script, load_script, parse_script
from .plan import FlightPlan, plan_flight
from .run import ScriptOutcome, ScriptRun, collect_scripts, run_script, run_script_file, run_scripts
from .verdicts import format_check, format_outcome, junit_xml

__all__ = [
    "CRITERIA",
    "QUANTITIES",
    "SEGMENT_KINDS",
    "Check",
    "CheckResult",
    "ClimbSegment",
    "Conditions",
    "Criterion",
    "CruiseSegment",
    "ElevatorDoublet",
    "ExportedScript",
    "FlightPlan",
    "FlightTestScript",
    "GlideSegment",
    "InitialCondition",
    "ScriptOutcome",
    "ScriptRun",
    "StallSegment",
    "ThrottleStep",
    "TrimSegment",
    "collect_scripts",
    "evaluate_checks",
    "export_jsbsim_script",
    "fly_plan",
    "format_check",
    "format_outcome",
    "is_flight_test_script",
    "junit_xml",
    "load_script",
    "parse_script",
    "plan_flight",
    "run_script",
    "run_script_file",
    "run_scripts",
    "script_events",
    "segment_figures",
]
