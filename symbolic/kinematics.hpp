// Forward kinematics in the trig ring: the link transforms of both DH conventions and the tool,
// and the pose of any frame relative to any other (DESIGN.md item 2).
#pragma once

#include <array>
#include <vector>

#include "manipulators/chain.hpp"
#include "symbolic/trig_ring.hpp"

namespace singscope::symbolic {

using Vec3 = std::array<GiNaC::ex, 3>;
using Mat3 = std::array<Vec3, 3>;  ///< row-major: m[row][col]

/// A rigid transform x -> R x + p with ring-element entries in normal form.
struct Transform {
  Mat3 R;
  Vec3 p;
  static Transform identity();
};

/// The chain's frames 0 (base) ... n, plus n+1 for the tool when there is one: frame k's pose
/// in the base is A_1 ... A_k, with
///   standard: A_i = Rot_z(theta_i) Trans_z(d_i) Trans_x(a_i) Rot_x(alpha_i)
///   modified: A_i = Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(theta_i) Trans_z(d_i)
/// (CONTRACT 4.1; theta_i = offset + q_i for R, d_i = offset + q_i for P).
class Kinematics {
 public:
  Kinematics(const Chain& chain, TrigRing& ring);

  /// Number of the last frame: n, or n + 1 with a tool.
  int end_frame() const { return static_cast<int>(links_.size()); }
  /// Frame whose z axis is joint j's axis (0-based j): j for standard DH, j + 1 for modified.
  int axis_frame(int joint) const;
  /// Pose of frame `to` expressed in frame `from` (either may be 0 ... end_frame()).
  Transform relative(int from, int to) const;
  /// Pose of the last frame (or tool) in the base frame.
  Transform forward() const { return relative(0, end_frame()); }
  const TrigRing& ring() const { return ring_; }
  const Chain& chain() const { return chain_; }

 private:
  const Chain& chain_;
  TrigRing& ring_;
  std::vector<Transform> links_;  ///< A_1 ... A_n (+ tool)
};

/// Composition a * b (apply b, then a), entries in normal form.
Transform compose(const Transform& a, const Transform& b, const TrigRing& ring);
/// Inverse [R^T, -R^T p].
Transform inverse(const Transform& t, const TrigRing& ring);
Vec3 cross(const Vec3& a, const Vec3& b, const TrigRing& ring);
Vec3 rotate(const Mat3& R, const Vec3& v, const TrigRing& ring);
Vec3 subtract(const Vec3& a, const Vec3& b, const TrigRing& ring);

}  // namespace singscope::symbolic
