# Biogeme's b03_scale (docs/source/examples/swissmetro/plot_b03_scale.py): a money-metric logit (the
# cost coefficient fixed at -1, so the utilities are in hundreds of CHF) with a scale per segment: car
# drivers (GROUP 3) and the others. Biogeme: LL -4976.691, SCALE_NOT_GROUP3 0.3574, SCALE_GROUP3 1.4930,
# ASC_TRAIN -1.2510, B_TIME -1.0478, ASC_CAR -0.0429.
#   ergopark estimate ../shared/data/swissmetro.dat --model scenarios/estimation/swissmetro-scale.yaml --out out/scale
choice: CHOICE
exclude: ((PURPOSE != 1) * (PURPOSE != 3) + (CHOICE == 0)) > 0
parameters:
  ASC_CAR: 0
  ASC_TRAIN: 0
  ASC_SM: {start: 0, fixed: true}
  B_TIME: 0
  B_COST: {start: -1, fixed: true}
  SCALE_NOT_GROUP3: {start: 1, lower: 0.001}   # Biogeme's bounds: a scale stays positive
  SCALE_GROUP3: {start: 1, lower: 0.001}
# Every utility of a row times SCALE_NOT_GROUP3 (GROUP != 3) or SCALE_GROUP3 (GROUP == 3).
scale: {SCALE_NOT_GROUP3: GROUP != 3, SCALE_GROUP3: GROUP == 3}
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
