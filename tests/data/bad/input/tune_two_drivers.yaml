# Issue 26, class 8: two drivers: tune writes its design and says the linear predictions cannot hold.
# The paper's Section IV (park-and-charge/-ride), exactly: N = 100 drivers (20 electric, 80 combustion),
# two suburbs with lag controllers, one-step delay filters, 1000 runs x 1000 steps.
name: paper
description: >
  Satti et al., "A Feedback Control Framework for Incentivised Suburban Parking Utilisation and
  Urban Core Traffic Relief", Section IV.
plant: {type: abstract}
city: city
suburbs:
  - name: suburb1
    reference: 0.5
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 1}
  - name: suburb2
    reference: 0.5
    controller: {type: lag, alpha: -0.01, beta: 0.99, kappa: 0.2}
    filter: {type: delay, steps: 1}
classes:
  # utility: the paper's sums sum_k gamma_lk X_lk (travel time, parking fee, charging fee, bus fare,
  # bus frequency, chargers); the City's utility adds bias.
  - name: electric
    count: 1
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, suburb2: -66, city: -53.12}
  - name: combustion
    count: 1
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -51.5, suburb2: -61, city: -35}
ensemble: {runs: 1000, steps: 1000, seed: 1}
