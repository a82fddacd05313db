# yaml-language-server: $schema=../../scenarios/schema/scenario.schema.json
# The paper's drivers and references under gentle lag controllers (alpha 0, beta 0.9999, kappa 0.002):
# loop gain kappa * dE[y]/dpi of about 0.35 at the operating point (the paper's is about 26), so the loop
# does not herd and its stationary spread stays near the drivers' binomial floor; beta close to 1 keeps
# the lag controller's steady-state error small without feedforward. `diagnose` must call it good
# (tests/cli/CMakeLists.txt).
name: gentle
plant: {type: abstract}
city: city
suburbs:
  - name: suburb1
    reference: 25
    controller: {type: lag, alpha: 0, beta: 0.9999, kappa: 0.002}
    filter: {type: delay, steps: 1}
  - name: suburb2
    reference: 35
    controller: {type: lag, alpha: 0, beta: 0.9999, kappa: 0.002}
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
ensemble: {runs: 200, steps: 300, seed: 1}
