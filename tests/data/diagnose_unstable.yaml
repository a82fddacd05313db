# yaml-language-server: $schema=../../scenarios/schema/scenario.schema.json
# One suburb under an unstable lag controller (beta = 1.5, run anyway: accept_unstable) with a small
# kappa: pi[k] = 1.5 pi[k-1] + 0.01 e[k]. Once the incentive passes 0.01 x 75 / 0.5 = 1.5 (75: the
# largest error of either sign) the error can no longer pull it back, and it grows by half every step:
# finite for the 400 steps of the ensembles (1.5^400 ~ 1e70), past the largest double near step 1750
# of the long run. `diagnose` must say it diverges (tests/cli/CMakeLists.txt).
name: unstable-lag
plant: {type: abstract}
city: city
suburbs:
  - name: suburb1
    reference: 25
    accept_unstable: true
    controller: {type: lag, alpha: 0, beta: 1.5, kappa: 0.01}
    filter: {type: delay, steps: 1}
classes:
  - name: electric
    count: 20
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -62.28, city: -53.12}
  - name: combustion
    count: 80
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -51.5, city: -35}
ensemble: {runs: 200, steps: 400, seed: 1}
