# One mistake: the reference is not a number (line 6).
name: wrong_type
city: city
suburbs:
  - name: suburb1
    reference: lots
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 1}
classes:
  - name: electric
    count: 20
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, city: -53.12}
