# Published figures of the Aerosonde "Laima", first unmanned aircraft across the North Atlantic
# (Bell Island, Newfoundland 09:59 UTC 20 Aug 1998 -> Benbecula, Outer Hebrides 12:44 UTC 21 Aug),
# to check aircraft/aerosonde.yaml against. Schema and sources: README.md beside it.
# Verification levels as in c172.yaml: read / secondary / recalled.
# This was a real flight in real weather, not an ISA test point: moderate to heavy rain for 14-18 h,
# winds not published (the mean ground speed, 34 m/s, is above a typical Aerosonde cruise airspeed,
# so a tailwind helped), altitude commanded, airspeed schedule not published.
schema_version: 1
aircraft: aerosonde
title: Aerosonde Mk 1/2-class weather UAV, as flown across the Atlantic ("Laima", 1998)
source: "Aerosonde Robotic Aircraft Pty Ltd web site, 'Trans-Atlantic Crossing, 20-21 August, 1998' (archived Jan 2002)"
sources:
  - id: ara
    citation: "Aerosonde Robotic Aircraft Pty Ltd, 'Trans-Atlantic Crossing, 20-21 August, 1998', www.aerosonde.com/drawarticle/4"
    seen_via: "stored Wayback Machine copy, 10 Jan 2002"
  - id: mk2
    citation: "Aerosonde Robotic Aircraft Mark 2 specifications (Aerosonde home page), table 1 of T. Worthington, 'Aerosonde Robotic Aircraft: visit to Aerosonde, 9 September 1999', tomw.net.au/travel/ara"
    seen_via: "stored copy"
  - id: physicsworld
    citation: "Physics World news, 'Unmanned plane tries transatlantic record', 14 Aug 1998"
    seen_via: "stored copy"
  - id: museum
    citation: "The Museum of Flight, Seattle, 'Insitu Aerosonde Laima' exhibit page"
    seen_via: "stored copy"
  - id: bbc
    citation: "BBC News, 'Transatlantic record for pilotless plane', 21 Aug 1998"
    seen_via: "stored copy"
  - id: awst
    citation: "Aviation Week & Space Technology, news item on the final numbers for 'Laima' (Sep 1998; it refers back to AW&ST 27 Jul 1998, p. 13)"
    seen_via: "stored copy of an aviationweek.com archive listing (the item's text)"
  - id: flightintl
    citation: "Flight International, 'UAV breaks record with transatlantic crossing' (Aug/Sep 1998), flightglobal.com archive article 22697"
    seen_via: "stored copy (opening passage)"
  - id: sapere
    citation: "Sapere.it encyclopedia (De Agostini), entry 'Laima' (no source cited)"
    seen_via: "stored copy"
  - id: masters
    citation: "J. Masters, Weather Underground blog, 30 Apr 2008, reporting NOAA conference talks on the (later) Aerosonde"
    seen_via: "stored copy"
  - id: beard_mclain
    citation: "R. W. Beard and T. W. McLain, Small Unmanned Aircraft: Theory and Practice, Princeton University Press 2012, appendix E (Aerosonde parameters)"
    seen_via: "the appendix's numbers as reproduced in several public simulation repositories (e.g. shalabymhd/uav-simulator aerosonde.m)"

# Published inputs the spec must carry unmodified (tests compare them with aircraft/aerosonde.yaml).
published_inputs:
  - spec_key: wing.span_m
    value: 2.9
    unit: m
    published: "Weight, wing span 13-14 kg, 2.9 m"
    as_printed: {value: 2.9, unit: m}
    conversion: {method: direct}
    source: "mk2 table 1 (physicsworld: '3m wingspan'; beard_mclain: 2.8956 m)"
    verification: read
  - spec_key: wing.area_m2
    value: 0.55
    unit: m^2
    published: "S_wing = 0.55 m^2"
    as_printed: {value: 0.55, unit: m^2}
    conversion: {method: direct}
    source: "beard_mclain app. E"
    verification: secondary
  - spec_key: mass.gross_kg
    value: 13.1
    unit: kg
    published: "Each plane has a 3m wingspan and weighs 13.1 kg"
    as_printed: {value: 13.1, unit: kg}
    conversion: {method: direct}
    source: "physicsworld (mk2: 13-14 kg; LA Times 22 Aug 1998: 29 lb)"
    verification: read
  - spec_key: mass.fuel_kg
    value: 5.0
    unit: kg
    published: "landed with 1 kg. (2.2 lb.) of fuel remaining. Fuel burn for the 26.75-hr.-long flight from Nova Scotia to Scotland was 4 kg. (8.8 lb.)"
    as_printed: {value: 5.0, unit: kg}
    conversion: {method: derived, note: "fuel on board at take-off = 4 kg burned + 1 kg remaining (awst). ara's 'gallon and a half' (4.09 kg at an estimated 0.72 kg/L avgas) and flightintl's 'only 6 litres (2USgal) during the 26h crossing' agree with the 4 kg burn; bbc's 'less than 10 litres' and the LA Times' 'less than two gallons' with both"}
    source: "awst (ara, flightintl)"
    verification: read
  - spec_key: propulsion.max_power_w
    value: 1000
    unit: W
    published: "Engine 26 cc, Avgas 100LL, 1kw normally aspirated"
    as_printed: {value: 1, unit: kW}
    conversion: {method: direct}
    source: "mk2 table 1 (Laima was a Mk 1; its engine was a modified model engine of about 20 cc)"
    verification: read

figures:
  - quantity: endurance
    value: 96300.0
    unit: s
    published: "a flight of 3270 km in a time of 26 h 45 min"
    as_printed: {value: 26.75, unit: h}
    conversion: {method: direct}
    conditions: {altitude_m: 1680.0, isa: false, mass_kg: 13.1, fuel_kg: 5.0, fuel_burned_kg: 4.0, power: "autopilot cruise, schedule not published", flaps_deg: 0, wind: "not published; net tailwind likely", weather: "moderate to heavy rain 14-18 h", profile: "launched from a car roof rack under manual radio control, climb, 1,680 m cruise, descent to ~150 m, manual landing"}
    source: "ara (fuel: awst)"
    verification: read
    notes: "takeoff 09:59 UTC, landing 12:44 UTC; museum and bbc agree (26 h 45 min / 26 h). Block time, including climb and descent. Not an endurance to dry tanks: the aircraft landed with 1 kg of its 5 kg left (awst), so the figure is flown as 26.75 h on the 4 kg burned. Airspeed flown not published: sapere gives 80 km/h (22.2 m/s, no source), masters 60 mph (26.8 m/s) cruise for a later Aerosonde; with the 34 m/s mean ground speed either implies a mean tailwind of 7-12 m/s"

  - quantity: range
    value: 3270000.0
    unit: m
    published: "3270 Kilometres"
    as_printed: {value: 3270, unit: km}
    conversion: {method: direct}
    conditions: {altitude_m: 1680.0, isa: false, mass_kg: 13.1, fuel_kg: 5.0, fuel_burned_kg: 4.0, wind: "not published; net tailwind likely", weather: "real weather, see endurance", route: "way points slightly south of the great circle"}
    source: "ara"
    verification: read
    notes: "ground distance, not air distance: without the winds it cannot be compared with a still-air range"

  - quantity: mean_ground_speed
    value: 33.95638629283489
    unit: m/s
    airspeed_type: ground
    published: "travelled at an average speed of 76mph"
    as_printed: {value: 76, unit: mph}
    conversion: {method: derived, note: "3270 km / 26.75 h (bbc's rounded 76 mph is 33.98 m/s)"}
    conditions: {altitude_m: 1680.0, isa: false, mass_kg: 13.1, wind: "not published", weather: "real weather, see endurance"}
    source: "ara; bbc"
    verification: read

  - quantity: cruise_altitude
    value: 1680.0
    unit: m
    published: "Altitude was specified at 1680m, dropping to around 150m on approach"
    as_printed: {value: 1680, unit: m}
    conversion: {method: direct}
    conditions: {altitude_m: 1680.0, isa: false, mass_kg: 13.1, weather: "real weather, see endurance"}
    source: "ara (museum: 'about 5,000 feet (1,500 m)'; bbc: 1,800 m)"
    verification: read
