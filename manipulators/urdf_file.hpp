// URDF files (ROS robot descriptions) to the exact model: one serial chain of the link tree, its
// joints given by origin and axis (chain.hpp OriginAxis), every problem an InputError naming the
// offending joint or link.
#pragma once

#include <string>
#include <string_view>

#include "manipulators/chain.hpp"

namespace singscope {

/// Which serial chain of a URDF tree to take: from link `base` to link `tip`. Empty `base` is the
/// tree's root; empty `tip` is the single leaf below the base (a branching tree is an error that
/// lists the leaves).
struct UrdfChainOptions {
  std::string base, tip;
};

/// Largest angle error (rad) by which an rpy angle is still taken as its nearest multiple of pi/2.
inline constexpr double urdf_right_angle_tolerance = 1e-9;
/// An rpy angle closer than this to k pi/2 but beyond the tolerance stays as it is, and
/// Chain::assumptions says so (a right angle written with too few digits, e.g. 1.570796325).
inline constexpr double urdf_near_right_angle = 1e-6;

/// Parses URDF text (checked by urdfdom; numbers re-read from the attribute texts so decimals
/// become exact rationals). Revolute, continuous and prismatic joints become origin-axis joints
/// with variables q1 ... qn; fixed joints fold into the next origin, those after the last moving
/// joint into Chain::tool_origin. An rpy angle within urdf_right_angle_tolerance of k pi/2 becomes
/// k pi/2 exactly and Chain::assumptions says so (as it does for an angle within
/// urdf_near_right_angle that is not snapped). Floating, planar and mimic joints on the chain,
/// axes without a rational length, malformed XML, missing links and cycles are InputErrors whose
/// messages name the element (with its line when known); `file` names the input.
Chain parse_urdf(std::string_view text, const std::string& file = "<input>", const UrdfChainOptions& options = {});

/// Reads and parses a URDF file; a missing or unreadable file is an InputError, one larger than
/// max_dh_file_bytes a LimitError.
Chain load_urdf_file(const std::string& path, const UrdfChainOptions& options = {});

}  // namespace singscope
