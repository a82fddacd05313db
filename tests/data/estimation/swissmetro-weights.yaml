# test_01 with Biogeme's 02weight weights (WESML: the survey's groups reweighted to the population).
choice: CHOICE
# Commuters and business trips only, and no row without a choice: 6,768 of the 10,728 rows.
weight: 8.890991e-01 * (1.0 * (GROUP == 2) + 1.2 * (GROUP == 3))
exclude: ((PURPOSE != 1) * (PURPOSE != 3) + (CHOICE == 0)) > 0
parameters:
  ASC_CAR: 0
  ASC_TRAIN: 0
  ASC_SM: {start: 0, fixed: true}
  B_TIME: 0
  B_COST: 0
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
