# One mistake: the class has no count.
name: missing_key
city: city
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 1}
classes:
  - name: electric
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, city: -53.12}
