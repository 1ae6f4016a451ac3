# Sentinel (150 kg piston): climb, a measured cruise leg, a power-off glide and the stall, in one
# flight. Run with `uavflight test scripts/`, `pytest scripts/` or `uavflight report` on this file.
# Tolerances are those of uavflight.compare for the same quantity, each for the physical reason
# given beside it; bands are the autopilot's design behaviour with room to spare.
description: climb 300 to 600 m at 31 m/s, level off, a 120 s cruise leg at 37 m/s, glide to 400 m, stall
aircraft: ../aircraft/sentinel.yaml
initial: {altitude_m: 300, tas_mps: 31}
segments:
  - trim: {hold_s: 5}
  - climb: {to_altitude_m: 600, tas_mps: 31}
  # the speed change from the climb settles here, so the measured leg below is steady (Breguet
  # assumes T = D and L = W: an accelerating leg would put kinetic energy into the fuel burnt)
  - cruise: {name: level-off, time_s: 60, tas_mps: 37}
  - cruise: {time_s: 120, tas_mps: 37}
  - glide: {to_altitude_m: 400}
  # 14 CFR 23.201 enters the stall from trimmed flight: level off (engine restarted) at the glide's
  # speed, about 1.3 V_S, then slow at 0.9 kt/s
  - trim: {name: stall-entry, hold_s: 5}
  - stall: {}
checks:
  # 3 %: the book's time-to-climb integral (eq. 4.6 over altitude) takes the level-flight polar and
  # all of the thrust along the path, -0.3 to -1.7 % apart as measured, and this climb starts
  # from level flight, pitching up in its first seconds
  - {quantity: time_to_climb_s, segment: climb, within_percent_of_book: 3}
  # 2 %: compare's climb tolerance; the as-flown book takes the C_L and T cos(alpha) flown
  - {quantity: rate_of_climb_mps, segment: climb, at: {altitude_m: 450}, within_percent_of_book: 2}
  # altitude hold on elevator, airspeed on throttle: a steady leg stays within a metre
  - {quantity: altitude_m, segment: cruise, between: [595, 605]}
  - {quantity: tas_mps, segment: cruise, between: [36.5, 37.5]}
  # 1 %: Breguet (eq. 4.12) with the as-flown averages of eta, c and L/D over a quasi-steady leg
  - {quantity: range_m, segment: cruise, within_percent_of_book: 1}
  - {quantity: fuel_used_kg, segment: cruise, within_percent_of_book: 1}
  # 1.5 %: as range, plus the averaging of the speed
  - {quantity: endurance_s, segment: cruise, within_percent_of_book: 1.5}
  # 2 %: elevator trim drag and the path angle (L = W cos gamma) are outside the book's polar
  - {quantity: glide_ratio, segment: glide, within_percent_of_book: 2}
  - {quantity: sink_rate_mps, segment: glide, within_percent_of_book: 2}
  # 1 %: C_L at the stall is the table's peak; only the slow dynamic entry adds to it
  - {quantity: stall_speed_mps, segment: stall, within_percent_of_book: 1}
  # 14 CFR 23.201(b) allows an entry of at most 1 kt/s (0.514 m/s^2); the autopilot's entry aims
  # at 0.9 kt/s, and the wing sinking below the commanded path near the stall slows it further
  - {quantity: deceleration_mps2, segment: stall, at_most: 0.514}
  # the 1-g stall speed at 500 m is 23.5 m/s: a trim at 20 m/s must say why it cannot be made
  - {quantity: trim, at: {altitude_m: 500, tas_mps: 20}, expect: beyond_stall}
