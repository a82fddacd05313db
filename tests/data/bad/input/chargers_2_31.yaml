# 2^31 chargers (an assert on the overflowed int).
name: zero_chargers
plant:
  type: sumo
  network: ../../../../networks/small
  chargers: {suburb1: 4, suburb2: 2147483648}
  vehicle_types: {electric: commuter_electric}
city: city
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 1}
  - name: suburb2
    reference: 25
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 1}
classes:
  - name: electric
    count: 100
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, suburb2: -66, city: -53.12}
