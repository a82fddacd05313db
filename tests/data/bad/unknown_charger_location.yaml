# One mistake: chargers at a location without charging stations (plant.chargers.city), line 6.
name: unknown_charger_location
plant:
  type: sumo
  network: ../../../networks/small
  chargers: {suburb1: 4, city: 4}
  vehicle_types: {electric: commuter_electric}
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
