# yaml-language-server: $schema=schema/scenario.schema.json
# Day-to-day on a real town: Bad Hersfeld (Hesse), its network built from an OpenStreetMap extract by
# `tools/get_badhersfeld.sh` (ergopark network --osm; networks/badhersfeld/report.md says what was guessed).
# 1000 commuters (20 % electric) from 24 homes on the edges where the extract begins, all around the town;
# the old town's five car parks hold 643; two suburbs of
# large lots, east (434 spaces) and north-east (242), asked for 250 and 150 commuters. The paper's two
# classes with the small network's tastes. Controllers: the paper's lag form, designed by `ergopark tune` from the
# logit (with --identify 6 the design overshot east; README.md, "Worked example").
name: badhersfeld
description: The paper's loop on Bad Hersfeld (OSM), one step per morning peak.
plant:
  type: sumo
  network: ../networks/badhersfeld
  time_scale: day_to_day
  peak_duration_s: 3600
  profile: triangular
  day_end_s: 5400
  vehicle_types: {electric: commuter_electric, combustion: commuter_combustion}
  search_limit_s: 900
  sumo_options: [--time-to-teleport, "300"]
city: city
# --- designed by ergopark tune ---
# Controllers designed by `ergopark tune` from the drivers' logit model,
# for a stationary error spread of at most 1.2x the binomial floor.
# Each is pi[k] = pi* + 0.98 (pi[k-1] - pi*) + kappa e[k]: feedforward pi* (the incentive at
# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = 0.476.
#   east: pi* = 5.039, J = 1875 vehicles per unit, kappa = 0.0002538; predicted error std 16.3 (floor 13.7, 1.19x)
#   northeast: pi* = 5.517, J = 401.2 vehicles per unit, kappa = 0.001186; predicted error std 7.53 (floor 6.33, 1.19x)
# Linearised closed loop: stable, predicted spread 1.19 times the floor, settling ~12 steps.
# --- end of design ---
suburbs:
  - name: east
    reference: 250
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.000253826, feedforward: 5.03932}
    filter: {type: delay, steps: 1, initial: reference}
  - name: northeast
    reference: 150
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00118621, feedforward: 5.51675}
    filter: {type: delay, steps: 1, initial: reference}
# What a city without feedback might offer: a constant incentive (`compare` runs every policy).
policies:
  - {name: fixed, type: fixed, incentive: auto}
classes:
  - name: electric
    count: 200
    bias: 35
    incentive_weight: 10
    utility: {east: -62.28, northeast: -66, city: -53.12}
  - name: combustion
    count: 800
    bias: 35
    incentive_weight: 10
    utility: {east: -51.5, northeast: -61, city: -35}
ensemble: {runs: 2, steps: 10, seed: 1}
