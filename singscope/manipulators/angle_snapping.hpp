// Angles as real files write them: 1.57, 3.14159, -1.5708, 0.785. A decimal angle within a
// tolerance (default 1e-3 rad) of a multiple of pi/4 is taken as that multiple exactly, and the
// reader records the assumption with the file's text and the difference; `as_written` keeps
// every decimal exactly as written (as an exact rational). One rule for URDF rpy values and for
// DH files' alpha and theta.
#pragma once

#include <ginac/ginac.h>

#include <cmath>
#include <optional>
#include <string>

namespace singscope::manipulators {

/// How decimal angles are read (--angles, --angle-tolerance).
struct AngleReading {
  bool as_written = false;
  double tolerance = 1e-3;  ///< radians: |written - k pi/4| <= tolerance snaps to k pi/4
};

/// One decimal angle taken as a multiple of pi/4.
struct SnappedAngle {
  GiNaC::ex exact;        ///< k pi/4
  std::string text;       ///< k pi/4 as people write it: "pi/2", "-3*pi/4", "0"
  double difference = 0;  ///< |written - exact| in radians
};

/// The multiple of pi/4 that `written` (an exact rational number of radians) is taken as, or
/// nullopt: not a rational, already exact (0), beyond the tolerance, or `as_written`.
std::optional<SnappedAngle> snap_angle(const GiNaC::ex& written, const AngleReading& reading);

/// The sentence a reader records: "<what> <text> taken as pi/2 exactly (difference 3.7e-06 rad)".
std::string snap_assumption(const std::string& what, const std::string& text,
                            const SnappedAngle& s);

/// A constant angle or a revolute limit written as a plain number (a rational: no pi, no deg)
/// larger in size than this is taken for degrees written without `deg`: no twist, offset or rpy
/// angle needs more than a full turn, while 30, 45, 90 and 170 degrees all exceed it. The 0.01
/// rad above 2 pi keeps full turns written to a few decimals (UR arms' limits of +-6.2832 or
/// +-6.28318530718) quiet.
inline constexpr double degrees_threshold = 2 * M_PI + 0.01;

/// The value of `written` in degrees when it looks like degrees written as radians (above), or
/// nullopt. The value stays radians: this is for a warning.
std::optional<double> looks_like_degrees(const GiNaC::ex& written);

/// "<what> = <text> is read in radians (5156.6 degrees)", the start of that warning.
std::string degrees_sentence(const std::string& what, const std::string& text, double degrees);

/// A decimal angle within the tolerance of a multiple of pi/6 that is no multiple of pi/4 (pi/6,
/// pi/3, 2 pi/3, ...): kept as written (only multiples of pi/4 are snapped), so its cosine and
/// sine are named constants, while the multiple has them in Q(sqrt(3)).
struct NearSixth {
  std::string text;     ///< the multiple as people write it: "pi/3", "-5*pi/6"
  std::string degrees;  ///< the same in degrees as a DH file writes it: "60deg", "-150deg"
  double difference = 0;
};

/// The multiple of pi/6 `written` is near (above), or nullopt: not a rational, beyond the
/// tolerance, near a multiple of pi/4 as well, or `as_written` (every decimal meant as written).
std::optional<NearSixth> near_sixth(const GiNaC::ex& written, const AngleReading& reading);

/// "<what> = <text> is 2.4e-06 from pi/3", the start of that note.
std::string near_sixth_sentence(const std::string& what, const std::string& text,
                                const NearSixth& n);
/// " (the cosine and sine of pi/3 are in Q(sqrt(3)))", why the exact value helps.
std::string near_sixth_reason(const NearSixth& n);

struct Chain;
/// How much the snaps of chain.snapped_angles change J, anywhere in the joint space: turning one
/// constant rotation by d turns everything after it rigidly by d, so an angular entry of J moves
/// by at most |d| and a linear one by at most |d| R, R the reach (the sum of the link lengths,
/// offsets and prismatic strokes); the snaps add up. nullopt when nothing was snapped or a length
/// has no value.
struct SnapBound {
  std::size_t count = 0;
  double angular = 0;  ///< bound on |change| of an angular entry of J (sum of the differences)
  double linear = 0;   ///< bound on |change| of a linear entry (length units): angular * reach
  double reach = 0;
};
std::optional<SnapBound> snap_change_bound(const Chain& chain);
/// The bound as one sentence for the report's assumptions.
std::string to_sentence(const SnapBound& b);

}  // namespace singscope::manipulators
