#include "symbolic/kinematics.hpp"

#include "manipulators/symbols.hpp"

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
      out.R[i][j] = ring.normal_form(a.R[i][0] * b.R[0][j] + a.R[i][1] * b.R[1][j] + a.R[i][2] * b.R[2][j]);
    out.p[i] = ring.normal_form(a.R[i][0] * b.p[0] + a.R[i][1] * b.p[1] + a.R[i][2] * b.p[2] + a.p[i]);
  }
  return out;
}

Transform inverse(const Transform& t, const TrigRing& ring) {
  Transform out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.R[i][j] = t.R[j][i];
  for (int i = 0; i < 3; ++i)
    out.p[i] = ring.normal_form(-(out.R[i][0] * t.p[0] + out.R[i][1] * t.p[1] + out.R[i][2] * t.p[2]));
  return out;
}

Vec3 cross(const Vec3& a, const Vec3& b, const TrigRing& ring) {
  return {ring.normal_form(a[1] * b[2] - a[2] * b[1]), ring.normal_form(a[2] * b[0] - a[0] * b[2]),
          ring.normal_form(a[0] * b[1] - a[1] * b[0])};
}

Vec3 rotate(const Mat3& R, const Vec3& v, const TrigRing& ring) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = ring.normal_form(R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2]);
  return out;
}

Vec3 subtract(const Vec3& a, const Vec3& b, const TrigRing& ring) {
  return {ring.normal_form(a[0] - b[0]), ring.normal_form(a[1] - b[1]), ring.normal_form(a[2] - b[2])};
}

namespace {

Transform rot_z(const std::pair<ex, ex>& cs) {
  Transform t = Transform::identity();
  const auto& [c, s] = cs;
  t.R = {Vec3{c, -s, 0}, Vec3{s, c, 0}, Vec3{ex(0), ex(0), ex(1)}};
  return t;
}

Transform rot_x(const std::pair<ex, ex>& cs) {
  Transform t = Transform::identity();
  const auto& [c, s] = cs;
  t.R = {Vec3{ex(1), ex(0), ex(0)}, Vec3{ex(0), c, -s}, Vec3{ex(0), s, c}};
  return t;
}

Transform trans(const ex& x, const ex& y, const ex& z) {
  Transform t = Transform::identity();
  t.p = {x, y, z};
  return t;
}

/// The DH link transform with the given (theta, d, a, alpha).
Transform link(Convention conv, const ex& theta, const ex& d, const ex& a, const ex& alpha,
               TrigRing& ring) {
  const Transform rz = rot_z(ring.cos_sin(theta)), tz = trans(0, 0, d), tx = trans(a, 0, 0),
                  rx = rot_x(ring.cos_sin(alpha));
  if (conv == Convention::standard) return compose(compose(rz, tz, ring), compose(tx, rx, ring), ring);
  return compose(compose(rx, tx, ring), compose(rz, tz, ring), ring);
}

}  // namespace

Kinematics::Kinematics(const Chain& chain, TrigRing& ring) : chain_(chain), ring_(ring) {
  for (const Joint& j : chain.joints) {
    const GiNaC::symbol& q = symbol_named(j.variable);
    const bool revolute = j.type == JointType::revolute;
    links_.push_back(link(chain.convention, revolute ? j.dh.theta + q : j.dh.theta,
                          revolute ? j.dh.d : j.dh.d + q, j.dh.a, j.dh.alpha, ring));
  }
  if (chain.tool)
    links_.push_back(link(Convention::standard, chain.tool->theta, chain.tool->d, chain.tool->a,
                          chain.tool->alpha, ring));
}

int Kinematics::axis_frame(int joint) const {
  return chain_.convention == Convention::standard ? joint : joint + 1;
}

Transform Kinematics::relative(int from, int to) const {
  Transform t = Transform::identity();
  if (to >= from) {
    for (int k = from; k < to; ++k) t = compose(t, links_[static_cast<std::size_t>(k)], ring_);
    return t;
  }
  for (int k = to; k < from; ++k) t = compose(t, links_[static_cast<std::size_t>(k)], ring_);
  return inverse(t, ring_);
}

}  // namespace singscope::symbolic
