# yaml-language-server: $schema=schema/scenario.schema.json
# Day-to-day on `small`: the paper's two classes, N = 300 commuters for a CBD of 150 spaces (without
# incentives half search in vain), references the paper's 25 % and 35 % of N. Controllers designed by
# `ergopark tune scenarios/small.yaml --out scenarios/small.yaml --identify 8`: the paper's lag gains
# scaled by 100 / N (loop gain ~26) herded here as in the paper, between all and none of the suburbs.
name: small
description: The paper's loop on networks/small, one step per morning peak.
plant:
  type: sumo
  network: ../networks/small
  time_scale: day_to_day
  peak_duration_s: 3600
  profile: triangular
  day_end_s: 5400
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
