// The exact model of a serial manipulator: every later stage reads a `const Chain&` and never
// changes it. Lengths, angles and limits are exact GiNaC expressions (rationals, pi, named
// parameters); joint variables and parameters are the process-wide symbols of symbols.hpp.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "singscope/vocabulary/errors.hpp"
#include "singscope/vocabulary/kinds.hpp"
#include "singscope/vocabulary/source_location.hpp"

namespace singscope::manipulators {

/// The constant part of one DH row. For a revolute joint the variable adds to `theta` (so
/// `theta` is an offset), for a prismatic joint to `d`. In the modified convention a joint's row
/// holds alpha_{i-1} and a_{i-1} (docs/dh-files.md).
struct DhRow {
  GiNaC::ex a = 0, alpha = 0, d = 0, theta = 0;
};

/// A vector of three exact expressions (x, y, z).
using Vec3 = std::array<GiNaC::ex, 3>;

/// The geometry of a URDF joint: the fixed transform from the parent frame, Trans(xyz) Rot_rpy
/// with Rot_rpy = Rz(yaw) Ry(pitch) Rx(roll), then the motion about (revolute) or along
/// (prismatic) `axis`, a unit vector with rational components expressed in the frame after the
/// origin. Entries are exact: decimals are rationals, near multiples of pi/2 are exact multiples.
struct OriginAxis {
  Vec3 xyz{0, 0, 0};
  Vec3 rpy{0, 0, 0};  ///< roll, pitch, yaw
  Vec3 axis{0, 0, 1};
  /// Fixed joints folded into this origin: transforms Trans(xyz) Rot_rpy applied before it, base
  /// side first (empty when the fold was exact arithmetic on xyz alone).
  std::vector<std::array<Vec3, 2>> fixed_before;
  std::string name;  ///< the URDF joint's name (for reports); may be empty
};

/// Range of a joint variable for numeric sampling; default [-pi, pi] (R) or [-1, 1] (P).
struct Limits {
  GiNaC::ex lo, hi;
};

/// One joint. Its geometry is a DH row, or (URDF arms) a fixed origin plus an axis; every
/// consumer goes through symbolic/kinematics (or the numeric view of to_numeric).
struct Joint {
  JointType type = JointType::revolute;
  std::string variable;                   ///< name of the joint variable (q1 ... qn unless given)
  DhRow dh;                               ///< used when origin_axis is empty
  std::optional<OriginAxis> origin_axis;  ///< URDF geometry; when set, `dh` is unused (all zero)
  Limits limits;
  SourceLocation where;  ///< where the joint was defined (for messages); empty for built-ins
};

/// A named constant of the design. Without a value it stays purely symbolic; with one, the value
/// decides the design's own verdicts and drives numeric checks (symbolic results keep the name).
struct Parameter {
  std::string name;
  std::optional<GiNaC::ex> value;  ///< exact
  SourceLocation where;
};

struct Chain {
  std::string name;
  std::string description;  ///< one line (catalogue arms), may be empty
  std::string source;       ///< where the numbers come from (catalogue arms), may be empty
  Convention convention = Convention::standard;
  std::vector<Parameter> parameters;
  std::vector<Joint> joints;  ///< base to tip
  std::optional<DhRow> tool;  ///< fixed transform after the last joint (standard form)
  /// URDF arms: the fixed transform after the last moving joint (the composed fixed joints up to
  /// the tip link; its axis is unused). Applied after `tool` if both were set.
  std::optional<OriginAxis> tool_origin;
  /// What was assumed while reading the input (e.g. an rpy angle snapped to pi/2), one sentence
  /// each, for the report. Each of `warnings` is one of them too (Diagnostic::located).
  std::vector<std::string> assumptions;
  /// What the reader noticed in valid input, with its location: likely mistakes
  /// (Severity::warning, e.g. degrees written without `deg`) and values that could be written
  /// exactly (Severity::note, e.g. 1.0472 for pi/3). The program prints them on stderr.
  std::vector<Diagnostic> warnings;
  /// |written - taken| in radians of each decimal angle snapped to a multiple of pi/4 while
  /// reading (angle_snapping.hpp), for the bound on the change of J (snap_change_bound).
  std::vector<double> snapped_angles;
  std::optional<std::vector<TaskRow>>
      task;  ///< explicit task rows; nullopt: docs/dh-files.md default rule

  std::size_t size() const { return joints.size(); }
  /// The joint variables' symbols, in joint order.
  std::vector<GiNaC::symbol> variables() const;
  /// Parameter symbol -> value, for the parameters that have one.
  GiNaC::exmap parameter_values() const;
  const Parameter* find_parameter(const std::string& name) const;
  /// True if some joint (or the tool) is given by an origin and an axis (URDF) rather than DH.
  bool has_origin_axis() const;
};

/// Exact structural equality (names, types, expressions compared after expansion).
bool same_model(const Chain& a, const Chain& b);

}  // namespace singscope::manipulators
