#include "singscope/symbolic/singularity_functions.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "singscope/symbolic/compound_angles.hpp"
#include "singscope/symbolic/determinant.hpp"
#include "singscope/symbolic/factor_geometry.hpp"
#include "singscope/symbolic/field_view.hpp"

namespace singscope::symbolic {

using GiNaC::ex;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

JointRoles joint_roles(const Kinematics& kin, const std::vector<TaskRow>& rows) {
  const manipulators::Chain& chain = kin.chain();
  const int n = static_cast<int>(chain.size());
  JointRoles roles;
  // As many arm (positioning) joints as the task has linear rows, at most three.
  const int linear = static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [](TaskRow r) { return row_index(r) < 3; }));
  const int arm_count = std::min({3, n, linear});
  for (int j = 0; j < n; ++j) (j < arm_count ? roles.arm : roles.wrist).push_back(j);
  // Elbow: the last revolute arm joint whose axis is parallel to the previous revolute joint's.
  for (int j = arm_count - 1; j >= 1 && !roles.elbow; --j) {
    if (chain.joints[static_cast<std::size_t>(j)].type != JointType::revolute) continue;
    int prev = j - 1;
    while (prev >= 0 && chain.joints[static_cast<std::size_t>(prev)].type != JointType::revolute)
      --prev;
    if (prev < 0) break;
    const Transform rel = kin.relative(kin.axis_frame(prev), kin.axis_frame(j));
    // Joint j's axis in prev's axis frame, parallel to prev's own axis there.
    const manipulators::Vec3 w =
        cross(kin.joint_axis(prev), kin.axis_direction(rel, j), kin.ring());
    if (w[0].is_zero() && w[1].is_zero() && w[2].is_zero()) roles.elbow = j;
  }
  return roles;
}

DeterminantAnalysis analyze_determinant(const Kinematics& kin, const std::vector<TaskRow>& rows) {
  const manipulators::Chain& chain = kin.chain();
  const TrigRing& ring = kin.ring();
  const int n = static_cast<int>(chain.size());
  DeterminantAnalysis out;
  out.rows = rows;
  out.square = static_cast<int>(rows.size()) == n;

  auto t0 = std::chrono::steady_clock::now();
  out.wrist_frame = wrist_centre_frame(kin);
  out.roles = joint_roles(kin, rows);
  const bool invariant = frame_invariant(rows);
  out.frame = invariant ? n / 2 : 0;
  const bool about_wrist = invariant && rows.size() == 6 && out.wrist_frame.has_value();
  const SymbolicJacobian J =
      geometric_jacobian(kin, out.frame, about_wrist ? out.wrist_frame : std::nullopt);
  out.reference_point =
      about_wrist ? "wrist centre (origin of frame " + std::to_string(*out.wrist_frame) + ")"
                  : J.reference_point;
  out.jacobian = select_rows(J, rows);
  const ExMatrix& M = out.jacobian;
  out.jacobian_seconds = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  TrigFactorization f;
  if (out.square) {
    out.determinant = determinant(M, ring);
    out.determinant_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    f = factor_trig(out.determinant, ring);
    out.constant = f.zero ? ex(0) : f.constant;
  } else {
    out.minors = maximal_minors(M, ring);
    out.determinant_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    f = common_factors(out.minors, ring);
    out.minors_common = f;
    out.loose_components = f.loose_components;
  }
  out.degenerate = f.zero;
  // Built only when there is a factor to classify (its poses of every frame cost as much as
  // the maximal minors of a general 7R, which has none).
  std::optional<ArmGeometry> geometry;
  if (!f.factors.empty()) geometry.emplace(kin, rows, out.wrist_frame);
  double classify = 0;
  for (const TrigFactor& t : f.factors) {
    SingularityFunction s;
    s.expression = t.expression;
    s.display = compact_angles(t.expression, ring);
    s.multiplicity = t.multiplicity;
    s.joints = ring.joints_in(t.expression);
    s.components = t.components;
    const auto t1 = std::chrono::steady_clock::now();
    const GeometricClass g = geometry->classify_factor(t.expression);
    classify += seconds_since(t1);
    s.klass = g.klass;
    s.meaning = g.meaning;
    s.evidence = g.evidence;
    out.factors.push_back(std::move(s));
  }
  evaluate_in_field(out, ring);
  out.factor_seconds = seconds_since(t0);
  out.classify_seconds = classify;
  return out;
}

}  // namespace singscope::symbolic
