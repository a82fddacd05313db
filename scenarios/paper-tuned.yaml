# yaml-language-server: $schema=schema/scenario.schema.json
# The paper's Section IV with controllers designed by `ergopark tune scenarios/paper.yaml --out
# scenarios/paper-tuned.yaml`: everything else is paper.yaml's. The paper's gains give a loop gain of
# ~26 and a herding invariant measure (+-40 vehicles per step); these hold the references within
# 1.2x the binomial floor (see docs/studies.md, "Why the paper's gains herd").
name: paper-tuned
description: >
  Satti et al., "A Feedback Control Framework for Incentivised Suburban Parking Utilisation and
  Urban Core Traffic Relief", Section IV.
plant: {type: abstract}
city: city
# --- designed by ergopark tune ---
# Controllers designed by `ergopark tune` from the drivers' logit model,
# for a stationary error spread of at most 1.2x the binomial floor and at most 2 % of a model error left in any direction.
# Each is pi[k] = pi* + 0.992737 (pi[k-1] - pi*) + kappa e[k]: feedforward pi* (the incentive at
# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = 0.533.
#   suburb1: pi* = 5.103, J = 172.5 vehicles per unit, kappa = 0.003089; predicted error std 4.97 (floor 4.15, 1.20x)
#   suburb2: pi* = 6.003, J = 123.5 vehicles per unit, kappa = 0.004313; predicted error std 4.21 (floor 3.51, 1.20x)
# Linearised closed loop: stable, predicted spread 1.20 times the floor, settling ~9 steps.
# Model error (occupancy minus reference at rest, linearised; a model wrong by 1 util): the loop leaves at most 2 % of any model error
#   the City liked 1 more by every class: feedforward alone -11.5 / -6.98; this loop -0.21 / -0.15
#   suburb1 liked 1 less by every class: feedforward alone -13.6 / 3.76; this loop -0.18 / 0.0006
#   suburb2 liked 1 less by every class: feedforward alone 3.55 / -8.97; this loop 0.0016 / -0.12
# --- end of design ---
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: 0, beta: 0.992737, kappa: 0.00308857, feedforward: 5.10259}
    filter: {type: delay, steps: 1, initial: reference}
  - name: suburb2
    reference: 35
    controller: {type: lag, alpha: 0, beta: 0.992737, kappa: 0.00431345, feedforward: 6.00259}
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
