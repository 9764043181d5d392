// A double-precision view of a Chain for numeric/, which never sees GiNaC. Built from a Chain
// whose parameters all have values by to_numeric() (manipulators/to_numeric.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "manipulators/kinds.hpp"

namespace singscope {

struct NumericDhRow {
  double a = 0, alpha = 0, d = 0, theta = 0;  ///< constant parts, as in DhRow
};

struct NumericJoint {
  JointType type = JointType::revolute;
  NumericDhRow dh;
  double lo = 0, hi = 0;  ///< limits of the joint variable
};

struct NumericChain {
  std::string name;
  Convention convention = Convention::standard;
  std::vector<std::string> variables;
  std::vector<NumericJoint> joints;
  std::optional<NumericDhRow> tool;  ///< standard-form transform after the last joint
  std::vector<TaskRow> rows;         ///< resolved task rows (CONTRACT 4.3)
  /// Characteristic length used to scale the translational rows: the sum over joints of
  /// |a| + |d| (+ the tool's), or 1 when that is zero (pure wrists).
  double reach = 1;
};

}  // namespace singscope
