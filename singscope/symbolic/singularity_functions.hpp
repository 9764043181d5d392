// det J (or the maximal minors of a non-square J) as constant * prod s_i(q)^m_i, every factor
// classified with its physical meaning (DMAC eq. 4.38).
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "singscope/symbolic/field_irreducibility.hpp"
#include "singscope/symbolic/jacobian.hpp"
#include "singscope/symbolic/trig_factorization.hpp"
#include "singscope/vocabulary/outcomes.hpp"

namespace singscope::symbolic {

struct SingularityFunction {
  GiNaC::ex expression;  ///< ring normal form (pairs cos(qi), sin(qi)), canonical
  GiNaC::ex display;     ///< the same function with compound angles (cos(q2+q3)) when shorter and
                         ///< constant angles at their exact values (sqrt(3)/2)
  int multiplicity = 1;
  std::vector<int> joints;  ///< 0-based joints whose variables it contains
  /// wrist | elbow | shoulder | coupled | prismatic, decided at real points of the zero set
  /// (factor_geometry.hpp)
  FactorClass klass = FactorClass::coupled;
  std::string meaning;   ///< one plain sentence
  std::string evidence;  ///< what was checked for the class, where, with which tolerance
  std::vector<std::string> components;  ///< irreducible components (half-angle form)
  /// Over the number field of the constants (field_view.hpp): whether it stays irreducible there;
  /// nullopt over Q.
  std::optional<FieldIrreducibility> over_field;
};

/// Which joints position the wrist (or end point) and which orient it; the elbow joint.
struct JointRoles {
  std::vector<int> arm, wrist;
  std::optional<int>
      elbow;  ///< last revolute arm joint whose axis is parallel to the previous one's
};

struct DeterminantAnalysis {
  std::vector<TaskRow> rows;
  bool square = true;
  bool degenerate = false;  ///< det J (all maximal minors) identically zero
  GiNaC::ex determinant;    ///< normal form (square only)
  GiNaC::ex constant = 1;   ///< joint-free factor (square only; 1 for non-square)
  /// The same with the constant angles' pairs at their exact values (field_view.hpp), for the
  /// report; equal to determinant/constant when there are none.
  GiNaC::ex determinant_display, constant_display = 1;
  /// The number field of the constants ("Q(sqrt(3))"); empty when every constant is rational.
  std::string field;
  std::vector<SingularityFunction> factors;
  std::vector<GiNaC::ex> minors;              ///< maximal minors (non-square only)
  TrigFactorization minors_common;            ///< common_factors(minors) (non-square only)
  std::vector<std::string> loose_components;  ///< see TrigFactorization
  /// The task rows of J in `frame` about `reference_point`, the matrix det J (or the minors) was
  /// computed from. For whole v/w blocks of rows it is the base-frame J times an invertible
  /// matrix (a rotation of each block, a shift of the reference point), so it has the same
  /// rank everywhere and the same determinant, with smaller entries.
  std::vector<std::vector<GiNaC::ex>> jacobian;
  int frame = 0;                   ///< frame the determinant was computed in
  std::string reference_point;     ///< reference point used for the determinant
  std::optional<int> wrist_frame;  ///< frame whose origin is the wrist centre, if any
  JointRoles roles;
  double jacobian_seconds = 0, determinant_seconds = 0, factor_seconds = 0;
  double classify_seconds = 0;  ///< of factor_seconds: the geometric classification
};

/// Arm joints: the first k, k = min(3, n, linear rows of the task); wrist joints: the rest.
JointRoles joint_roles(const Kinematics& kin, const std::vector<TaskRow>& rows);

/// The full determinant analysis for the given task rows. The determinant is computed in the
/// middle frame K = n/2 and, for all six rows with a spherical wrist, about the wrist centre
/// (both leave det J unchanged); rows that are not whole v/w blocks are computed in the base frame.
DeterminantAnalysis analyze_determinant(const Kinematics& kin, const std::vector<TaskRow>& rows);

}  // namespace singscope::symbolic
