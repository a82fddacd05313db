# A network folder two of whose homes cannot reach the parking areas by car (c leads nowhere, d is a
# footpath): check names every such home at once, before a run would stop at the first.
name: unreachable_network
plant:
  type: sumo
  network: unreachable_network
  vehicle_types: {combustion: commuter_combustion}
city: city
suburbs:
  - {name: suburb1, reference: 50, controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.001, feedforward: 5}, filter: {type: delay, steps: 1}}
classes:
  - {name: combustion, count: 100, bias: 35, incentive_weight: 10, utility: {suburb1: -51.5, city: -35}}
