# yaml-language-server: $schema=../../scenarios/schema/scenario.schema.json
# paper-tuned.yaml's design (feedforward pi*, beta 0.98) with every kappa 2.7 times larger: loop gain
# g = kappa J_jj = 1.4 instead of 0.51. Behind the one-step delay the poles are {0, 0.98 - g} = {0, -0.42}:
# stable, converging within some 10 steps, but each step over-corrects the last one's noise, and the
# stationary spread is 2.2x the binomial floor (seeds 1-6; the linearised single-suburb estimate
# sqrt(2 / (2 - g)) says 1.8x). `diagnose` must call it amplified, between good (1.5x) and herding (3x)
# (tests/cli/CMakeLists.txt).
name: amplified
plant: {type: abstract}
city: city
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.008116, feedforward: 5.10259}
    filter: {type: delay, steps: 1, initial: reference}
  - name: suburb2
    reference: 35
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.011336, feedforward: 6.00259}
    filter: {type: delay, steps: 1, initial: reference}
classes:
  - name: electric
    count: 20
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, suburb2: -66, city: -53.12}
  - name: combustion
    count: 80
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -51.5, suburb2: -61, city: -35}
ensemble: {runs: 200, steps: 400, seed: 1}
