# Aerosonde (13 kg piston): a cruise leg flown until 99.9 % of the fuel remains (the start of the
# Atlantic crossing's fuel curve), an elevator doublet, a throttle step, a glide and the stall,
# then a re-trim after the stall and a short cruise.
description: cruise to a 99.9 % fuel reserve, doublet, throttle step, glide, stall, re-trim
aircraft: ../aircraft/aerosonde.yaml
initial: {altitude_m: 500, tas_mps: 20}
segments:
  - trim: {hold_s: 5}
  - cruise: {name: level-off, time_s: 30}
  - cruise: {reserve_fraction: 0.999}
  - elevator_doublet: {amplitude_deg: -3, duration_s: 1, hold_s: 8}
  - throttle_step: {to: 0.3, duration_s: 20}
  - glide: {to_altitude_m: 350}
  # the stall is entered from trimmed level flight (14 CFR 23.201), here at 1.3 V_S
  - trim: {name: stall-entry, tas_mps: 23.5, hold_s: 5}
  - stall: {}
  # after a stall the flight goes on from a new trim
  - trim: {name: retrim, altitude_m: 400, tas_mps: 20, hold_s: 10}
  - cruise: {name: cruise-2, distance_m: 1000}
checks:
  # 1 %: Breguet with the as-flown averages of eta, c and L/D over a quasi-steady leg
  - {quantity: fuel_used_kg, segment: cruise, within_percent_of_book: 1}
  - {quantity: range_m, segment: cruise, within_percent_of_book: 1}
  # 5 %: the book with the spec's eta and c, held where the propeller runs near its design point
  - {quantity: range_m, segment: cruise, within_percent_of_book: 5, book: spec}
  # nose up first (trailing edge up, -3 deg): the speed drops but stays clear of the 18 m/s stall
  - {quantity: tas_mps, segment: elevator_doublet, at_least: 18.2}
  # 2 %: elevator trim drag and the path angle are outside the book's polar
  - {quantity: glide_ratio, segment: glide, within_percent_of_book: 2}
  # 1 %: the table's C_Lmax, reached slowly
  - {quantity: stall_speed_mps, segment: stall, within_percent_of_book: 1}
  # the handbook's stall speed (14 CFR 23.49), the minimum reached: the 1-g speed at the generated
  # C_Lmax 1.185 is 17.94 m/s EAS at 13.1 kg (eq. 3.5: sqrt(2 x 128.5 N / (1.225 x 0.55 x 1.185))),
  # and the load factor falls below 1 at the C_L peak of a slowing entry, so the minimum is below
  # it; n >= 0.9 (0.96 on the bundled aircraft) keeps it above sqrt(0.9) x 17.94 = 17.0 m/s
  - {quantity: minimum_eas_mps, segment: stall, between: [17.0, 17.94]}
  - {quantity: altitude_m, segment: retrim, between: [399, 401]}
  - {quantity: fuel_used_kg, segment: cruise-2, at_most: 0.01}
