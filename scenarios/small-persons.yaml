# yaml-language-server: $schema=schema/scenario.schema.json
# small.yaml with park-and-ride as real trips: every commuter is a SUMO person who, once its car has
# parked, walks (and from a suburb rides the bus) to a destination in the CBD drawn once per run, so
# `compare` weighs person-hours door to door against CBD congestion. Controllers as tuned for small.yaml
# (the choice model is the same; the persons change what is measured, not what is chosen).
name: small-persons
description: small.yaml with park-and-ride as real trips (persons walk and ride the buses to the City).
plant:
  type: sumo
  network: ../networks/small
  time_scale: day_to_day
  peak_duration_s: 3600
  profile: triangular
  day_end_s: 7200                  # the last to park ride in about 30 min later
  persons: true
  # The network's service (buses.rou.xml): a bus every 600 s, 70 persons each. Cut the capacity to
  # see the buses fill (metric.denied_boardings).
  bus_lines: {L12: {period_s: 600, capacity: 70}, L21: {period_s: 600, capacity: 70}}
  # Without `chargers` every parked electric car charges, as SUMO's chargingStations do. Finite charge
  # points per suburb make the rest wait, first come, first served (metric.charger_occupancy,
  # metric.ev_queue):
  # chargers: {suburb1: 10, suburb2: 10}
  vehicle_types: {electric: commuter_electric, combustion: commuter_combustion}
  sumo_options: [--time-to-teleport, "300"]
city: city
# --- designed by ergopark tune ---
# Controllers designed by `ergopark tune` from the plant, identified from 8 probing days in SUMO (residual std 5.04 vehicles),
# for a stationary error spread of at most 1.2x the binomial floor.
# Each is pi[k] = pi* + 0.98 (pi[k-1] - pi*) + kappa e[k]: feedforward pi* (the incentive at
# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = 0.533.
#   suburb1: pi* = 5.098, J = 467.6 vehicles per unit (logit: 517.5), kappa = 0.001139; predicted error std 8.56 (floor 7.19, 1.19x)
#   suburb2: pi* = 5.986, J = 344.9 vehicles per unit (logit: 370.6), kappa = 0.001545; predicted error std 7.26 (floor 6.09, 1.19x)
# Linearised closed loop: stable, predicted spread 1.19 times the floor, settling ~8 steps.
# --- end of design ---
suburbs:
  - name: suburb1
    reference: 75
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00113941, feedforward: 5.09844}
    filter: {type: delay, steps: 1, initial: reference}
  - name: suburb2
    reference: 105
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00154454, feedforward: 5.98593}
    filter: {type: delay, steps: 1, initial: reference}
# What a city without feedback might offer: a constant incentive (`compare` runs every policy).
policies:
  - {name: fixed, type: fixed, incentive: {suburb1: 5, suburb2: 6}}
classes:
  - name: electric
    count: 60
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, suburb2: -66, city: -53.12}
  - name: combustion
    count: 240
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -51.5, suburb2: -61, city: -35}
ensemble: {runs: 2, steps: 10, seed: 1}
