#pragma once
// The model file of `ergopark estimate` (YAML) and the design it makes of a data table.
//
//   choice: CHOICE                      # column holding the chosen alternative's id
//   exclude: ((PURPOSE != 1) * (PURPOSE != 3) + (CHOICE == 0)) > 0   # rows where nonzero are dropped
//   panel: ID                           # optional: rows of one individual share their random tastes
//   weight: 0.89 * (GROUP == 2) + 1.07 * (GROUP == 3)   # optional: WESML weights, an expression
//                                       # (rescaled to sum to the rows kept)
//   parameters:                         # a start value, or {start, lower, upper, fixed}
//     ASC_CAR: 0
//     ASC_SM: {start: 0, fixed: true}
//   random:                             # optional: random coefficients (mixed logit)
//     B_TIME: {distribution: normal, spread: B_TIME_S}   # B_TIME ~ N(B_TIME, B_TIME_S^2)
//   integration: {method: quadrature, tolerance: 1e-10}  # or {method: simulation, draws: 10000, seed: 1,
//                                                        #     sequence: halton}  (or mlhs)
//   scale: {SCALE_G3: GROUP == 3, SCALE_OTHER: GROUP != 3}   # optional: every utility of a row times
//                                       # sum parameter x expression (heteroscedastic logit)
//   alternatives:
//     - name: train
//       id: 1                           # its value in the choice column
//       available: TRAIN_AV * (SP != 0) # default 1
//       utility: {ASC_TRAIN: 1, B_TIME: TRAIN_TT / 100, B_COST: TRAIN_CO * (GA == 0) / 100}
//       # a term may be Box-Cox transformed, its exponent a parameter: B_TIME x (x^L - 1) / L
//       # (log x at L = 0; 0 where x = 0, as Biogeme's boxcox):
//       #   utility: {B_TIME: {boxcox: TRAIN_TT / 100, lambda: L}}
//
// A utility is a sum of parameter x expression; expressions are muParser's (arithmetic, comparisons,
// &&, ||, functions such as log and exp) over the data's columns, compiled once and evaluated on every row.
// The scale and Box-Cox terms with an estimated exponent make the utilities nonlinear in the parameters;
// they are for the logit (not with random coefficients). A fixed exponent (lambda 0: the log of a cost)
// keeps them linear.
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace ergopark::estimate {

struct DataTable;

// Where in the model file something was written, for messages.
struct Place {
  int line = 0, column = 0;  // 1-based; 0 unknown
  std::string key;           // dotted path
};

struct Parameter {
  std::string name;
  double start = 0.0;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool fixed = false;
  Place place;
};

enum class Distribution { normal, lognormal, uniform };
const char* name(Distribution d);

// beta = mean + spread * z (normal: z ~ N(0, 1); uniform: z ~ U(-1, 1)), or exp(mean + spread * z)
// (lognormal, z ~ N(0, 1)); mean and spread are parameters (indices into ModelSpec::parameters).
struct RandomCoefficient {
  std::size_t mean = 0, spread = 0;
  Distribution distribution = Distribution::normal;
};

enum class IntegrationMethod { quadrature, simulation };
// Simulation's points: Halton (shifted), or modified Latin hypercube sampling (Hess, Train and Polak
// 2006: per individual and dimension, (k + xi) / R for k < R, one uniform xi, in a random order).
enum class Sequence { halton, mlhs };

struct Integration {
  IntegrationMethod method = IntegrationMethod::quadrature;
  double tolerance = 1e-10;      // quadrature: relative error of each individual's likelihood
  std::size_t draws = 1000;      // simulation: per individual
  std::uint64_t seed = 1;        // simulation: the draws' randomisation
  Sequence sequence = Sequence::halton;  // simulation
};

struct Term {
  std::size_t parameter;
  std::string expression;
  Place place;
  int lambda = -1;  // >= 0: a Box-Cox term, the parameter index of its exponent
};

struct Alternative {
  std::string name;
  double id = 0.0;
  std::string available = "1";
  Place available_place;
  std::vector<Term> utility;
};

struct ModelSpec {
  std::string file;
  std::string choice;
  Place choice_place;
  std::string exclude;  // empty: none
  Place exclude_place;
  std::string panel, weight;  // empty: none
  Place panel_place, weight_place;
  std::vector<Parameter> parameters;
  std::vector<RandomCoefficient> random;
  Integration integration;
  std::vector<Term> scale;  // empty: every utility's scale is 1
  std::vector<Alternative> alternatives;

  // The index of parameter `name`, or -1.
  int find(const std::string& name) const;
  bool mixed() const { return !random.empty(); }
  // Every utility a sum of parameter x regressor: no scale, no Box-Cox term with an estimated exponent.
  bool linear_in_parameters() const;
};

// Reads a model file; every problem at once (scenario::InputError: file, line, column, key, what).
ModelSpec read_model(const std::string& path);
ModelSpec parse_model(const std::string& text, const std::string& file);

// A Box-Cox term of alternative j's utility whose exponent is estimated: theta_parameter x
// boxcox(x_n, theta_lambda).
struct BoxCoxTerm {
  std::size_t alternative, parameter, lambda;
  Eigen::VectorXd x;  // N: the transformed expression on each observation
};

// (x^lambda - 1) / lambda and its first two derivatives in lambda (log x and its limits at lambda = 0);
// all 0 at x = 0.
struct BoxCox {
  double value, d1, d2;
};
BoxCox boxcox(double x, double lambda);

// The estimation's data: the rows kept, as utilities' regressors.
struct Design {
  std::size_t alternatives = 0, parameters = 0;
  // Observations in individual order (panel: each individual's rows together, in the order of the file
  // within it; individuals in the order they first appear). Row n * J + j of x holds alternative j's
  // regressors for observation n: V_nj = x.row(n * J + j) . beta.
  Eigen::MatrixXd x;
  std::vector<std::uint8_t> available;     // N * J
  std::vector<int> chosen;                 // N: index of the chosen alternative
  Eigen::VectorXd weight;                  // N: ones without weights, else rescaled to sum to N
  std::vector<std::size_t> individual_start;  // I + 1: observations of individual i are [start_i, start_i+1)
  std::vector<int> rows;                   // N: the table's row of each observation
  std::vector<double> segment;             // N: the segment column's value, when asked for
  std::size_t excluded = 0;                // rows dropped by `exclude`
  // Nonlinear utilities: V_nj = s_n (x_nj . theta + sum of j's Box-Cox terms), s_n = scale.row(n) . theta.
  Eigen::MatrixXd scale;                   // N x K, or empty: s_n = 1
  std::vector<BoxCoxTerm> boxcox;

  // Utilities linear in the parameters: the logit's log-likelihood is concave.
  bool linear() const { return scale.size() == 0 && boxcox.empty(); }

  std::size_t observations() const { return chosen.size(); }
  std::size_t individuals() const { return individual_start.size() - 1; }
};

// Evaluates the model's expressions over the table. InputError naming the model file (an expression
// that does not compile, or names a column the table lacks) or the data file, line and column (a chosen
// id that is no alternative's, a chosen alternative not available, a non-finite regressor).
// segment: a column of the table whose value is kept per observation (empty: none).
Design make_design(const ModelSpec& model, const DataTable& table, const std::string& segment = "");

// The design's regressors (rows as Design::x) with the columns of `at` set to their values on every
// row first: what the utilities would be there. InputError naming the option `--at` for a column the
// table lacks, and the data file's line for a regressor that is not finite at those values.
Eigen::MatrixXd regressors_at(const ModelSpec& model, const DataTable& table, const Design& design,
                              const std::vector<std::pair<std::string, double>>& at);

}  // namespace ergopark::estimate
