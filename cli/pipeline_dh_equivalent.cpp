// The equivalent DH tables of a URDF chain for the report (manipulators/dh_equivalent.hpp), each
// checked against the chain by the compiled kinematics: the same tool pose and geometric Jacobian
// at seeded random configurations after the joint-offset map, hence the same det J and the same
// singularity functions. A table that fails the check is not shown as one.
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <sstream>

#include "cli/pipeline_detail.hpp"
#include "manipulators/decimal_text.hpp"
#include "manipulators/dh_equivalent.hpp"
#include "manipulators/to_numeric.hpp"
#include "numeric/chain_evaluator.hpp"
#include "symbolic/expression_text.hpp"

namespace singscope::pipeline::detail {

namespace {

/// Configurations compared, and the largest difference (relative to the arm's reach for lengths)
/// still taken as rounding.
constexpr int equivalence_configurations = 16;
constexpr double equivalence_tolerance = 1e-9;

Eigen::Matrix3d rpy_matrix(const Vec3& rpy) {
  auto v = [](const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); };
  return (Eigen::AngleAxisd(v(rpy[2]), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(v(rpy[1]), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(v(rpy[0]), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Geometric Jacobian in the base frame (the compiled one divides its v rows by the reach and
/// multiplies prismatic columns by it).
Eigen::MatrixXd jacobian_of(const numeric::CompiledChain& c, const std::vector<double>& q) {
  Eigen::MatrixXd j = numeric::jacobian(c, q);
  for (int col = 0; col < c.joint_count(); ++col)
    if (c.joints[static_cast<std::size_t>(col)].type == JointType::revolute)
      j.col(col).head(3) *= c.reach;
  return j;
}

/// The largest difference in tool pose and Jacobian between `chain` at q and the table at sign * q,
/// over seeded random configurations within the chain's limits.
double largest_difference(const Chain& chain, const DhEquivalent& e, bool orientation) {
  const std::vector<TaskRow> rows(all_task_rows.begin(), all_task_rows.end());
  const numeric::CompiledChain ci = numeric::compile(to_numeric(chain, rows)), cd = numeric::compile(to_numeric(*e.chain, rows));
  const Eigen::Matrix3d residual = e.tip_rotation ? rpy_matrix(*e.tip_rotation) : Eigen::Matrix3d::Identity();
  const double scale = std::max({1.0, ci.reach, cd.reach});
  std::mt19937_64 rng(1);
  double largest = 0;
  for (int n = 0; n < equivalence_configurations; ++n) {
    std::vector<double> q, qt;
    for (std::size_t i = 0; i < chain.size(); ++i) {
      q.push_back(std::uniform_real_distribution<double>(ci.lower[i], ci.upper[i])(rng));
      qt.push_back(e.map[i].sign * q.back());
    }
    const Eigen::Matrix4d ti = numeric::forward_kinematics(ci, q), td = numeric::forward_kinematics(cd, qt);
    largest = std::max(largest, (ti.block<3, 1>(0, 3) - td.block<3, 1>(0, 3)).norm() / scale);
    if (orientation) largest = std::max(largest, (ti.block<3, 3>(0, 0) - td.block<3, 3>(0, 0) * residual).norm());
    Eigen::MatrixXd ji = jacobian_of(ci, q), jd = jacobian_of(cd, qt);
    for (std::size_t i = 0; i < chain.size(); ++i) jd.col(static_cast<Eigen::Index>(i)) *= e.map[i].sign;
    ji.topRows(3) /= scale;
    jd.topRows(3) /= scale;
    largest = std::max(largest, (ji - jd).cwiseAbs().maxCoeff());
  }
  return largest;
}

JointReport row_report(const Joint& j) {
  return {std::string(to_string(j.type)), j.variable, number_text(j.dh.a), number_text(j.dh.alpha), number_text(j.dh.d),
          number_text(j.dh.theta), number_text(j.limits.lo).text, number_text(j.limits.hi).text};
}

}  // namespace

ExprText number_text(const GiNaC::ex& e) {
  const std::string decimal = to_decimal_string(e);
  if (decimal.find_first_not_of("-0123456789.") == std::string::npos) return {decimal, decimal};
  return text_of(e);
}

void add_equivalent_dh(ManipulatorReport& m, const Chain& chain) {
  for (Convention conv : {Convention::standard, Convention::modified}) {
    EquivalentDhReport r;
    r.convention = std::string(to_string(conv));
    const DhEquivalent e = equivalent_dh(chain, conv);
    if (!e.chain) {
      r.why_not = e.why_not;
      m.equivalent_dh.push_back(std::move(r));
      continue;
    }
    const bool orientation = e.tip_rotation_text.empty() || e.tip_rotation.has_value();
    try {
      const double largest = largest_difference(chain, e, orientation);
      if (!(largest <= equivalence_tolerance)) {
        r.why_not = "the computed table does not reproduce the chain (difference " + short_number(largest, 2) +
                    " at a random configuration); this is a bug, please report it with the input";
        m.equivalent_dh.push_back(std::move(r));
        continue;
      }
      r.check = std::string("the same tool ") + (orientation ? "pose" : "position") + " and Jacobian as the chain at " +
                std::to_string(equivalence_configurations) +
                " random configurations after the joint-offset map (largest difference " + short_number(largest, 2) +
                "), so the same det J and singularity functions";
    } catch (const std::exception& err) {
      r.why_not = std::string("the table could not be checked numerically: ") + err.what();
      m.equivalent_dh.push_back(std::move(r));
      continue;
    }
    for (const Joint& j : e.chain->joints) r.joints.push_back(row_report(j));
    if (e.chain->tool)
      r.tool = JointReport{"", "", number_text(e.chain->tool->a), number_text(e.chain->tool->alpha), number_text(e.chain->tool->d),
                           number_text(e.chain->tool->theta), "", ""};
    for (const Parameter& p : e.chain->parameters)
      r.parameters.push_back({p.name, p.value ? std::optional<std::string>(symbolic::to_text(*p.value)) : std::nullopt});
    for (std::size_t i = 0; i < e.map.size(); ++i) r.map.push_back({chain.joints[i].variable, e.map[i].sign, number_text(e.map[i].offset)});
    r.tip_rotation = e.tip_rotation_text;
    r.notes = e.notes;
    m.equivalent_dh.push_back(std::move(r));
  }
}

}  // namespace singscope::pipeline::detail
