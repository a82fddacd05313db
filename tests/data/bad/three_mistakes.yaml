# Three mistakes, reported together: negative reference (line 6), filter steps 0 (line 8), count 0 (line 11).
name: three_mistakes
city: city
suburbs:
  - name: suburb1
    reference: -5
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 0}
classes:
  - name: electric
    count: 0
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, city: -53.12}
