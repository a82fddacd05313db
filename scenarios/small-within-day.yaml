# Within-day control on `small`: one run is one morning; each suburb's controller updates every
# 5 minutes, and each commuter samples its destination at departure from the incentives then in force.
# Within a day occupancy only accumulates, so the incentives are limited to [0, 8] with anti-windup.
name: small-within-day
description: The paper's controllers updating every 300 s during one morning peak on networks/small.
plant:
  type: sumo
  network: ../networks/small
  time_scale: within_day
  control_period_s: 300
  peak_duration_s: 3600
  profile: triangular
  day_end_s: 5400
  vehicle_types: {electric: commuter_electric, combustion: commuter_combustion}
  sumo_options: [--time-to-teleport, "300"]
city: city
suburbs:
  # References are the occupancy wanted at each update, reached as the morning fills the suburbs;
  # the controllers see the occupancy of the previous period (one-step delay).
  - name: suburb1
    reference: 75
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 1}
    incentive_limits: {min: 0, max: 8}
  - name: suburb2
    reference: 105
    controller: {type: lag, alpha: -0.01, beta: 0.99, kappa: 0.2}
    filter: {type: delay, steps: 1}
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
