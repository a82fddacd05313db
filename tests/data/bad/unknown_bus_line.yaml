# One mistake: a bus line the network does not run (plant.bus_lines), line 9.
name: unknown_bus_line
plant:
  type: sumo
  network: ../../../networks/small
  vehicle_types: {electric: commuter_electric}
  persons: true
  bus_lines:
    L99: {capacity: 10}
city: city
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 1}
  - name: suburb2
    reference: 25
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 1}
classes:
  - name: electric
    count: 100
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, suburb2: -66, city: -53.12}
