# The log of cost: test_01's logit with log(cost / 100) for the cost, 0 where the cost is 0 (GA
# holders), as Larch's example 104 (jpn--/larch doc/example/104_mnl_tranform.rst, "swissmetro example
# 04 (modified data)"; Biogeme itself publishes no log-cost Swissmetro model). Larch: LL -5423.299,
# ASC_TRAIN -0.8513, ASC_CAR -0.2744, B_TIME -1.0716, B_LOGCOST -1.0363.
#   ergopark estimate ../shared/data/swissmetro.dat --model scenarios/estimation/swissmetro-log-cost.yaml --out out/log-cost
choice: CHOICE
exclude: ((PURPOSE != 1) * (PURPOSE != 3) + (CHOICE == 0)) > 0
parameters:
  ASC_CAR: 0
  ASC_TRAIN: 0
  ASC_SM: {start: 0, fixed: true}
  B_TIME: 0
  B_LOGCOST: 0
  LOG: {start: 0, fixed: true}   # a Box-Cox exponent of 0: the log, and 0 at a cost of 0
alternatives:
  - name: train
    id: 1
    available: TRAIN_AV * (SP != 0)
    utility: {ASC_TRAIN: 1, B_TIME: TRAIN_TT / 100, B_LOGCOST: {boxcox: TRAIN_CO * (GA == 0) / 100, lambda: LOG}}
  - name: swissmetro
    id: 2
    available: SM_AV
    utility: {ASC_SM: 1, B_TIME: SM_TT / 100, B_LOGCOST: {boxcox: SM_CO * (GA == 0) / 100, lambda: LOG}}
  - name: car
    id: 3
    available: CAR_AV * (SP != 0)
    utility: {ASC_CAR: 1, B_TIME: CAR_TT / 100, B_LOGCOST: {boxcox: CAR_CO / 100, lambda: LOG}}
