// CSV waypoints read as exact rationals (see trajectory_file.hpp).
#include "singscope/manipulators/trajectory_file.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/manipulators/suggest.hpp"
#include "singscope/manipulators/to_numeric.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::manipulators {

namespace {

struct Cell {
  std::string text;  ///< trimmed
  int column = 1;    ///< 1-based column of the cell's first character (after trimming)
};

std::vector<Cell> split_cells(const std::string& line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    std::size_t a = start, b = end;
    while (a < b && std::isspace(static_cast<unsigned char>(line[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(line[b - 1]))) --b;
    cells.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

bool blank_or_comment(const std::string& line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// The sign of e (exact expression, parameters substituted) as decided by a 40-digit evaluation;
// e is a rational minus a limit such as pi/2, so it is zero only when the limit is that rational.
int sign_of(const GiNaC::ex& e, const Chain& chain) {
  const GiNaC::ex v = e.subs(chain.parameter_values()).expand();
  if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_rational())
    return GiNaC::ex_to<GiNaC::numeric>(v).csgn();
  const int old_digits = static_cast<int>(GiNaC::Digits);
  GiNaC::Digits = 40;
  const GiNaC::ex f = GiNaC::evalf(v);
  GiNaC::Digits = static_cast<long>(old_digits);
  if (!GiNaC::is_a<GiNaC::numeric>(f) || !GiNaC::ex_to<GiNaC::numeric>(f).is_real()) return 0;
  return GiNaC::ex_to<GiNaC::numeric>(f).csgn();
}

// A limit in doubles for the quick comparison; NaN when it has no value.
double approximate(const GiNaC::ex& e, const Chain& chain) {
  try {
    return to_double(e, chain);
  } catch (const InputError&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

// v < limit (below) or v > limit (!below), decided in doubles when they are far apart, else
// exactly.
bool beyond(const GiNaC::numeric& v, const GiNaC::ex& limit, double approx, bool below,
            const Chain& chain) {
  const double d = v.to_double();
  if (std::isfinite(approx) && std::fabs(d - approx) > 1e-9 * (1 + std::fabs(approx)))
    return below ? d < approx : d > approx;
  return below ? sign_of(v - limit, chain) < 0 : sign_of(limit - v, chain) < 0;
}

}  // namespace

std::string read_trajectory_file(const std::string& path) {
  std::ifstream file;
  std::istream* in = &std::cin;
  if (path != "-") {
    file.open(path, std::ios::binary);
    if (!file)
      throw InputError("cannot open trajectory file '" + path + "'; expected a readable CSV file");
    in = &file;
  }
  std::string text;
  char buffer[65536];
  while (in->read(buffer, sizeof buffer) || in->gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in->gcount()));
    if (text.size() > max_trajectory_bytes)
      throw LimitError(path + ": the trajectory file is larger than " +
                       std::to_string(max_trajectory_bytes) +
                       " bytes; split it into several files");
  }
  if (in->bad()) throw InputError("cannot read trajectory file '" + path + "'");
  return text;
}

bool parse_decimal(const std::string& text, GiNaC::numeric& value) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  bool negative = false;
  if (i < n && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  std::string digits;
  long scale = 0;  // value = digits * 10^(exponent - scale)
  bool any = false;
  while (i < n && std::isdigit(static_cast<unsigned char>(text[i])))
    digits += text[i++], any = true;
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i])))
      digits += text[i++], ++scale, any = true;
  }
  if (!any) return false;
  long exponent = 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) eneg = text[i++] == '-';
    bool edigits = false;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) {
      exponent = exponent * 10 + (text[i++] - '0');
      edigits = true;
      if (exponent > 400) return false;
    }
    if (!edigits) return false;
    if (eneg) exponent = -exponent;
  }
  if (i != n || digits.size() > 400) return false;
  const std::size_t first = digits.find_first_not_of('0');
  const std::string significant = first == std::string::npos ? "0" : digits.substr(first);
  // Machine integers for the common short numbers (the fast path), CLN's otherwise.
  const GiNaC::numeric mantissa = significant.size() <= 18 ? GiNaC::numeric(std::stol(significant))
                                                           : GiNaC::numeric(significant.c_str());
  const long power = exponent - scale;
  GiNaC::numeric v;
  if (power >= -18 && power <= 18) {
    long ten = 1;
    for (long k = 0; k < (power < 0 ? -power : power); ++k) ten *= 10;
    v = power < 0 ? mantissa / GiNaC::numeric(ten) : mantissa * GiNaC::numeric(ten);
  } else {
    v = mantissa * GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(power));
  }
  value = negative ? -v : v;
  return true;
}

Trajectory parse_trajectory(const std::string& text, const std::string& file, const Chain& chain) {
  Trajectory out;
  out.file = file;
  const std::size_t n = chain.size();
  std::vector<std::string> names;  // what a header may say, for hints
  for (const Joint& j : chain.joints) {
    names.push_back(j.variable);
    if (j.origin_axis && !j.origin_axis->name.empty()) names.push_back(j.origin_axis->name);
  }
  std::vector<double> lo_approx, hi_approx;
  for (const Joint& j : chain.joints) {
    lo_approx.push_back(approximate(j.limits.lo, chain));
    hi_approx.push_back(approximate(j.limits.hi, chain));
  }
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool have_header = false;
  std::vector<int> column_joint;  // per CSV column: joint index, or -1 for t
  std::vector<Diagnostic> problems;
  auto fail = [&](int line_no, int col, const std::string& message) {
    problems.push_back({SourceLocation{file, line_no, col}, message});
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (blank_or_comment(line)) continue;
    const std::vector<Cell> cells = split_cells(line);
    if (!have_header) {
      have_header = true;
      std::vector<int> seen(n, 0);
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const Cell& cell = cells[c];
        if (c == 0 && (cell.text == "t" || cell.text == "time")) {
          out.has_time = true;
          column_joint.push_back(-1);
          continue;
        }
        int found = -1;
        for (std::size_t j = 0; j < n; ++j) {
          const Joint& joint = chain.joints[j];
          if (cell.text == joint.variable ||
              (joint.origin_axis && !joint.origin_axis->name.empty() &&
               cell.text == joint.origin_axis->name))
            found = static_cast<int>(j);
        }
        if (found < 0) {
          fail(line_number, cell.column,
               cell.text.empty()
                   ? "empty column name in the header; expected a joint variable, e.g. q1,...,q" +
                         std::to_string(n)
                   : "'" + cell.text + "' is not a joint of " + chain.name +
                         did_you_mean(cell.text, names) +
                         " (the header names the joint variables, e.g. q1,...,q" +
                         std::to_string(n) + ")");
        } else if (seen[static_cast<std::size_t>(found)]++) {
          fail(line_number, cell.column, "joint '" + cell.text + "' appears twice in the header");
        }
        column_joint.push_back(found);
      }
      for (std::size_t j = 0; j < n; ++j)
        if (!seen[j] && problems.empty())
          fail(line_number, 1,
               "the header has no column for joint " + chain.joints[j].variable +
                   "; every joint needs one");
      if (!problems.empty()) throw InputError(problems);
      continue;
    }
    if (cells.size() != column_joint.size()) {
      fail(line_number,
           cells.size() > column_joint.size() ? cells[column_joint.size()].column
                                              : static_cast<int>(line.size()) + 1,
           "expected " + std::to_string(column_joint.size()) + " columns as in the header, found " +
               std::to_string(cells.size()));
      if (problems.size() >= 20) break;
      continue;
    }
    if (out.waypoints.size() >= max_waypoints)
      throw LimitError("the trajectory has more than " + std::to_string(max_waypoints) +
                       " waypoints; split it into several files");
    std::vector<GiNaC::numeric> q(n);
    GiNaC::numeric t;
    bool ok = true;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      GiNaC::numeric v;
      if (!parse_decimal(cells[c].text, v)) {
        fail(line_number, cells[c].column,
             "'" + cells[c].text +
                 "' is not a decimal number (radians, or metres for a prismatic joint; "
                 "at most 400 digits and exponents up to 400)");
        ok = false;
        continue;
      }
      const int j = column_joint[c];
      if (j < 0) {
        t = v;
        continue;
      }
      const Joint& joint = chain.joints[static_cast<std::size_t>(j)];
      const auto uj = static_cast<std::size_t>(j);
      if (beyond(v, joint.limits.lo, lo_approx[uj], true, chain) ||
          beyond(v, joint.limits.hi, hi_approx[uj], false, chain)) {
        fail(line_number, cells[c].column,
             joint.variable + " = " + cells[c].text + " is outside the joint limits [" +
                 to_angle_string(joint.limits.lo) + ", " + to_angle_string(joint.limits.hi) + "]");
        ok = false;
      }
      q[static_cast<std::size_t>(j)] = v;
    }
    if (problems.size() >= 20) break;
    if (!ok) continue;
    out.waypoints.push_back(std::move(q));
    out.lines.push_back(line_number);
    if (out.has_time) out.times.push_back(t);
  }
  if (!problems.empty()) throw InputError(problems);
  if (!have_header)
    throw InputError("the trajectory is empty; expected a header line q1,...,qn", {file, 1, 1});
  if (out.waypoints.size() < 2)
    throw InputError("the trajectory needs at least two waypoints (it has " +
                         std::to_string(out.waypoints.size()) + ")",
                     {file, line_number > 0 ? line_number : 1, 1});
  return out;
}

}  // namespace singscope::manipulators
