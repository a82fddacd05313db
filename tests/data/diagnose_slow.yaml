# yaml-language-server: $schema=../../scenarios/schema/scenario.schema.json
# gentle.yaml with kappa 0.0003 instead of 0.002, and no feedforward: from zero the incentives climb by
# kappa e = 0.0075 a step (no driver leaves the City until pi is about 4), so the suburbs fill only after
# some 700 steps. Every start looks alike meanwhile (the controllers all start at zero), so the distances
# of (b) are at the noise level early; but the ensembles' late window (steps 200-399) still has an empty
# suburb where the long run (steps 400-19999) holds the references: (a) disagrees by thousands of SE.
# `diagnose` with 400 steps must say it does NOT converge (with --steps 3000 --long-steps 30000 it
# converges, by step 715) (tests/cli/CMakeLists.txt).
name: slow
plant: {type: abstract}
city: city
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: 0, beta: 0.9999, kappa: 0.0003}
    filter: {type: delay, steps: 1}
  - name: suburb2
    reference: 35
    controller: {type: lag, alpha: 0, beta: 0.9999, kappa: 0.0003}
    filter: {type: delay, steps: 1}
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
