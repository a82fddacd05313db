# yaml-language-server: $schema=../../../scenarios/schema/scenario.schema.json
# The SUMO plant's day_to_day keys the other scenarios leave out (schema_test.cpp reads them here).
name: every-sumo-key
plant:
  type: sumo
  network: ../../../networks/small
  time_scale: day_to_day
  model: micro
  step_length_s: 1
  peak_start_s: 0
  peak_duration_s: 3600
  parking_duration_s: 36000
  feedback: occupancy
  vehicle_types: {walkers: commuter_combustion}
city:
  name: city
  share: 0.3
  filter: {type: delay, steps: 1}
suburbs:
  - name: suburb1
    reference: 75
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.001}
    filter: {type: delay, steps: 1}
  - name: suburb2
    reference: 105
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.001}
    filter: {type: delay, steps: 1}
classes:
  - name: walkers
    count: 300
    incentive_weight: 1
    attributes:
      suburb1: {travel_time_min: 20, charge_kwh: 0}
      suburb2: {travel_time_min: 25, charge_kwh: 0}
      city: {travel_time_min: 10, charge_kwh: 0}
    weights: {travel_time_min: -0.1, charge_kwh: 0.01}
    measured: {travel_time_min: 0.5, charge_kwh: 0.5}
events:
  - step: 5
    capacity: {suburb1: 0.5}
    classes:
      walkers: {measured: {travel_time_min: 0.3, charge_kwh: 0.3}}
