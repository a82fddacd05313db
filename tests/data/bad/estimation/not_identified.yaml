# A two-alternative logit for the bad-data CLI tests (tests/cli/CMakeLists.txt).
choice: C
parameters:
  ASC: 0
  B: 0
  UNUSED: 0
alternatives:
  - {name: a, id: 1, utility: {ASC: 1, B: X1}}
  - {name: b, id: 2, available: AV2, utility: {B: X2}}
