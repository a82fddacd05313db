# yaml-language-server: $schema=../../scenarios/schema/scenario.schema.json
# paper-tuned.yaml with a bus fare rise of 1 for combustion cars at both suburbs from step 300 (utility
# weight -1.444 per unit of fare), and the policies to compare it under (tests/cli: compare).
name: fare-rise
description: >
  Satti et al., "A Feedback Control Framework for Incentivised Suburban Parking Utilisation and
  Urban Core Traffic Relief", Section IV.
plant: {type: abstract}
city: city
# --- designed by ergopark tune ---
# Controllers designed by `ergopark tune` from the drivers' logit model,
# for a stationary error spread of at most 1.2x the binomial floor.
# Each is pi[k] = pi* + 0.98 (pi[k-1] - pi*) + kappa e[k]: feedforward pi* (the incentive at
# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = 0.513.
#   suburb1: pi* = 5.103, J = 172.5 vehicles per unit, kappa = 0.002974; predicted error std 4.92 (floor 4.15, 1.19x)
#   suburb2: pi* = 6.003, J = 123.5 vehicles per unit, kappa = 0.004154; predicted error std 4.17 (floor 3.51, 1.19x)
# Linearised closed loop: stable, predicted spread 1.19 times the floor, settling ~9 steps.
# --- end of design ---
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00297445, feedforward: 5.10259}
    filter: {type: delay, steps: 1, initial: reference}
  - name: suburb2
    reference: 35
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00415407, feedforward: 6.00259}
    filter: {type: delay, steps: 1, initial: reference}
classes:
  # utility: the paper's sums sum_k gamma_lk X_lk (travel time, parking fee, charging fee, bus fare,
  # bus frequency, chargers); the City's utility adds bias.
  - name: electric
    count: 20
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, suburb2: -66, city: -53.12}
  - name: combustion
    count: 80
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -51.5, suburb2: -61, city: -35}
ensemble: {runs: 1000, steps: 1000, seed: 1}
policies:
  - {name: fixed, type: fixed, incentive: auto}
  - {name: band, type: band, band: 0.1, step: 0.05, every: 1}
events:
  - step: 300
    classes: {combustion: {utility: {suburb1: -52.944, suburb2: -62.444}}}   # bus fare +1 (weight -1.444)
