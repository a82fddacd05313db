# Day-to-day on the `city` network: 3000 commuters (20 % electric), a 5x5 CBD grid with 2400 spaces,
# four suburbs with 800 park-and-ride spaces each. Suburbs 3 and 4 mirror suburbs 1 and 2 across
# the city; references ask for 1700 commuters in the suburbs. A commuter who has searched 15 minutes
# past its full chosen area gives up and leaves the network (counted in failed_parkings).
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
  fixed_incentive: {suburb1: 5, suburb2: 6, suburb3: 5, suburb4: 6}
  search_limit_s: 900
  sumo_options: [--time-to-teleport, "300"]
city: city
suburbs:
  - name: suburb1
    reference: 450
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.015}
    filter: {type: delay, steps: 1}
  - name: suburb2
    reference: 400
    controller: {type: lag, alpha: -0.01, beta: 0.99, kappa: 0.02}
    filter: {type: delay, steps: 1}
  - name: suburb3
    reference: 450
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.015}
    filter: {type: delay, steps: 1}
  - name: suburb4
    reference: 400
    controller: {type: lag, alpha: -0.01, beta: 0.99, kappa: 0.02}
    filter: {type: delay, steps: 1}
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
