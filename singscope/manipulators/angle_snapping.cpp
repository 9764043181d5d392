#include "singscope/manipulators/angle_snapping.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "singscope/manipulators/chain.hpp"
#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/manipulators/to_numeric.hpp"

namespace singscope::manipulators {

std::optional<SnappedAngle> snap_angle(const GiNaC::ex& written, const AngleReading& reading) {
  if (reading.as_written || !GiNaC::is_a<GiNaC::numeric>(written)) return std::nullopt;
  const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(written);
  if (!v.is_rational() || v.is_zero()) return std::nullopt;
  const double x = v.to_double();
  const long k = std::lround(x / (M_PI / 4));
  const GiNaC::ex exact = GiNaC::numeric(k, 4) * GiNaC::Pi;
  const double difference =
      std::abs(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(written - exact)).to_double());
  if (!(difference <= reading.tolerance)) return std::nullopt;
  return SnappedAngle{exact, to_angle_string(exact), difference};
}

std::string snap_assumption(const std::string& what, const std::string& text,
                            const SnappedAngle& s) {
  std::ostringstream os;
  os.precision(2);
  os << what << " " << text << " taken as " << s.text << " exactly (difference " << s.difference
     << " rad; --angles as-written keeps it)";
  return os.str();
}

std::optional<double> looks_like_degrees(const GiNaC::ex& written) {
  if (!GiNaC::is_a<GiNaC::numeric>(written)) return std::nullopt;
  const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(written);
  if (!v.is_rational()) return std::nullopt;
  const double x = v.to_double();
  if (!(std::abs(x) > degrees_threshold)) return std::nullopt;
  return x * 180 / M_PI;
}

std::string degrees_sentence(const std::string& what, const std::string& text, double degrees) {
  std::ostringstream os;
  os << what << " = " << text << " is read in radians (" << std::fixed << std::setprecision(1)
     << degrees << " degrees)";
  return os.str();
}

std::optional<NearSixth> near_sixth(const GiNaC::ex& written, const AngleReading& reading) {
  if (reading.as_written || !GiNaC::is_a<GiNaC::numeric>(written)) return std::nullopt;
  const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(written);
  if (!v.is_rational() || v.is_zero()) return std::nullopt;
  const long k = std::lround(v.to_double() / (M_PI / 6));
  if (k % 3 == 0) return std::nullopt;  // a multiple of pi/2: the pi/4 rule's
  const GiNaC::ex exact = GiNaC::numeric(k, 6) * GiNaC::Pi;
  const double difference =
      std::abs(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(written - exact)).to_double());
  if (!(difference <= reading.tolerance)) return std::nullopt;
  return NearSixth{to_angle_string(exact), std::to_string(30 * k) + "deg", difference};
}

std::string near_sixth_sentence(const std::string& what, const std::string& text,
                                const NearSixth& n) {
  std::ostringstream os;
  os.precision(1);
  os << what << " = " << text << " is " << std::scientific << n.difference << " from " << n.text;
  return os.str();
}

std::string near_sixth_reason(const NearSixth& n) {
  return " (the cosine and sine of " + n.text + " are in Q(sqrt(3)))";
}

namespace {

double length(const Vec3& v, const Chain& chain) {
  double s = 0;
  for (const auto& x : v) s += std::pow(to_double(x, chain), 2);
  return std::sqrt(s);
}

double origin_reach(const OriginAxis& g, const Chain& chain) {
  double r = length(g.xyz, chain);
  for (const auto& f : g.fixed_before) r += length(f[0], chain);
  return r;
}

}  // namespace

std::optional<SnapBound> snap_change_bound(const Chain& chain) {
  if (chain.snapped_angles.empty()) return std::nullopt;
  double total = 0, reach = 0;
  for (double d : chain.snapped_angles) total += d;
  try {
    for (const Joint& j : chain.joints) {
      reach += j.origin_axis
                   ? origin_reach(*j.origin_axis, chain)
                   : std::abs(to_double(j.dh.a, chain)) + std::abs(to_double(j.dh.d, chain));
      if (j.type == JointType::prismatic)
        reach += std::max(std::abs(to_double(j.limits.lo, chain)),
                          std::abs(to_double(j.limits.hi, chain)));
    }
    if (chain.tool)
      reach +=
          std::abs(to_double(chain.tool->a, chain)) + std::abs(to_double(chain.tool->d, chain));
    if (chain.tool_origin) reach += origin_reach(*chain.tool_origin, chain);
  } catch (const std::exception&) {
    return std::nullopt;  // a length without a value
  }
  return SnapBound{chain.snapped_angles.size(), total, total * reach, reach};
}

std::string to_sentence(const SnapBound& b) {
  std::ostringstream os;
  os.precision(2);
  os << "the " << b.count << " snapped angle(s) (" << b.angular
     << " rad together) change J by at most " << b.angular << " in an angular entry and "
     << b.linear << " (length units) in a linear one, anywhere in the joint space (reach "
     << b.reach << ")";
  return os.str();
}

}  // namespace singscope::manipulators
