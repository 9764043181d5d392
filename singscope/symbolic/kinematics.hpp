// Forward kinematics in the trig ring: the link transforms of both DH conventions and the tool,
// and the pose of any frame relative to any other.
#pragma once

#include <array>
#include <vector>

#include "singscope/manipulators/chain.hpp"
#include "singscope/symbolic/trig_ring.hpp"

namespace singscope::symbolic {

using singscope::manipulators::Vec3;             // manipulators/chain.hpp
using Mat3 = std::array<manipulators::Vec3, 3>;  ///< row-major: m[row][col]

/// A rigid transform x -> R x + p with ring-element entries in normal form.
struct Transform {
  Mat3 R;
  manipulators::Vec3 p;
  static Transform identity();
};

/// The chain's frames 0 (base) ... n, plus n+1 for the tool when there is one: frame k's pose
/// in the base is A_1 ... A_k, with
///   standard: A_i = Rot_z(theta_i) Trans_z(d_i) Trans_x(a_i) Rot_x(alpha_i)
///   modified: A_i = Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(theta_i) Trans_z(d_i)
/// (docs/dh-files.md; theta_i = offset + q_i for R, d_i = offset + q_i for P), and for a joint
/// given by an origin and an axis k (URDF)
///   A_i = Trans(xyz_i) Rot_z(yaw_i) Rot_y(pitch_i) Rot_x(roll_i) Motion_i,
/// Motion_i the rotation by q_i about k (Rodrigues) or the translation q_i k. Such a joint's axis
/// passes through the origin of frame i and is k in frame i's coordinates (the motion leaves
/// its own axis fixed). The tool is a DH row (standard form), a URDF origin, or both in turn.
class Kinematics {
 public:
  Kinematics(const manipulators::Chain& chain, TrigRing& ring);

  /// Number of the last frame: n, or n + 1 with a tool.
  int end_frame() const { return static_cast<int>(links_.size()); }
  /// Frame whose origin lies on joint j's axis and in which the axis is joint_axis(j) (0-based j):
  /// j for standard DH, j + 1 for modified DH and for origin-axis (URDF) joints.
  int axis_frame(int joint) const;
  /// Direction of joint j's axis in axis_frame(j) coordinates: (0, 0, 1) for DH joints, the
  /// URDF axis otherwise.
  manipulators::Vec3 joint_axis(int joint) const;
  /// Joint j's axis direction given the pose of axis_frame(j) in some frame K (result in K):
  /// the z column for DH joints, R k otherwise.
  manipulators::Vec3 axis_direction(const Transform& axis_pose, int joint) const;
  /// Pose of frame `to` expressed in frame `from` (either may be 0 ... end_frame()). Products
  /// A_from ... A_k are kept, so each is composed once however often it is asked for (not
  /// thread-safe, like the GiNaC expressions it holds).
  Transform relative(int from, int to) const;
  /// Pose of the last frame (or tool) in the base frame.
  Transform forward() const { return relative(0, end_frame()); }
  const TrigRing& ring() const { return ring_; }
  const manipulators::Chain& chain() const { return chain_; }

 private:
  const manipulators::Chain& chain_;
  TrigRing& ring_;
  std::vector<Transform> links_;  ///< A_1 ... A_n (+ tool)
  /// products_[from][k] = A_(from+1) ... A_(from+k+1), filled on demand.
  mutable std::vector<std::vector<Transform>> products_;
};

/// Composition a * b (apply b, then a), entries in normal form.
Transform compose(const Transform& a, const Transform& b, const TrigRing& ring);
/// Inverse [R^T, -R^T p].
Transform inverse(const Transform& t, const TrigRing& ring);
manipulators::Vec3 cross(const manipulators::Vec3& a, const manipulators::Vec3& b,
                         const TrigRing& ring);
manipulators::Vec3 rotate(const Mat3& R, const manipulators::Vec3& v, const TrigRing& ring);
manipulators::Vec3 subtract(const manipulators::Vec3& a, const manipulators::Vec3& b,
                            const TrigRing& ring);

}  // namespace singscope::symbolic
