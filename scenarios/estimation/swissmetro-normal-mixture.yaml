# Biogeme's b05normal_mixture (examples/swissmetro): test_01's logit with a travel-time coefficient that
# varies across observations, B_TIME ~ N(B_TIME, B_TIME_S^2). Biogeme estimates it by simulation (its
# saved run: 10,000 draws, about 80 s) and by numerical integration; here the integral is computed by
# adaptive Gauss-Kronrod quadrature to a relative tolerance of 1e-10 per observation (exact to the
# printed digits). For simulation instead: integration: {method: simulation, draws: 10000, seed: 1}.
#   ergopark estimate ../shared/data/swissmetro.dat --model scenarios/estimation/swissmetro-normal-mixture.yaml --out out/mixture
choice: CHOICE
exclude: ((PURPOSE != 1) * (PURPOSE != 3) + (CHOICE == 0)) > 0
parameters:
  ASC_CAR: 0
  ASC_TRAIN: 0
  ASC_SM: {start: 0, fixed: true}
  B_TIME: 0
  B_TIME_S: 1
  B_COST: 0
random:
  B_TIME: {distribution: normal, spread: B_TIME_S}
integration: {method: quadrature, tolerance: 1e-10}
alternatives:
  - name: train
    id: 1
    available: TRAIN_AV * (SP != 0)
    utility: {ASC_TRAIN: 1, B_TIME: TRAIN_TT / 100, B_COST: TRAIN_CO * (GA == 0) / 100}
  - name: swissmetro
    id: 2
    available: SM_AV
    utility: {ASC_SM: 1, B_TIME: SM_TT / 100, B_COST: SM_CO * (GA == 0) / 100}
  - name: car
    id: 3
    available: CAR_AV * (SP != 0)
    utility: {ASC_CAR: 1, B_TIME: CAR_TT / 100, B_COST: CAR_CO / 100}
