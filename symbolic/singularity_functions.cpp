#include "symbolic/singularity_functions.hpp"

#include <algorithm>
#include <chrono>

#include "symbolic/compound_angles.hpp"
#include "symbolic/determinant.hpp"
#include "symbolic/field_view.hpp"

namespace singscope::symbolic {

using GiNaC::ex;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool subset(const std::vector<int>& a, const std::vector<int>& b) {
  return std::all_of(a.begin(), a.end(), [&](int x) { return std::find(b.begin(), b.end(), x) != b.end(); });
}

std::string variable_list(const std::vector<int>& joints, const Chain& chain) {
  std::string out;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    if (k) out += k + 1 == joints.size() ? " and " : ", ";
    out += chain.joints[static_cast<std::size_t>(joints[k])].variable;
  }
  return out;
}

void classify(SingularityFunction& f, const JointRoles& roles, const Chain& chain) {
  const std::string vars = variable_list(f.joints, chain);
  const bool all_prismatic = std::all_of(f.joints.begin(), f.joints.end(), [&](int j) {
    return chain.joints[static_cast<std::size_t>(j)].type == JointType::prismatic;
  });
  if (!roles.wrist.empty() && subset(f.joints, roles.wrist)) {
    f.klass = FactorClass::wrist;
    f.meaning = "Wrist singularity (" + vars + "): two wrist axes line up, so the wrist loses one "
                "rotation and the aligned joints can turn against each other without moving the tool.";
  } else if (all_prismatic) {
    f.klass = FactorClass::prismatic;
    f.meaning = "Prismatic stroke singularity (" + vars + "): at this extension the sliding joint no "
                "longer adds an independent direction (e.g. the wrist centre reaches the shoulder axes).";
  } else if (roles.elbow && f.joints == std::vector<int>{*roles.elbow}) {
    f.klass = FactorClass::elbow;
    f.meaning = "Elbow singularity (" + vars + "): the arm is fully stretched or folded, so the wrist "
                "centre is on the boundary of the workspace and cannot move along the arm.";
  } else if (subset(f.joints, roles.arm)) {
    f.klass = FactorClass::shoulder;
    f.meaning = "Shoulder singularity (" + vars + "): the wrist centre lies over the first joint's "
                "axis, so turning the first joint no longer moves it in a new direction.";
  } else {
    f.klass = FactorClass::coupled;
    f.meaning = "Coupled singularity (" + vars + "): arm and wrist joints together lose a direction "
                "(a wrist offset couples them, as in the d5 term of UR arms).";
  }
}

}  // namespace

JointRoles joint_roles(const Kinematics& kin, const std::vector<TaskRow>& rows) {
  const Chain& chain = kin.chain();
  const int n = static_cast<int>(chain.size());
  JointRoles roles;
  // As many arm (positioning) joints as the task has linear rows, at most three.
  const int linear = static_cast<int>(std::count_if(rows.begin(), rows.end(), [](TaskRow r) { return row_index(r) < 3; }));
  const int arm_count = std::min({3, n, linear});
  for (int j = 0; j < n; ++j) (j < arm_count ? roles.arm : roles.wrist).push_back(j);
  // Elbow: the last revolute arm joint whose axis is parallel to the previous revolute joint's.
  for (int j = arm_count - 1; j >= 1 && !roles.elbow; --j) {
    if (chain.joints[static_cast<std::size_t>(j)].type != JointType::revolute) continue;
    int prev = j - 1;
    while (prev >= 0 && chain.joints[static_cast<std::size_t>(prev)].type != JointType::revolute) --prev;
    if (prev < 0) break;
    const Transform rel = kin.relative(kin.axis_frame(prev), kin.axis_frame(j));
    // Joint j's axis in prev's axis frame, parallel to prev's own axis there.
    const Vec3 w = cross(kin.joint_axis(prev), kin.axis_direction(rel, j), kin.ring());
    if (w[0].is_zero() && w[1].is_zero() && w[2].is_zero()) roles.elbow = j;
  }
  return roles;
}

DeterminantAnalysis analyze_determinant(const Kinematics& kin, const std::vector<TaskRow>& rows) {
  const Chain& chain = kin.chain();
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
  const SymbolicJacobian J = geometric_jacobian(kin, out.frame, about_wrist ? out.wrist_frame : std::nullopt);
  out.reference_point = about_wrist ? "wrist centre (origin of frame " + std::to_string(*out.wrist_frame) + ")"
                                    : J.reference_point;
  const ExMatrix M = select_rows(J, rows);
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
    out.loose_components = f.loose_components;
  }
  out.degenerate = f.zero;
  for (const TrigFactor& t : f.factors) {
    SingularityFunction s;
    s.expression = t.expression;
    s.display = compact_angles(t.expression, ring);
    s.multiplicity = t.multiplicity;
    s.joints = ring.joints_in(t.expression);
    s.components = t.components;
    classify(s, out.roles, chain);
    out.factors.push_back(std::move(s));
  }
  evaluate_in_field(out, ring);
  out.factor_seconds = seconds_since(t0);
  return out;
}

}  // namespace singscope::symbolic
