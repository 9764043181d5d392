#include "symbolic/component_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace singscope::symbolic {

using GiNaC::ex;

namespace {

struct Line {
  Vec3 direction, point;
};

/// |v| is zero: exactly, or within `tolerance` in every coordinate.
bool vanishes(const Vec3& v, bool exact, double tolerance) {
  for (const ex& e : v) {
    if (exact) {
      if (!e.expand().is_zero()) return false;
    } else {
      const ex x = GiNaC::evalf(e);
      if (!GiNaC::is_a<GiNaC::numeric>(x) ||
          std::abs(GiNaC::ex_to<GiNaC::numeric>(x).to_double()) > tolerance)
        return false;
    }
  }
  return true;
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

std::optional<std::pair<int, int>> collinear_revolute_axes(const Kinematics& kin,
                                                           const GiNaC::exmap& point, bool exact) {
  const Chain& chain = kin.chain();
  const int n = static_cast<int>(chain.size());
  std::vector<std::optional<Line>> axes(static_cast<std::size_t>(n));
  double size = 0;
  for (int j = 0; j < n; ++j) {
    if (chain.joints[static_cast<std::size_t>(j)].type != JointType::revolute) continue;
    const Transform pose = kin.relative(0, kin.axis_frame(j));
    const Vec3 d = kin.axis_direction(pose, j);
    Line line;
    for (int k = 0; k < 3; ++k) {
      line.direction[static_cast<std::size_t>(k)] =
          d[static_cast<std::size_t>(k)].subs(point).expand();
      line.point[static_cast<std::size_t>(k)] =
          pose.p[static_cast<std::size_t>(k)].subs(point).expand();
      const ex x = GiNaC::evalf(line.point[static_cast<std::size_t>(k)]);
      if (GiNaC::is_a<GiNaC::numeric>(x))
        size = std::max(size, std::abs(GiNaC::ex_to<GiNaC::numeric>(x).to_double()));
    }
    axes[static_cast<std::size_t>(j)] = line;
  }
  const double length_tolerance = 1e-20 * std::max(size, 1.0), direction_tolerance = 1e-20;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const auto& a = axes[static_cast<std::size_t>(i)];
      const auto& b = axes[static_cast<std::size_t>(j)];
      if (!a || !b) continue;
      if (!vanishes(cross(a->direction, b->direction), exact, direction_tolerance)) continue;
      Vec3 offset;
      for (std::size_t k = 0; k < 3; ++k) offset[k] = b->point[k] - a->point[k];
      if (vanishes(cross(offset, a->direction), exact, length_tolerance)) return std::pair{i, j};
    }
  return std::nullopt;
}

}  // namespace singscope::symbolic
