# yaml-language-server: $schema=schema/scenario.schema.json
# Within-day control on `small`: one run is one morning; each suburb's controller updates every
# 5 minutes, and each commuter samples its destination at departure from the incentives then in force.
# Occupancy only accumulates over a morning and parked cars lag choices by the drive, so the authority
# feeds back what it can observe at decision time (`feedback: committed`): the commuters committed to
# the suburb so far, projected to the whole morning, against the end-of-morning reference. The
# controllers were designed by `ergopark tune scenarios/small-within-day.yaml --out <this file>`
# (feedforward pi* plus gentle feedback); the incentives stay limited to [0, 8] with anti-windup.
name: small-within-day
description: Tuned controllers updating every 300 s during one morning peak on networks/small.
plant:
  type: sumo
  network: ../networks/small
  time_scale: within_day
  control_period_s: 300
  feedback: committed
  peak_duration_s: 3600
  profile: triangular
  day_end_s: 5400
  vehicle_types: {electric: commuter_electric, combustion: commuter_combustion}
  sumo_options: [--time-to-teleport, "300"]
city: city
# --- designed by ergopark tune ---
# Controllers designed by `ergopark tune` from the drivers' logit model,
# for a stationary error spread of at most 1.2x the binomial floor.
# Each is pi[k] = pi* + 0.98 (pi[k-1] - pi*) + kappa e[k]: feedforward pi* (the incentive at
# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = 0.513.
#   suburb1: pi* = 5.103, J = 517.5 vehicles per unit, kappa = 0.0009915; predicted error std 8.53 (floor 7.19, 1.19x)
#   suburb2: pi* = 6.003, J = 370.6 vehicles per unit, kappa = 0.001385; predicted error std 7.22 (floor 6.09, 1.19x)
# Linearised closed loop: stable, predicted spread 1.19 times the floor, settling ~9 steps.
# --- end of design ---
suburbs:
  # References are the occupancy wanted at the end of the morning; the controllers see the previous
  # period's projection (one-step delay).
  - name: suburb1
    reference: 75
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.000991483, feedforward: 5.10259}
    filter: {type: delay, steps: 1, initial: reference}
    incentive_limits: {min: 0, max: 8}
  - name: suburb2
    reference: 105
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00138469, feedforward: 6.00259}
    filter: {type: delay, steps: 1, initial: reference}
    incentive_limits: {min: 0, max: 8}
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
ensemble: {runs: 3, seed: 1}
