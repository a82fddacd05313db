# yaml-language-server: $schema=../../../scenarios/schema/scenario.schema.json
# Every block kind and key the abstract plant reads, once: tests/unit/schema_test.cpp reads the loader's
# keys over this file (with every other scenario) to hold them against the schema both ways.
name: every-block
description: Each controller, filter, policy and event kind once, on the abstract plant.
currency: EUR
city:
  name: centre
  reference: 300
  filter: {type: state_space, A: 0.5, B: 1, C: 0.5, D: 0, initial: zero}
suburbs:
  - name: north
    reference: 100
    capacity: 400
    controller: {type: pi, kp: 0.001, ki: 0.0001}
    filter: {type: moving_average, steps: 2}
    incentive_limits: {min: 0, max: 10}
  - name: south
    reference: 100
    accept_unstable: false
    controller: {type: state_space, A: [[0.9]], B: [[1]], C: [[0.001]], D: [[0.001]], feedforward: 1}
    filter: {type: state_space, A: 0.5, B: 1, C: 0.5, D: 0, initial: reference}
classes:
  - name: walkers
    count: 300
    bias: 1
    incentive_weight: {north: 1, south: 2}
    attributes: {north: {minutes: 20}, south: {minutes: 25}, centre: {minutes: 10}}
    weights: {north: {minutes: -0.1}, south: {minutes: -0.1}, centre: {minutes: -0.1}}
    taste: {incentive_weight_sd: 0.1, bias_sd: 0.1}
  - name: riders
    count: 300
    incentive_weight: 1
    attributes: {north: {minutes: 20}, south: {minutes: 25}, centre: {minutes: 10}}
    weights: {minutes: -0.1}
policies:
  - {name: banded, type: band, band: 0.1, step: 0.5, every: 2, limits: {min: 0, max: 5}, initial: {north: 1, south: 1}}
  - {name: priced, type: cbd_price, controller: {type: lag, alpha: 0, beta: 0.9, kappa: 0.001}, limits: {min: 0, max: 5}}
  - {name: relieved, type: cbd_relief, split: {north: 0.5, south: 0.5},
     rule: {band: 0.1, step: 0.5, every: 1, limits: {min: 0, max: 5}, initial: 0}}
  - {name: priced-pi, type: cbd_price, controller: {type: pi, kp: 0.001, ki: 0.0001}}
  - {name: priced-state-space, type: cbd_price,
     controller: {type: state_space, A: 0.5, B: 1, C: 0.001, D: 0.001, feedforward: 0}}
events:
  - step: 5
    classes:
      walkers: {bias: 2}
    suburbs:
      north: {reference: 120}
    city: {reference: 280}
ensemble: {runs: 2, steps: 10, seed: 3}
