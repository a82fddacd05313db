# Day-to-day on a real town: Bad Hersfeld (Hesse), its network built from an OpenStreetMap extract by
# `tools/get_badhersfeld.sh` (ergopark network --osm; networks/badhersfeld/report.md says what was guessed).
# 1000 commuters (20 % electric) from 24 homes on the edges where the extract begins, all around the town;
# the old town's five car parks hold 643 (without incentives a third search in vain); two suburbs of
# large lots, east (434 spaces) and north-east (242), asked for 250 and 150 commuters. The paper's two
# classes with the small network's tastes. Controllers: the paper's lag form, tuned as below.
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
# Controllers designed by `ergopark tune` from the plant, identified from 6 probing days in SUMO (residual std 10.1 vehicles),
# for a stationary error spread of at most 1.2x the binomial floor.
# Each is pi[k] = pi* + 0.98 (pi[k-1] - pi*) + kappa e[k]: feedforward pi* (the incentive at
# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = 0.193.
#   east: pi* = 5.224, J = 2100 vehicles per unit (logit: 1875), kappa = 9.182e-05; predicted error std 16.4 (floor 13.7, 1.20x)
#   northeast: pi* = 6.044, J = 158.3 vehicles per unit (logit: 401.2), kappa = 0.001217; predicted error std 6.62 (floor 6.33, 1.05x)
# Linearised closed loop: stable, predicted spread 1.20 times the floor, settling ~38 steps.
# --- end of design ---
suburbs:
  - name: east
    reference: 250
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 9.18216e-05, feedforward: 5.22421}
    filter: {type: delay, steps: 1, initial: reference}
  - name: northeast
    reference: 150
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00121746, feedforward: 6.0437}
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
