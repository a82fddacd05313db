# yaml-language-server: $schema=schema/scenario.schema.json
# Day-to-day on the `city` network: 3000 commuters (20 % electric), a 5x5 CBD grid with 2400 spaces,
# four suburbs with 800 park-and-ride spaces each. Suburbs 3 and 4 mirror suburbs 1 and 2 across
# the city; references ask for 1700 commuters in the suburbs. A commuter who has searched 15 minutes
# past its full chosen area gives up and leaves the network (counted in failed_parkings). Controllers
# designed by `ergopark tune scenarios/city.yaml --out scenarios/city.yaml --identify 8` (the paper's
# gains, loop gain ~55 here, sent all 3000 commuters to one suburb on the first closed-loop day).
name: city
description: The paper's loop scaled to networks/city, one step per morning peak.
plant:
  type: sumo
  network: ../networks/city
  time_scale: day_to_day
  peak_duration_s: 5400
  profile: triangular
  day_end_s: 7200
  vehicle_types: {electric: commuter_electric, combustion: commuter_combustion}
  search_limit_s: 900
  sumo_options: [--time-to-teleport, "300"]
city: city
# --- designed by ergopark tune ---
# Controllers designed by `ergopark tune` from the plant, identified from 8 probing days in SUMO (residual std 12.3 vehicles),
# for a stationary error spread of at most 1.2x the binomial floor.
# Each is pi[k] = pi* + 0.98 (pi[k-1] - pi*) + kappa e[k]: feedforward pi* (the incentive at
# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = 0.409.
#   suburb1: pi* = 5.045, J = 3576 vehicles per unit (logit: 3671), kappa = 0.0001145; predicted error std 21.8 (floor 19.2, 1.14x)
#   suburb2: pi* = 5.846, J = 2678 vehicles per unit (logit: 2494), kappa = 0.0001528; predicted error std 18.9 (floor 15.8, 1.19x)
#   suburb3: pi* = 5.045, J = 3002 vehicles per unit (logit: 3671), kappa = 0.0001364; predicted error std 21.6 (floor 19.2, 1.13x)
#   suburb4: pi* = 5.845, J = 2994 vehicles per unit (logit: 2494), kappa = 0.0001367; predicted error std 18.6 (floor 15.8, 1.18x)
# Linearised closed loop: stable, predicted spread 1.19 times the floor, settling ~19 steps.
# --- end of design ---
suburbs:
  - name: suburb1
    reference: 450
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00011446, feedforward: 5.04515}
    filter: {type: delay, steps: 1, initial: reference}
  - name: suburb2
    reference: 400
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.000152847, feedforward: 5.84565}
    filter: {type: delay, steps: 1, initial: reference}
  - name: suburb3
    reference: 450
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.000136378, feedforward: 5.04472}
    filter: {type: delay, steps: 1, initial: reference}
  - name: suburb4
    reference: 400
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.000136723, feedforward: 5.84502}
    filter: {type: delay, steps: 1, initial: reference}
# What a city without feedback might offer: a constant incentive (`compare` runs every policy).
policies:
  - {name: fixed, type: fixed, incentive: {suburb1: 5, suburb2: 6, suburb3: 5, suburb4: 6}}
classes:
  - name: electric
    count: 600
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, suburb2: -66, suburb3: -62.28, suburb4: -66, city: -53.12}
  - name: combustion
    count: 2400
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -51.5, suburb2: -61, suburb3: -51.5, suburb4: -61, city: -35}
ensemble: {runs: 2, steps: 10, seed: 1}
