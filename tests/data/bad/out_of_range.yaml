# One mistake: a class with no drivers (line 11).
name: out_of_range
city: city
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 1}
classes:
  - name: electric
    count: 0
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, city: -53.12}
