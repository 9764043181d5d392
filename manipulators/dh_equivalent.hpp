// The equivalent DH table of a chain given by URDF origins and axes (or by DH rows in the other
// convention), with the joint-offset map: the joint axes at the zero configuration are lines in the
// base frame, and consecutive lines fix the common normals, hence every DH parameter. Exact: when
// a value cannot be written or decided exactly the result says why instead of rounding.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "manipulators/chain.hpp"

namespace singscope {

/// DH joint coordinate (theta_i of a revolute, d_i of a prismatic joint) = sign * q + offset, q
/// the input chain's joint variable. The offset is the table's theta (R) or d (P) entry, so the
/// table's own joint variable is sign * q.
struct JointMap {
  int sign = 1;
  GiNaC::ex offset = 0;
};

struct DhEquivalent {
  Convention convention = Convention::standard;
  /// The DH chain, when one exists: DH rows only, the input's variable names (each standing for
  /// sign * q), limits mapped, the tool a DH row. Lengths that are not rational are named
  /// parameters (a3, d4, ...) with their exact values. Same task as the input.
  std::optional<Chain> chain;
  std::vector<JointMap> map;  ///< per joint (empty without a chain)
  /// Set when a DH tool cannot reach the tip link's orientation (modified convention): the rotation
  /// from the DH tool frame to the tip link's frame as exact roll, pitch, yaw, if they have an exact
  /// form. Positions, the Jacobian and the singularities do not depend on it.
  std::optional<Vec3> tip_rotation;
  std::string tip_rotation_text;   ///< that rotation in words (set whenever there is one)
  std::vector<std::string> notes;  ///< the conventions applied where the choice was free
  std::string why_not;             ///< why there is no exact table (when chain is empty)
};

/// The equivalent DH table of `chain` in `convention`. Frames, by the usual rules (Spong et al.
/// ch. 3 for standard, Craig ch. 3 for modified): frame 0 is the base (so in the standard convention
/// joint 1's axis must be the base z axis; in the modified one it must cross the base x axis at a
/// right angle); each z along its joint's axis, pointing the URDF axis's way (so sign = +1), except
/// that joint 1 keeps the base z when its axis lies along it (sign = -1 if the axis points down);
/// x along the common normal towards the next axis; for intersecting axes x = z_prev x z_next; for
/// parallel axes the normal through the previous origin (d = 0); for coincident axes x unchanged.
/// Standard: the last frame's z is the tip link's z axis, so the tool is a turn and a shift along
/// it (none when the tip frame is one DH step from frame n-1). Modified: theta_n = d_n = 0 and the
/// tool one DH step (none when the tip frame lies on axis n with z along it).
/// Exact arithmetic: rationals, square roots, right angles and the input's own constant angles
/// (treated as independent; a zero test they cannot settle, checked numerically, is a reason).
/// Parameters need values. Never throws for a valid chain: the reason lands in `why_not`.
DhEquivalent equivalent_dh(const Chain& chain, Convention convention);

/// The DH file (docs/dh-files.md) of the equivalent table, with comment lines for the joint-offset map
/// and any tip rotation it cannot hold; InputError with the reason when there is no table.
std::string equivalent_dh_file(const Chain& chain, Convention convention);

}  // namespace singscope
