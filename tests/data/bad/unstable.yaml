# One mistake: an unstable lag controller (beta = 1.5) without accept_unstable (line 7).
name: unstable
city: city
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: -0.01, beta: 1.5, kappa: 0.15}
    filter: {type: delay, steps: 1}
classes:
  - name: electric
    count: 20
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, city: -53.12}
