# A network folder whose rerouters send searchers out of their location (the City's to the suburbs, a
# suburb's to the City): each such rerouter is refused at once, naming the file, rerouter and area.
name: leaky_network
plant:
  type: sumo
  network: leaky_network
  vehicle_types: {combustion: commuter_combustion}
city: city
suburbs:
  - {name: suburb1, reference: 50, controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.001, feedforward: 5}, filter: {type: delay, steps: 1}}
classes:
  - {name: combustion, count: 100, bias: 35, incentive_weight: 10, utility: {suburb1: -51.5, city: -35}}
