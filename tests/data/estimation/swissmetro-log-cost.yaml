# test_01 with cost entering as log(1 + cost) (cost 0 for GA holders on train and Swissmetro).
choice: CHOICE
# Commuters and business trips only, and no row without a choice: 6,768 of the 10,728 rows.
exclude: ((PURPOSE != 1) * (PURPOSE != 3) + (CHOICE == 0)) > 0
parameters:
  ASC_CAR: 0
  ASC_TRAIN: 0
  ASC_SM: {start: 0, fixed: true}
  B_TIME: 0
  B_LOGCOST: 0
alternatives:
  - name: train
    id: 1
    available: TRAIN_AV * (SP != 0)
    utility: {ASC_TRAIN: 1, B_TIME: TRAIN_TT / 100, B_LOGCOST: log(1 + TRAIN_CO * (GA == 0))}
  - name: swissmetro
    id: 2
    available: SM_AV
    utility: {ASC_SM: 1, B_TIME: SM_TT / 100, B_LOGCOST: log(1 + SM_CO * (GA == 0))}
  - name: car
    id: 3
    available: CAR_AV * (SP != 0)
    utility: {ASC_CAR: 1, B_TIME: CAR_TT / 100, B_LOGCOST: log(1 + CAR_CO)}
