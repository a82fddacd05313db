# yaml-language-server: $schema=schema/scenario.schema.json
# Three park-and-ride suburbs around one City, 600 commuters in two classes: a scenario on which to see
# what feedback does when the drivers' model is wrong (docs/studies.md, "Why the paper's gains herd, and what
# `ergopark tune` does"). Its controllers are designed by `ergopark tune scenarios/three-suburbs.yaml
# --out scenarios/three-suburbs.yaml`.
name: three-suburbs
description: >
  Three suburbs with park-and-ride around one City, 600 commuters (120 electric, 480 combustion).
plant: {type: abstract}
city: city
# --- designed by ergopark tune ---
# Controllers designed by `ergopark tune` from the drivers' logit model,
# for a stationary error spread of at most 1.2x the binomial floor and at most 2 % of a model error left in any direction.
# Each is pi[k] = pi* + 0.995497 (pi[k-1] - pi*) + kappa e[k]: feedforward pi* (the incentive at
# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = 0.476.
#   north: pi* = 1.019, J = 106.7 vehicles per unit, kappa = 0.004459; predicted error std 11.5 (floor 9.79, 1.18x)
#   east: pi* = 1.712, J = 128.7 vehicles per unit, kappa = 0.003698; predicted error std 12.6 (floor 10.7, 1.18x)
#   south: pi* = 1.576, J = 62.12 vehicles per unit, kappa = 0.00766; predicted error std 8.44 (floor 7.24, 1.17x)
# Linearised closed loop: stable, predicted spread 1.18 times the floor, settling ~15 steps.
# Model error (occupancy minus reference at rest, linearised; a model wrong by 1.5 util): the loop leaves at most 2 % of any model error
#   the City liked 1.5 more by every class: feedforward alone -67.7 / -86.9 / -30.7; this loop -1.3 / -1.6 / -0.76
#   north liked 1.5 less by every class: feedforward alone -88.2 / 30.5 / 11.8; this loop -0.84 / -0.021 / -0.015
#   east liked 1.5 less by every class: feedforward alone 33.5 / -114 / 19.3; this loop -0.011 / -1.1 / -0.014
#   south liked 1.5 less by every class: feedforward alone 11 / 16.1 / -45.1; this loop -0.0055 / -0.0096 / -0.43
# --- end of design ---
suburbs:
  - {name: north, reference: 120, controller: {type: lag, alpha: 0, beta: 0.995497, kappa: 0.00445915, feedforward: 1.01903}, filter: {type: delay, steps: 1, initial: reference}}
  - {name: east, reference: 160, controller: {type: lag, alpha: 0, beta: 0.995497, kappa: 0.00369841, feedforward: 1.7117}, filter: {type: delay, steps: 1, initial: reference}}
  - {name: south, reference: 60, controller: {type: lag, alpha: 0, beta: 0.995497, kappa: 0.00766041, feedforward: 1.57608}, filter: {type: delay, steps: 1, initial: reference}}
classes:
  # utility: sum_k gamma_lk X_lk per location (travel time, fees, bus fare and frequency), in utils.
  - name: electric
    count: 120
    bias: 0
    incentive_weight: 1.5
    utility: {north: -4, east: -4.5, south: -5, city: -3}
  - name: combustion
    count: 480
    bias: 0
    incentive_weight: 1
    utility: {north: -5, east: -5.5, south: -6.5, city: -3}
ensemble: {runs: 200, steps: 600, seed: 1}
