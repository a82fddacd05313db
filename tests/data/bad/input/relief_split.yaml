# A cbd_relief split summing to 1.4.
name: priced-in-chf
plant: {type: abstract}
city: {name: city, reference: 150}
currency: CHF
suburbs:
  - {name: north, reference: 120, controller: {type: lag, alpha: 0, beta: 0.995, kappa: 0.0045, feedforward: 1.02}, filter: {type: delay, steps: 1, initial: reference}}
  - {name: east, reference: 160, controller: {type: lag, alpha: 0, beta: 0.995, kappa: 0.0037, feedforward: 1.71}, filter: {type: delay, steps: 1, initial: reference}}
  - {name: south, reference: 60, controller: {type: lag, alpha: 0, beta: 0.995, kappa: 0.0077, feedforward: 1.58}, filter: {type: delay, steps: 1, initial: reference}}
classes:
  - {name: electric, count: 120, bias: 0, incentive_weight: 1.5, utility: {north: -4, east: -4.5, south: -5, city: -3}}
  - {name: combustion, count: 480, bias: 0, incentive_weight: 1, utility: {north: -5, east: -5.5, south: -6.5, city: -3}}
policies:
  - {name: relief, type: cbd_relief, split: {north: 0.7, east: 0.4, south: 0.3}, controller: auto}
ensemble: {runs: 4, steps: 100, seed: 1}
