# One mistake: an unknown key (a misspelt optional key) in the first suburb, line 8.
name: unknown_key
city: city
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    capacty: 50
    filter: {type: delay, steps: 1}
classes:
  - name: electric
    count: 20
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, city: -53.12}
