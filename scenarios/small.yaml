# Day-to-day closed loop on the `small` network: the paper's two classes and lag controllers, with
# N = 300 commuters for a CBD of 150 spaces, so without incentives half the commuters search in vain.
# References scaled from the paper's 25 % and 35 % of N, and the gains kappa by 100 / N, so the loop
# gain (drivers moved per unit of error) is the paper's.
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
  fixed_incentive: {suburb1: 5, suburb2: 6}
  sumo_options: [--time-to-teleport, "300"]
city: city
suburbs:
  - name: suburb1
    reference: 75
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.05}
    filter: {type: delay, steps: 1}
  - name: suburb2
    reference: 105
    controller: {type: lag, alpha: -0.01, beta: 0.99, kappa: 0.0667}
    filter: {type: delay, steps: 1}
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
