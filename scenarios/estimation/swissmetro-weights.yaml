# Biogeme's test_02 (examples/swissmetro/b02weight.py): test_01's logit estimated by WESML, the weights
# correcting the sample's shares of the survey's two groups (rail travellers, GROUP 2; car drivers,
# GROUP 3). Biogeme: LL -5273.743, ASC_CAR -0.114, ASC_TRAIN -0.757, B_COST -1.12, B_TIME -1.32.
#   ergopark estimate ../shared/data/swissmetro.dat --model scenarios/estimation/swissmetro-weights.yaml --out out/weights
choice: CHOICE
exclude: ((PURPOSE != 1) * (PURPOSE != 3) + (CHOICE == 0)) > 0
# Biogeme's expression; it sums to the 6,768 rows kept already (ergopark would rescale it otherwise).
weight: 8.890991e-01 * (1.0 * (GROUP == 2) + 1.2 * (GROUP == 3))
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
