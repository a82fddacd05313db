# yaml-language-server: $schema=schema/scenario.schema.json
# badhersfeld.yaml with park-and-ride as real trips: once its car has parked, every commuter is a SUMO
# person who walks (on the road lanes: the OSM net has no sidewalks) and rides the town's bus lines
# (networks/badhersfeld/buses.rou.xml, from OSM's route relations) to a destination in the old town.
# North-east has no bus stop within 500 m of its lots (the nearest is 870 m away, report.md).
# Controllers as tuned for badhersfeld.yaml (the persons change what is measured, not what is chosen).
name: badhersfeld-persons
description: badhersfeld.yaml with park-and-ride as real trips (persons walk and ride the town's buses).
plant:
  type: sumo
  network: ../networks/badhersfeld
  time_scale: day_to_day
  peak_duration_s: 3600
  profile: triangular
  day_end_s: 7200                  # the last to park walk or ride in within the next half hour
  persons: true
  vehicle_types: {electric: commuter_electric, combustion: commuter_combustion}
  search_limit_s: 900
  sumo_options: [--time-to-teleport, "300"]
city: city
# --- designed by ergopark tune ---
# Controllers designed by `ergopark tune` from the drivers' logit model,
# for a stationary error spread of at most 1.2x the binomial floor.
# Each is pi[k] = pi* + 0.98 (pi[k-1] - pi*) + kappa e[k]: feedforward pi* (the incentive at
# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = 0.476.
#   east: pi* = 5.039, J = 1875 vehicles per unit, kappa = 0.0002538; predicted error std 16.3 (floor 13.7, 1.19x)
#   northeast: pi* = 5.517, J = 401.2 vehicles per unit, kappa = 0.001186; predicted error std 7.53 (floor 6.33, 1.19x)
# Linearised closed loop: stable, predicted spread 1.19 times the floor, settling ~12 steps.
# --- end of design ---
suburbs:
  - name: east
    reference: 250
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.000253826, feedforward: 5.03932}
    filter: {type: delay, steps: 1, initial: reference}
  - name: northeast
    reference: 150
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00118621, feedforward: 5.51675}
    filter: {type: delay, steps: 1, initial: reference}
# What a city without feedback might offer: a constant incentive (`compare` runs every policy).
policies:
  - {name: fixed, type: fixed, incentive: auto}
classes:
  - name: electric
    count: 200
    bias: 35
    incentive_weight: 10
    utility: {east: -62.28, northeast: -66, city: -53.12}
  - name: combustion
    count: 800
    bias: 35
    incentive_weight: 10
    utility: {east: -51.5, northeast: -61, city: -35}
ensemble: {runs: 2, steps: 10, seed: 1}
