# yaml-language-server: $schema=schema/scenario.schema.json
# Disturbances on `small` (day-to-day), the tuned small.yaml otherwise: a bus fare rise of 1 at both
# suburbs on day 10 (utility weight -1.444 per unit of fare, as in the paper), and a third of the CBD's
# parking spaces closing on day 20, when the planner lowers the City's target from 120 to 90 (what the
# CBD then has room for). `compare` runs every policy on common random numbers, the events identical
# under each: no incentives, a fixed incentive set for the old conditions (auto: the logit's pi*), an
# SFpark-style occupancy-band rule, the tuned feedback on the suburbs' counts, and a CBD price that holds
# the City at its target.
name: small-events
description: The tuned small.yaml under a bus fare rise (day 10) and a CBD car park closing (day 20).
plant:
  type: sumo
  network: ../networks/small
  time_scale: day_to_day
  peak_duration_s: 3600
  profile: triangular
  day_end_s: 5400
  vehicle_types: {electric: commuter_electric, combustion: commuter_combustion}
  sumo_options: [--time-to-teleport, "300"]
city: {name: city, reference: 120}   # the suburbs' references leave 300 - 75 - 105 for it
# --- designed by ergopark tune ---
# Controllers designed by `ergopark tune` from the plant, identified from 8 probing days in SUMO (residual std 5.04 vehicles),
# for a stationary error spread of at most 1.2x the binomial floor.
# Each is pi[k] = pi* + 0.98 (pi[k-1] - pi*) + kappa e[k]: feedforward pi* (the incentive at
# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = 0.533.
#   suburb1: pi* = 5.098, J = 467.6 vehicles per unit (logit: 517.5), kappa = 0.001139; predicted error std 8.56 (floor 7.19, 1.19x)
#   suburb2: pi* = 5.986, J = 344.9 vehicles per unit (logit: 370.6), kappa = 0.001545; predicted error std 7.26 (floor 6.09, 1.19x)
# Linearised closed loop: stable, predicted spread 1.19 times the floor, settling ~8 steps.
# --- end of design ---
suburbs:
  - name: suburb1
    reference: 75
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00113941, feedforward: 5.09844}
    filter: {type: delay, steps: 1, initial: reference}
  - name: suburb2
    reference: 105
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.00154454, feedforward: 5.98593}
    filter: {type: delay, steps: 1, initial: reference}
policies:
  - {name: fixed, type: fixed, incentive: auto}
  # SFpark in a day-to-day loop: +-0.05 when the suburb is more than 10 % off its reference.
  - {name: band, type: band, band: 0.1, step: 0.05, every: 1, limits: {min: 0, max: 10}}
  # The City's parking fee, on the City's excess over its target (lag designed on the logit model).
  - {name: cbd_price, type: cbd_price, controller: auto}
classes:
  - name: electric
    count: 60
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, suburb2: -66, city: -53.12}
  - name: combustion
    count: 240
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -51.5, suburb2: -61, city: -35}
events:
  - step: 10   # bus fare +1 at both suburbs, for everyone
    classes:
      electric: {utility: {suburb1: -63.724, suburb2: -67.444}}
      combustion: {utility: {suburb1: -52.944, suburb2: -62.444}}
  - step: 20   # a third of the CBD's spaces close; the City's target follows
    capacity: {city: 0.67}
    city: {reference: 90}
ensemble: {runs: 2, steps: 30, seed: 1}
