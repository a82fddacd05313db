# A Box-Cox term whose exponent is no parameter, for the bad-model CLI tests (tests/cli/CMakeLists.txt).
choice: C
parameters:
  ASC: 0
  B: 0
alternatives:
  - {name: a, id: 1, utility: {ASC: 1, B: X1}}
  - {name: b, id: 2, available: AV2, utility: {B: {boxcox: X2, lambda: LAMBDA}}}
