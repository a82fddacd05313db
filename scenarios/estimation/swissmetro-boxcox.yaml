# Biogeme's b08_boxcox (docs/source/examples/swissmetro/plot_b08_boxcox.py): test_01's logit with the
# travel times Box-Cox transformed, (t^LAMBDA - 1) / LAMBDA, LAMBDA estimated (log t at LAMBDA = 0:
# Biogeme publishes no model with the log of a time or cost itself). Biogeme: LL -5292.095,
# ASC_CAR -0.0046, ASC_TRAIN -0.4850, B_COST -1.0785, B_TIME -1.6749, LAMBDA 0.5101.
#   ergopark estimate ../shared/data/swissmetro.dat --model scenarios/estimation/swissmetro-boxcox.yaml --out out/boxcox
choice: CHOICE
exclude: ((PURPOSE != 1) * (PURPOSE != 3) + (CHOICE == 0)) > 0
parameters:
  ASC_CAR: 0
  ASC_TRAIN: 0
  ASC_SM: {start: 0, fixed: true}
  B_TIME: 0
  B_COST: 0
  LAMBDA: {start: 1, lower: -10, upper: 10}   # Biogeme's start and bounds
alternatives:
  - name: train
    id: 1
    available: TRAIN_AV * (SP != 0)
    utility: {ASC_TRAIN: 1, B_TIME: {boxcox: TRAIN_TT / 100, lambda: LAMBDA}, B_COST: TRAIN_CO * (GA == 0) / 100}
  - name: swissmetro
    id: 2
    available: SM_AV
    utility: {ASC_SM: 1, B_TIME: {boxcox: SM_TT / 100, lambda: LAMBDA}, B_COST: SM_CO * (GA == 0) / 100}
  - name: car
    id: 3
    available: CAR_AV * (SP != 0)
    utility: {ASC_CAR: 1, B_TIME: {boxcox: CAR_TT / 100, lambda: LAMBDA}, B_COST: CAR_CO / 100}
