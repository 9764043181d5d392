// What a family of the singular set means, read off the kinematics at its witness (docs/report.md's
// `wrist` test): two revolute axes collinear there. Exact at an exact witness (the axes are exact
// vectors of the ring evaluated at rational cosines and sines); at an approximate witness the
// same test on 40-digit values, with a tolerance relative to the arm's size.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <utility>

#include "symbolic/kinematics.hpp"

namespace singscope::symbolic {

/// The first pair (i, j), i < j, of revolute joints whose axes are the same line at `point`
/// (values of the ring symbols). `exact`: the point is exact and the test is exact; else entries
/// are compared to zero within 1e-20 times the largest coordinate (lengths) or 1 (directions).
std::optional<std::pair<int, int>> collinear_revolute_axes(const Kinematics& kin,
                                                           const GiNaC::exmap& point, bool exact);

}  // namespace singscope::symbolic
