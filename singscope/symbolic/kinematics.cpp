#include "singscope/symbolic/kinematics.hpp"

#include <algorithm>

#include "singscope/manipulators/symbols.hpp"

namespace singscope::symbolic {

using GiNaC::ex;

Transform Transform::identity() {
  Transform t;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.R[i][j] = i == j ? 1 : 0;
    t.p[i] = 0;
  }
  return t;
}

Transform compose(const Transform& a, const Transform& b, const TrigRing& ring) {
  Transform out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      out.R[i][j] =
          ring.normal_form(a.R[i][0] * b.R[0][j] + a.R[i][1] * b.R[1][j] + a.R[i][2] * b.R[2][j]);
    out.p[i] =
        ring.normal_form(a.R[i][0] * b.p[0] + a.R[i][1] * b.p[1] + a.R[i][2] * b.p[2] + a.p[i]);
  }
  return out;
}

Transform inverse(const Transform& t, const TrigRing& ring) {
  Transform out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.R[i][j] = t.R[j][i];
  for (int i = 0; i < 3; ++i)
    out.p[i] =
        ring.normal_form(-(out.R[i][0] * t.p[0] + out.R[i][1] * t.p[1] + out.R[i][2] * t.p[2]));
  return out;
}

manipulators::Vec3 cross(const manipulators::Vec3& a, const manipulators::Vec3& b,
                         const TrigRing& ring) {
  return {ring.normal_form(a[1] * b[2] - a[2] * b[1]), ring.normal_form(a[2] * b[0] - a[0] * b[2]),
          ring.normal_form(a[0] * b[1] - a[1] * b[0])};
}

manipulators::Vec3 rotate(const Mat3& R, const manipulators::Vec3& v, const TrigRing& ring) {
  manipulators::Vec3 out;
  for (int i = 0; i < 3; ++i)
    out[i] = ring.normal_form(R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2]);
  return out;
}

manipulators::Vec3 subtract(const manipulators::Vec3& a, const manipulators::Vec3& b,
                            const TrigRing& ring) {
  return {ring.normal_form(a[0] - b[0]), ring.normal_form(a[1] - b[1]),
          ring.normal_form(a[2] - b[2])};
}

namespace {

Transform rot_z(const std::pair<ex, ex>& cs) {
  Transform t = Transform::identity();
  const auto& [c, s] = cs;
  t.R = {manipulators::Vec3{c, -s, 0}, manipulators::Vec3{s, c, 0},
         manipulators::Vec3{ex(0), ex(0), ex(1)}};
  return t;
}

Transform rot_x(const std::pair<ex, ex>& cs) {
  Transform t = Transform::identity();
  const auto& [c, s] = cs;
  t.R = {manipulators::Vec3{ex(1), ex(0), ex(0)}, manipulators::Vec3{ex(0), c, -s},
         manipulators::Vec3{ex(0), s, c}};
  return t;
}

Transform trans(const ex& x, const ex& y, const ex& z) {
  Transform t = Transform::identity();
  t.p = {x, y, z};
  return t;
}

Transform rot_y(const std::pair<ex, ex>& cs) {
  Transform t = Transform::identity();
  const auto& [c, s] = cs;
  t.R = {manipulators::Vec3{c, ex(0), s}, manipulators::Vec3{ex(0), ex(1), ex(0)},
         manipulators::Vec3{-s, ex(0), c}};
  return t;
}

/// Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll).
Transform xyz_rpy(const manipulators::Vec3& xyz, const manipulators::Vec3& rpy, TrigRing& ring) {
  const Transform r =
      compose(compose(rot_z(ring.cos_sin(rpy[2])), rot_y(ring.cos_sin(rpy[1])), ring),
              rot_x(ring.cos_sin(rpy[0])), ring);
  return compose(trans(ring.with_radical_constants(xyz[0]), ring.with_radical_constants(xyz[1]),
                       ring.with_radical_constants(xyz[2])),
                 r, ring);
}

/// A URDF origin: the folded fixed transforms, then its own.
Transform origin(const manipulators::OriginAxis& g, TrigRing& ring) {
  Transform t = Transform::identity();
  for (const auto& f : g.fixed_before) t = compose(t, xyz_rpy(f[0], f[1], ring), ring);
  return compose(t, xyz_rpy(g.xyz, g.rpy, ring), ring);
}

/// Rotation by the angle with ring pair (c, s) about the unit axis k (Rodrigues):
/// R = c I + s [k]x + (1 - c) k k^T.
Transform rot_axis(const manipulators::Vec3& k, const std::pair<ex, ex>& cs, const TrigRing& ring) {
  const auto& [c, s] = cs;
  const ex K[3][3] = {{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}};
  Transform t = Transform::identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      t.R[i][j] = ring.normal_form((i == j ? c : ex(0)) + s * K[i][j] + (1 - c) * k[i] * k[j]);
  return t;
}

/// The DH link transform with the given (theta, d, a, alpha).
Transform link(Convention conv, const ex& theta, const ex& d, const ex& a, const ex& alpha,
               TrigRing& ring) {
  const Transform rz = rot_z(ring.cos_sin(theta)), tz = trans(0, 0, ring.with_radical_constants(d)),
                  tx = trans(ring.with_radical_constants(a), 0, 0), rx = rot_x(ring.cos_sin(alpha));
  if (conv == Convention::standard)
    return compose(compose(rz, tz, ring), compose(tx, rx, ring), ring);
  return compose(compose(rx, tx, ring), compose(rz, tz, ring), ring);
}

}  // namespace

Kinematics::Kinematics(const manipulators::Chain& chain, TrigRing& ring)
    : chain_(chain), ring_(ring) {
  for (const manipulators::Joint& j : chain.joints) {
    const GiNaC::symbol& q = manipulators::symbol_named(j.variable);
    const bool revolute = j.type == JointType::revolute;
    if (j.origin_axis) {
      const manipulators::Vec3& k = j.origin_axis->axis;
      const Transform motion =
          revolute ? rot_axis(k, ring.cos_sin(q), ring) : trans(q * k[0], q * k[1], q * k[2]);
      links_.push_back(compose(origin(*j.origin_axis, ring), motion, ring));
      continue;
    }
    links_.push_back(link(chain.convention, revolute ? j.dh.theta + q : j.dh.theta,
                          revolute ? j.dh.d : j.dh.d + q, j.dh.a, j.dh.alpha, ring));
  }
  if (chain.tool)
    links_.push_back(link(Convention::standard, chain.tool->theta, chain.tool->d, chain.tool->a,
                          chain.tool->alpha, ring));
  if (chain.tool_origin) {
    const Transform t = origin(*chain.tool_origin, ring);
    if (chain.tool)
      links_.back() = compose(links_.back(), t, ring);
    else
      links_.push_back(t);
  }
}

int Kinematics::axis_frame(int joint) const {
  if (chain_.joints[static_cast<std::size_t>(joint)].origin_axis) return joint + 1;
  return chain_.convention == Convention::standard ? joint : joint + 1;
}

manipulators::Vec3 Kinematics::joint_axis(int joint) const {
  const auto& g = chain_.joints[static_cast<std::size_t>(joint)].origin_axis;
  return g ? g->axis : manipulators::Vec3{0, 0, 1};
}

manipulators::Vec3 Kinematics::axis_direction(const Transform& axis_pose, int joint) const {
  const manipulators::Vec3 k = joint_axis(joint);
  if (k[0].is_zero() && k[1].is_zero() && (k[2] - 1).is_zero())
    return {axis_pose.R[0][2], axis_pose.R[1][2], axis_pose.R[2][2]};
  return rotate(axis_pose.R, k, ring_);
}

Transform Kinematics::relative(int from, int to) const {
  const int low = std::min(from, to), high = std::max(from, to);
  if (low == high) return Transform::identity();
  if (products_.empty()) products_.resize(links_.size());
  // The same compositions, in the same order, as composing link by link from the identity.
  std::vector<Transform>& row = products_[static_cast<std::size_t>(low)];
  if (row.empty())
    row.push_back(compose(Transform::identity(), links_[static_cast<std::size_t>(low)], ring_));
  while (static_cast<int>(row.size()) < high - low)
    row.push_back(compose(row.back(), links_[static_cast<std::size_t>(low) + row.size()], ring_));
  const Transform& t = row[static_cast<std::size_t>(high - low - 1)];
  return to > from ? t : inverse(t, ring_);
}

}  // namespace singscope::symbolic
