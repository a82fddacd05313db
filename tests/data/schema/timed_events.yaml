# yaml-language-server: $schema=../../../scenarios/schema/scenario.schema.json
# A within-day event, timed (schema_test.cpp reads events[].time_s here).
name: timed-events
plant:
  type: sumo
  network: ../../../networks/small
  time_scale: within_day
  control_period_s: 300
  vehicle_types: {walkers: commuter_combustion}
suburbs:
  - name: suburb1
    reference: [[0, 50], [1800, 75]]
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
    utility: {suburb1: -1, suburb2: -1, city: -0.5}
events:
  - time_s: 1200
    suburbs:
      suburb2: {reference: 90}
