# A band rule starting outside its limits.
name: priced-in-chf
plant: {type: abstract}
city: city
currency: CHF
suburbs:
  - {name: north, reference: 120, controller: {type: lag, alpha: 0, beta: 0.995, kappa: 0.0045, feedforward: 1.02}, filter: {type: delay, steps: 1, initial: reference}}
  - {name: east, reference: 160, controller: {type: lag, alpha: 0, beta: 0.995, kappa: 0.0037, feedforward: 1.71}, filter: {type: delay, steps: 1, initial: reference}}
  - {name: south, reference: 60, controller: {type: lag, alpha: 0, beta: 0.995, kappa: 0.0077, feedforward: 1.58}, filter: {type: delay, steps: 1, initial: reference}}
classes:
  - {name: electric, count: 120, bias: 0, incentive_weight: 1.5, utility: {north: -4, east: -4.5, south: -5, city: -3}}
  - {name: combustion, count: 480, bias: 0, incentive_weight: 1, utility: {north: -5, east: -5.5, south: -6.5, city: -3}}
policies:
  - {name: banded, type: band, band: 0.1, step: 0.05, limits: {min: 0, max: 10}, initial: 50}
ensemble: {runs: 4, steps: 100, seed: 1}
