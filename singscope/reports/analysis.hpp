// The result of one analysis as plain data: the twin of the JSON report (docs/report.md). cli/
// fills it from the symbolic and numeric stages; every renderer in reports/ reads only this
// value and returns a string. Expressions are kept as text in the DH-file expression syntax
// (docs/dh-files.md, readable back by the parser) and as LaTeX.
// Every struct compares member by member (==), so that a report read back from JSON can be
// compared with the value it was written from.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "singscope/vocabulary/outcomes.hpp"

namespace singscope::reports {

/// One expression, as parser-readable text and as LaTeX (textbook notation: c_{23}, s_5, a_2).
struct ExprText {
  std::string text;
  std::string tex;
  bool operator==(const ExprText&) const = default;
};

struct ParameterReport {
  std::string name;
  std::optional<std::string> value;  ///< exact, in expression syntax; nullopt: purely symbolic
  bool operator==(const ParameterReport&) const = default;
};

/// One row of the joint table as given (constant parts; the variable is implicit).
struct JointReport {
  std::string type;      ///< "R" | "P"
  std::string variable;  ///< q1 ...
  ExprText a, alpha, d, theta;
  std::string lo, hi;  ///< limits, expression syntax
  bool operator==(const JointReport&) const = default;
};

/// One joint of a chain given by origins and axes (URDF): A = Trans(xyz) Rot_rpy Motion(q).
struct OriginAxisReport {
  std::string name;      ///< the URDF joint's name; "tool" for the fixed transform at the tip
  std::string type;      ///< "R" | "P"; empty for the tool
  std::string variable;  ///< q1 ...; empty for the tool
  std::vector<std::string> xyz, rpy,
      axis;                ///< three entries each, expression syntax; axis empty for the tool
  std::size_t folded = 0;  ///< fixed transforms (folded fixed joints) applied before xyz/rpy
  std::string lo, hi;      ///< limits, expression syntax; empty for the tool
  bool operator==(const OriginAxisReport&) const = default;
};

/// A DH joint coordinate (theta_i of a revolute, d_i of a prismatic joint) in terms of the input's
/// joint variable: sign * variable + offset.
struct JointMapReport {
  std::string variable;  ///< the input's joint variable
  int sign = 1;
  ExprText offset;  ///< the table's theta / d entry
  bool operator==(const JointMapReport&) const = default;
};

/// The equivalent DH table of a chain given by origins and axes (URDF), in one convention.
struct EquivalentDhReport {
  std::string convention;           ///< "standard" | "modified"
  std::string why_not;              ///< why there is no exact table; empty when there is one
  std::vector<JointReport> joints;  ///< rows; theta (R) / d (P) hold the zero offsets
  std::optional<JointReport> tool;  ///< type/variable/limits empty
  std::vector<ParameterReport> parameters;  ///< lengths that are not rational, by name
  std::vector<JointMapReport> map;          ///< one per joint
  std::string tip_rotation;        ///< what a DH tool cannot hold of the tip frame; empty: nothing
  std::vector<std::string> notes;  ///< the conventions applied where the choice was free
  std::string check;               ///< how the table was checked against the chain
  bool operator==(const EquivalentDhReport&) const = default;
};

struct ManipulatorReport {
  std::string name, description, source;
  std::string convention;  ///< "standard" | "modified"
  std::vector<std::string> variables;
  std::vector<ParameterReport> parameters;
  std::vector<JointReport> joints;        ///< DH rows; empty for a chain given by origins and axes
  std::optional<JointReport> tool;        ///< type/variable/limits empty
  std::vector<OriginAxisReport> origins;  ///< URDF chains: the joints (then the tool), else empty
  std::vector<EquivalentDhReport>
      equivalent_dh;                     ///< URDF chains: standard, then modified; else empty
  std::vector<std::string> assumptions;  ///< what was assumed reading the input, one sentence each
  bool operator==(const ManipulatorReport&) const = default;
};

/// Numeric evidence at a representative point of one singularity function.
struct DirectionReport {
  std::map<std::string, double> configuration;  ///< joint variable -> value (rad or length)
  std::vector<double> degenerate_direction;     ///< left singular vector of sigma_min (task rows)
  std::vector<double> self_motion;              ///< right singular vector of sigma_min (joints)
  double sigma_min = 0;                         ///< normalised sigma_min / sigma_max there
  std::string description;                      ///< in words
  bool operator==(const DirectionReport&) const = default;
};

struct FactorReport {
  ExprText expression;  ///< display form (compound angles where shorter)
  int multiplicity = 1;
  std::vector<std::string> variables;
  FactorClass klass = FactorClass::coupled;
  std::string meaning;  ///< one sentence
  /// What was checked at real points of the zero set to decide the class (which axes are
  /// collinear, which distance vanishes, where, with which tolerance); for a factor that is never
  /// zero, why.
  std::string evidence;
  std::vector<std::string> components;  ///< irreducible components (half-angle form)
  std::optional<DirectionReport> direction;
  /// Whether the factor vanishes at a real configuration of the design (joint limits ignored);
  /// nullopt: not decided (free parameters, or the search gave up). false: never zero, it
  /// describes no singularity.
  std::optional<bool> real;
  std::string real_certificate;  ///< why `real` holds, or why it is undecided
  bool operator==(const FactorReport&) const = default;
};

struct DeterminantReport {
  bool square = true;
  bool degenerate = false;             ///< det J (all maximal minors) identically zero
  std::optional<ExprText> expression;  ///< square only
  ExprText constant;
  /// The number field of the design's constants when they are not all rational ("Q(sqrt(3))"):
  /// det J, its factors and the genericity test are exact over it. Empty: Q.
  std::string field;
  std::vector<FactorReport> factors;
  std::vector<std::string> degenerate_if;  ///< parameter conditions making det vanish identically
  std::vector<std::string> loose_components;
  int frame = 0;                ///< frame the determinant was computed in
  std::string reference_point;  ///< reference point used for it
  std::string method;           ///< how it was computed, one sentence
  bool operator==(const DeterminantReport&) const = default;
};

/// Predicted dimension of the rank-r singular set of a generic j-joint, k-dimensional map.
struct RankStratum {
  int rank = 0;
  int codimension = 0;  ///< (j - r)(k - r), Pai & Leu Prop. 1
  int dimension = 0;    ///< j - codimension (negative: must be empty)
  bool must_be_empty = false;
  bool witness_here = false;  ///< the genericity witness has this rank
  bool operator==(const RankStratum&) const = default;
};

struct GenericityReport {
  std::vector<std::string> joints;  ///< the sub-manipulator's variables
  std::string task;                 ///< "position", "orientation", ...
  GenericityPart part = GenericityPart::whole_arm;
  VerdictKind verdict = VerdictKind::undecided;
  std::vector<std::string> conditions;     ///< parameter equations under which non-generic
  std::vector<std::string> degenerate_if;  ///< parameter equations making det vanish identically
  /// The entries of degenerate_if proved false at the design's parameter values (the family's
  /// degenerate cases this design is not in); the text renderers leave them out.
  std::vector<std::string> degenerate_if_false_at_values;
  std::map<std::string, std::string> witness;  ///< variable -> exact value (expression syntax)
  std::optional<int> witness_rank;             ///< exact, or certified (both bounds equal)
  /// An approximate witness: certified lower and upper bounds on the rank of J at the true point.
  std::optional<std::pair<int, int>> witness_rank_bounds;
  std::string witness_rank_method;  ///< how the rank or its bounds were obtained
  bool witness_exact = false;       ///< the witness is exact (else decimals of an isolated point)
  std::optional<bool> witness_inside_limits;
  std::string method;       ///< how the verdict was reached
  std::string certificate;  ///< e.g. "Groebner basis {1}"
  std::vector<RankStratum> strata;
  bool operator==(const GenericityReport&) const = default;
};

/// One irreducible component of a reducible family (docs/singular-set.md).
struct PrimeComponentReport {
  std::vector<std::string> equations;  ///< expression syntax; their common zero set
  int dimension = 0;
  bool operator==(const PrimeComponentReport&) const = default;
};

/// One family of the singular set of a non-square Jacobian (docs/singular-set.md).
struct SingularComponentReport {
  std::vector<std::string> equations;  ///< expression syntax; their common real zero set
  int dimension = 0, codimension = 0;
  int expected_codimension = 0;  ///< (rows - r)(columns - r) for r = rank_on_component
  int rank_on_component = 0;
  std::optional<bool> real;                    ///< nullopt: no real point found and none excluded
  std::map<std::string, std::string> witness;  ///< variable -> value, expression syntax
  bool witness_exact = false;
  FactorClass klass = FactorClass::coupled;
  std::string meaning;   ///< in words
  std::string evidence;  ///< what was checked at the witness for the class
  std::vector<std::string> joints;
  /// Whether the family meets the joint limits: true (limits_point is a real point of it inside
  /// them), false (proved that none lies inside), nullopt (not known, or not tested).
  std::optional<bool> within_limits;
  std::string limits_method;                        ///< how within_limits was decided, or why not
  std::map<std::string, std::string> limits_point;  ///< variable -> value, expression syntax
  bool limits_point_exact = false;
  /// "proved": one irreducible component over Q (prime in the trig ring); "reducible": proved to
  /// be the union of `primes`; "not_proved": a work limit stopped the decomposition.
  std::string irreducible = "not_proved";
  std::string irreducible_reason;  ///< how irreducible was decided, or why not
  std::vector<PrimeComponentReport> primes;
  bool operator==(const SingularComponentReport&) const = default;
};

/// {q : rank J(q) < min(rows, columns)} for a non-square J, as families (docs/singular-set.md).
struct SingularSetReport {
  int rank = 0;          ///< the full rank min(rows, columns)
  bool complete = true;  ///< false: a work limit or a size bound stopped the decomposition
  std::string method;
  std::vector<SingularComponentReport> components;
  bool operator==(const SingularSetReport&) const = default;
};

/// Condition numbers sigma_max / sigma_min of J (the input's length unit and radians, no scaling)
/// at a joint-space distance from one singularity function's zero set (`analyze --thresholds`).
struct ThresholdRow {
  double degrees = 0;  ///< the distance, stepped along the unit normal of the zero set
  int points = 0;      ///< stepped points measured (0: no row; min/median/max meaningless)
  double min = 0, median = 0, max = 0;
  std::map<std::string, double> worst;  ///< where the smallest kappa was measured
  bool operator==(const ThresholdRow&) const = default;
};

struct FunctionThresholds {
  std::string factor;   ///< the singularity function, expression syntax
  int zero_points = 0;  ///< distinct points of its zero set found within the joint limits
  std::vector<ThresholdRow> rows;
  bool operator==(const FunctionThresholds&) const = default;
};

/// The --thresholds table (docs/path-and-codegen.md): how a servo's condition-number thresholds
/// correspond to joint-space distance from each singularity.
struct ThresholdsReport {
  std::string method;    ///< the definition, one paragraph
  double isolation = 0;  ///< degrees: other functions at least this far from each stepped point
  std::vector<FunctionThresholds> functions;
  bool operator==(const ThresholdsReport&) const = default;
};

struct HistogramBin {
  double lo = 0, hi = 0;  ///< range of normalised sigma_min (log10 bins)
  long long count = 0;
  bool operator==(const HistogramBin&) const = default;
};

struct NumericReport {
  long long samples = 0;
  unsigned long long seed = 1;
  int threads = 1;
  double seconds = 0;
  double min_sigma = 0;                ///< smallest normalised sigma_min sampled
  double near_singular_threshold = 0;  ///< normalised sigma_min below this is near-singular
  double distance_tolerance = 0;       ///< first-order distance counted as "near a factor"
  double length_scale = 1;             ///< the translational rows were divided by this
  long long near_singular = 0;
  long long unexplained_near_singular = 0;
  long long spurious_factors = 0;
  /// Factors whose zero set the Newton projections and the exact real-zero decision
  /// do not agree on (no projected point on a factor that is real or undecided, or projected
  /// points on a factor proved never zero).
  long long unconfirmed_factors = 0;
  /// Numeric side of genericity: configurations where Gauss-Newton reached det J = 0 and
  /// grad det J = 0 (relative residual <= 1e-9), and how many `generic` verdicts on parts that
  /// cover every joint they contradict (a bug when above zero).
  long long witness_candidates = 0;
  long long genericity_disagreements = 0;
  double manipulability_mean = 0, manipulability_max = 0;
  double condition_min = 0;  ///< smallest sigma_max / sigma_min over the samples
  std::vector<HistogramBin> sigma_histogram;
  std::vector<std::string> notes;  ///< loud messages (unexplained samples, spurious factors)
  bool operator==(const NumericReport&) const = default;
};

/// A 2-D slice of joint space for one singularity function's picture.
struct SlicePicture {
  int factor = 0;  ///< index into determinant.factors
  std::string x_variable, y_variable;
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  std::map<std::string, double> fixed;  ///< the other joints' values
  int resolution = 0;                   ///< grid is resolution x resolution
  std::vector<double> sigma;            ///< normalised sigma_min, row-major from (x_lo, y_lo)
  std::vector<double> factor_values;    ///< the factor on the same grid (zero set = sign change)
  std::vector<std::pair<double, double>> witnesses;  ///< in (x, y)
  bool operator==(const SlicePicture&) const = default;
};

/// A 2-D slice of joint space through the witness of one family of a non-square J's singular set
/// (docs/singular-set.md, "Pictures"): `slice` holds the grid (sigma: normalised sigma_min;
/// factor_values: the family's equation `equation` on the grid; witnesses: the family's witness;
/// factor: -1, no determinant factor), `curves` that equation's zero set in the slice.
struct FamilyPicture {
  int family = 0;    ///< index into singular_set->components
  int rank = 1;      ///< 1: the most informative family, 2: the next (the selection rule)
  int equation = 0;  ///< index into the family's equations of the one drawn
  SlicePicture slice;
  /// Points where the equation vanishes in the slice (polylines, Newton-refined); empty when its
  /// zero set does not cross the slice.
  std::vector<std::vector<std::pair<double, double>>> curves;
  std::string choice;  ///< why this family and these two joints, one sentence
  bool operator==(const FamilyPicture&) const = default;
};

struct TimingReport {
  double jacobian_seconds = 0, determinant_seconds = 0, factor_seconds = 0;
  double genericity_seconds = 0, numeric_seconds = 0, total_seconds = 0;
  /// The singular set of a non-square J (not in genericity_seconds), and within it the maximal
  /// minors alone.
  double singular_set_seconds = 0, minors_seconds = 0;
  bool operator==(const TimingReport&) const = default;
};

/// det Jq or det Jx of a parallel mechanism, factored (docs/parallel.md); factor classes are
/// inverse | direct | combined.
struct ConstraintDeterminantReport {
  ExprText expression, constant;
  std::vector<FactorReport> factors;
  bool operator==(const ConstraintDeterminantReport&) const = default;
};

/// Numeric verification of a parallel mechanism: actuator configurations sampled, the platform
/// found by Newton on f(x, q) = 0, the conditioning of Jq and Jx compared with the factors.
struct ParallelNumericReport {
  long long samples = 0, assembled = 0;  ///< samples drawn; those where the loop closed
  long long requested = 0;               ///< samples asked for (more than `samples` when capped)
  unsigned long long seed = 1;
  double threshold = 0;  ///< normalised sigma_min below this is near-singular
  long long near_singular_inverse = 0, near_singular_direct = 0;
  long long unexplained_near_singular = 0;
  long long spurious_factors = 0;
  double min_sigma_inverse = 0, min_sigma_direct = 0;  ///< normalised, over assembled samples
  bool operator==(const ParallelNumericReport&) const = default;
};

struct ParallelReport {
  std::string platform;  ///< translation | planar
  std::vector<std::string> q_variables, x_variables;
  std::vector<ExprText> constraints;  ///< f_i(x, q)
  std::vector<std::vector<ExprText>> jx, jq;
  ConstraintDeterminantReport inverse;  ///< det Jq
  ConstraintDeterminantReport direct;   ///< det Jx
  std::optional<ParallelNumericReport> numeric;
  bool operator==(const ParallelReport&) const = default;
};

struct Analysis {
  std::string schema = "singscope.report/1";
  std::string version;  ///< singscope version
  ManipulatorReport manipulator;
  std::vector<std::string> task_rows;  ///< vx vy ...
  std::string task_name;               ///< position, spatial, ... or the rows joined
  DeterminantReport determinant;
  std::vector<GenericityReport> genericity;
  std::optional<SingularSetReport> singular_set;  ///< required for non-square Jacobians
  std::optional<NumericReport> numeric;
  std::optional<ThresholdsReport> thresholds;  ///< `--thresholds` only
  std::vector<SlicePicture> pictures;
  std::vector<FamilyPicture> family_pictures;  ///< non-square J: the two most informative families
  std::optional<ParallelReport> parallel;      ///< kind: parallel mechanisms (docs/parallel.md)
  TimingReport timings;
  bool complete = true;            ///< false when a limit stopped part of the analysis
  std::vector<std::string> notes;  ///< what could not be done, and why
  bool operator==(const Analysis&) const = default;
};

}  // namespace singscope::reports
