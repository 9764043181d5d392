#include "manipulators/angle_snapping.hpp"

#include <cmath>
#include <sstream>

namespace singscope {

namespace {

/// k pi/4 as people write it: "pi/4", "-pi/2", "3*pi/4", "pi".
std::string quarter_text(long k) {
  if (k == 0) return "0";
  long n = k, d = 4;
  while (d > 1 && n % 2 == 0) {
    n /= 2;
    d /= 2;
  }
  const std::string num = n == 1 ? "pi" : n == -1 ? "-pi" : std::to_string(n) + "*pi";
  return d == 1 ? num : num + "/" + std::to_string(d);
}

}  // namespace

std::optional<SnappedAngle> snap_angle(const GiNaC::ex& written, const AngleReading& reading) {
  if (reading.as_written || !GiNaC::is_a<GiNaC::numeric>(written)) return std::nullopt;
  const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(written);
  if (!v.is_rational() || v.is_zero()) return std::nullopt;
  const double x = v.to_double();
  const long k = std::lround(x / (M_PI / 4));
  const GiNaC::ex exact = GiNaC::numeric(k, 4) * GiNaC::Pi;
  const double difference = std::abs(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(written - exact)).to_double());
  if (!(difference <= reading.tolerance)) return std::nullopt;
  return SnappedAngle{exact, quarter_text(k), difference};
}

std::string snap_assumption(const std::string& what, const std::string& text, const SnappedAngle& s) {
  std::ostringstream os;
  os.precision(2);
  os << what << " " << text << " taken as " << s.text << " exactly (difference " << s.difference
     << " rad; --angles as-written keeps it)";
  return os.str();
}

}  // namespace singscope
