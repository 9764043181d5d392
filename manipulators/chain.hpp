// The exact model of a serial manipulator: every later stage reads a `const Chain&` and never
// changes it. Lengths, angles and limits are exact GiNaC expressions (rationals, pi, named
// parameters); joint variables and parameters are the process-wide symbols of symbols.hpp.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "manipulators/kinds.hpp"
#include "manipulators/source_location.hpp"

namespace singscope {

/// The constant part of one DH row. For a revolute joint the variable adds to `theta` (so
/// `theta` is an offset), for a prismatic joint to `d`. In the modified convention a joint's row
/// holds alpha_{i-1} and a_{i-1} (CONTRACT 4.1).
struct DhRow {
  GiNaC::ex a = 0, alpha = 0, d = 0, theta = 0;
};

/// Range of a joint variable for numeric sampling; default [-pi, pi] (R) or [-1, 1] (P).
struct Limits {
  GiNaC::ex lo, hi;
};

/// One joint. Its geometry is a DH row today; a URDF joint (fixed origin plus axis) will be a
/// second alternative of the geometry, and every consumer goes through symbolic/kinematics.
struct Joint {
  JointType type = JointType::revolute;
  std::string variable;  ///< name of the joint variable (q1 ... qn unless given)
  DhRow dh;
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
  std::vector<Joint> joints;           ///< base to tip
  std::optional<DhRow> tool;           ///< fixed transform after the last joint (standard form)
  std::optional<std::vector<TaskRow>> task;  ///< explicit task rows; nullopt: CONTRACT 4.3 default rule

  std::size_t size() const { return joints.size(); }
  /// The joint variables' symbols, in joint order.
  std::vector<GiNaC::symbol> variables() const;
  /// Parameter symbol -> value, for the parameters that have one.
  GiNaC::exmap parameter_values() const;
  const Parameter* find_parameter(const std::string& name) const;
};

/// Exact structural equality (names, types, expressions compared after expansion).
bool same_model(const Chain& a, const Chain& b);

}  // namespace singscope
