# yaml-language-server: $schema=../../scenarios/schema/scenario.schema.json
# 3000 commuters leaving within 10 minutes from small's 24 one-lane home edges: 18000/h, 750/h per home,
# half what a lane inserts; with the triangular profile's peak (twice the mean) it is 1500/h per home.
name: saturated_homes
plant:
  type: sumo
  network: ../../networks/small
  peak_duration_s: 600
  profile: triangular
  vehicle_types: {electric: commuter_electric, combustion: commuter_combustion}
city: city
suburbs:
  - {name: suburb1, reference: 150, controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.0001, feedforward: 5}, filter: {type: delay, steps: 1}}
  - {name: suburb2, reference: 200, controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.0001, feedforward: 6}, filter: {type: delay, steps: 1}}
classes:
  - {name: electric, count: 600, bias: 35, incentive_weight: 10, utility: {suburb1: -62.28, suburb2: -66, city: -53.12}}
  - {name: combustion, count: 2400, bias: 35, incentive_weight: 10, utility: {suburb1: -51.5, suburb2: -61, city: -35}}
