// yaml-cpp based reader and writer of DH files. The reader walks the YAML tree itself so that it
// can report unknown and duplicate keys (yaml-cpp keeps duplicates silently) with their positions.
#include "singscope/manipulators/dh_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/manipulators/expression.hpp"
#include "singscope/manipulators/input_file.hpp"
#include "singscope/manipulators/suggest.hpp"
#include "singscope/manipulators/yaml_documents.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::manipulators {

namespace {

/// The default name of joint `index` (1-based): q1 ... qn.
std::string default_variable(std::size_t index) {
  std::string name = std::to_string(index);
  name.insert(name.begin(), 'q');
  return name;
}

/// A key and its value inside a YAML map.
struct Entry {
  YAML::Node key, value;
};

class DhReader {
 public:
  DhReader(std::string_view text, const std::string& file, const AngleReading& angles)
      : text_(text), file_(file), angles_(angles) {}

  Chain read() {
    if (looks_like_xml(text_))
      throw InputError(
          "the file looks like URDF (XML), not a DH file; name it .urdf (or anything but "
          ".yaml/.yml), or give it on standard input",
          SourceLocation{file_, 1, 1});
    std::vector<YAML::Node> docs;
    try {
      docs = load_yaml_documents(text_);  // not YAML::LoadAll: it can loop for ever
    } catch (const YAML::Exception& e) {
      SourceLocation at{file_, e.mark.line >= 0 ? e.mark.line + 1 : 1,
                        e.mark.column >= 0 ? e.mark.column + 1 : 1};
      const std::string why = e.msg == "bad file" ? "nested too deeply or malformed" : e.msg;
      throw InputError("invalid YAML: " + why +
                           "; expected a DH file (a YAML mapping with name, convention, "
                           "parameters, joints; see the README)",
                       at);
    }
    if (docs.empty() || docs[0].IsNull())
      throw InputError("the file is empty; expected a map with name, convention and joints",
                       SourceLocation{file_, 1, 1});
    if (docs.size() > 1)
      error(docs[1], "more than one YAML document; expected exactly one DH table");
    const YAML::Node& root = docs[0];
    if (!root.IsMap())
      throw InputError("the top level is " + yaml_node_text(root) +
                           "; expected a map with name, convention and joints",
                       where(root));
    Chain chain = read_root(root);
    if (!diagnostics_.empty()) {
      std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                       [](const Diagnostic& a, const Diagnostic& b) {
                         return std::pair(a.where.line, a.where.column) <
                                std::pair(b.where.line, b.where.column);
                       });
      throw InputError(std::move(diagnostics_));
    }
    return chain;
  }

 private:
  // ---- locations and diagnostics --------------------------------------------------------------
  /// Where `n` starts (1-based); `offset` characters into a scalar, past an opening quote.
  SourceLocation where(const YAML::Node& n, int offset = 0) const {
    const YAML::Mark m = n.Mark();
    if (m.line < 0) return {file_, 1, 1};
    int column = m.column + 1 + offset;
    if (m.pos >= 0 && static_cast<std::size_t>(m.pos) < text_.size() &&
        (text_[static_cast<std::size_t>(m.pos)] == '"' ||
         text_[static_cast<std::size_t>(m.pos)] == '\''))
      ++column;
    return {file_, m.line + 1, column};
  }
  void error(const YAML::Node& n, std::string message, int offset = 0) {
    diagnostics_.push_back({where(n, offset), std::move(message)});
  }
  void error(SourceLocation at, std::string message) {
    diagnostics_.push_back({std::move(at), std::move(message)});
  }
  /// A warning or note about valid input: for stderr, and (located) among the assumptions.
  void notice(SourceLocation at, std::string message, Severity severity) {
    Diagnostic d{std::move(at), std::move(message), severity};
    assumptions_.push_back(d.located());
    warnings_.push_back(std::move(d));
  }
  /// Warns when `value` (the text `text`, at `at`) looks like degrees written without `deg`.
  void check_degrees(const GiNaC::ex& value, const std::string& text, const std::string& what,
                     const SourceLocation& at) {
    const auto degrees = looks_like_degrees(value);
    if (!degrees) return;
    const bool literal =
        !text.empty() && text.find_first_not_of("+-0123456789.eE") == std::string::npos;
    notice(at,
           degrees_sentence(what, text, *degrees) + "; write " +
               (literal ? text + "deg" : "(" + text + ")*pi/180") + " if degrees were meant",
           Severity::warning);
  }

  /// The value's node, or the key's when the value is null (yaml-cpp places a missing value oddly).
  static const YAML::Node& anchor(const Entry& e) {
    return e.value.IsNull() || e.value.Mark().line < 0 ? e.key : e.value;
  }

  // ---- maps -----------------------------------------------------------------------------------
  /// The entries of `map` by key, first occurrence wins; reports unknown and duplicate keys.
  std::map<std::string, Entry> entries(const YAML::Node& map,
                                       const std::vector<std::string>& allowed,
                                       const std::string& what) {
    std::map<std::string, Entry> out;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) {
        error(key, "a key of " + what + " is " + yaml_node_text(key) + "; expected one of " +
                       alternatives_text(allowed));
        continue;
      }
      const std::string k = key.Scalar();
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        error(key, "unknown key '" + k + "' in " + what + "; expected " +
                       alternatives_text(allowed) + did_you_mean(k, allowed));
        continue;
      }
      if (auto found = out.find(k); found != out.end()) {
        const SourceLocation first = where(found->second.key);
        error(key, "duplicate key '" + k + "' in " + what + " (first given at line " +
                       std::to_string(first.line) + "); expected each key once");
        continue;
      }
      out.emplace(k, Entry{key, it->second});
    }
    return out;
  }

  /// The text of a scalar value, or nullopt (with a diagnostic) if it is not a scalar.
  std::optional<std::string> scalar(const Entry& e, const std::string& what) {
    if (e.value.IsScalar()) return e.value.Scalar();
    error(anchor(e), what + " is " + yaml_node_text(e.value) + "; expected a single value");
    return std::nullopt;
  }

  /// Parses the expression in a scalar; diagnostics point at the offending character. Where
  /// `parameters_allowed`, an unknown name suggests declaring it.
  std::optional<GiNaC::ex> expression(const YAML::Node& node, const YAML::Node& fallback,
                                      const std::string& what,
                                      const std::vector<std::string>& names,
                                      bool parameters_allowed = false) {
    const YAML::Node& at = node.IsNull() || node.Mark().line < 0 ? fallback : node;
    if (!node.IsScalar()) {
      error(at, what + " is " + yaml_node_text(node) +
                    "; expected an expression such as 0.4318, pi/2 or a2");
      return std::nullopt;
    }
    try {
      return parse_expression(node.Scalar(), names);
    } catch (const ExpressionError& e) {
      const std::string& name = e.unknown_name();
      error(at,
            what + ": " + e.what() +
                (parameters_allowed && !name.empty()
                     ? "; if '" + name + "' is a parameter, declare it under parameters: (" + name +
                           ": 0.4, or " + name + ": ~ to keep it symbolic)"
                     : std::string()),
            e.column() - 1);
      return std::nullopt;
    }
  }

  // ---- sections -------------------------------------------------------------------------------
  Chain read_root(const YAML::Node& root) {
    static const std::vector<std::string> keys{"name",        "convention", "parameters",
                                               "joints",      "tool",       "task",
                                               "description", "source",     "kind"};
    auto top = entries(root, keys, "the DH file");
    Chain chain;
    const SourceLocation top_of_file{file_, 1, 1};

    if (auto it = top.find("name"); it == top.end()) {
      error(top_of_file, "missing key 'name'; expected the arm's name, e.g. name: PUMA 560");
    } else if (auto s = scalar(it->second, "name")) {
      if (s->empty()) error(anchor(it->second), "name is empty; expected the arm's name");
      chain.name = *s;
    }

    if (auto it = top.find("kind"); it != top.end()) {
      if (auto s = scalar(it->second, "kind"); s && *s != "serial")
        error(anchor(it->second),
              "kind '" + *s + "' is not supported by this version; expected serial");
    }

    if (auto it = top.find("convention"); it == top.end()) {
      error(top_of_file,
            "missing key 'convention'; expected convention: standard or convention: modified");
    } else if (auto s = scalar(it->second, "convention")) {
      if (*s == "standard")
        chain.convention = Convention::standard;
      else if (*s == "modified")
        chain.convention = Convention::modified;
      else
        error(anchor(it->second),
              "unknown convention '" + *s +
                  "'; expected standard (distal, Paul) or modified (proximal, Craig)" +
                  did_you_mean(*s, {"standard", "modified"}));
    }

    for (const char* text_key : {"description", "source"}) {
      if (auto it = top.find(text_key); it != top.end()) {
        if (auto s = scalar(it->second, text_key))
          (text_key == std::string("source") ? chain.source : chain.description) = *s;
      }
    }

    if (auto it = top.find("parameters"); it != top.end()) read_parameters(it->second, chain);
    std::vector<std::string> names;
    for (const Parameter& p : chain.parameters) names.push_back(p.name);

    if (auto it = top.find("joints"); it == top.end()) {
      error(top_of_file, "missing key 'joints'; expected a list of joints, base to tip");
    } else {
      read_joints(it->second, names, chain);
    }

    if (auto it = top.find("tool"); it != top.end() && !it->second.value.IsNull()) {
      if (!it->second.value.IsMap()) {
        error(anchor(it->second), "tool is " + yaml_node_text(it->second.value) +
                                      "; expected a map {a, alpha, d, theta}");
      } else {
        auto fields = entries(it->second.value, {"a", "alpha", "d", "theta"}, "the tool");
        DhRow row;
        read_row(fields, names, "tool", row);
        chain.tool = row;
      }
    }

    if (auto it = top.find("task"); it != top.end()) chain.task = read_task(it->second);
    chain.assumptions.insert(chain.assumptions.end(), assumptions_.begin(), assumptions_.end());
    chain.warnings = warnings_;
    chain.snapped_angles = snapped_differences_;
    return chain;
  }

  void read_parameters(const Entry& e, Chain& chain) {
    if (e.value.IsNull()) return;
    if (!e.value.IsMap()) {
      error(anchor(e),
            "parameters is " + yaml_node_text(e.value) + "; expected a map of name: value (or ~)");
      return;
    }
    std::set<std::string> seen;
    for (auto it = e.value.begin(); it != e.value.end(); ++it) {
      const YAML::Node key = it->first, value = it->second;
      if (!key.IsScalar()) {
        error(key, "a parameter name is " + yaml_node_text(key) + "; expected a name such as a2");
        continue;
      }
      const std::string name = key.Scalar();
      if (!seen.insert(name).second) {
        error(key, "duplicate parameter '" + name + "'; expected each parameter once");
        continue;
      }
      if (is_reserved_name(name)) {
        error(key, "'" + name + "' is reserved and cannot name a parameter; expected another name");
        continue;
      }
      if (!is_identifier(name)) {
        error(key, "invalid parameter name '" + name +
                       "'; expected letters, digits and '_', starting with a letter");
        continue;
      }
      Parameter p{name, std::nullopt, where(key)};
      if (!value.IsNull()) {
        if (!value.IsScalar()) {
          error(value.Mark().line >= 0 ? value : key,
                "parameter '" + name + "' is " + yaml_node_text(value) +
                    "; expected a number, a constant expression or ~");
        } else if (auto v = expression(value, key, "parameter '" + name + "'", {})) {
          p.value = *v;
        }  // a bad value is reported once; the name stays declared so its uses raise nothing more
      }
      chain.parameters.push_back(std::move(p));
    }
  }

  void read_row(const std::map<std::string, Entry>& fields, const std::vector<std::string>& names,
                const std::string& what, DhRow& row) {
    for (auto [key, slot] : {std::pair{"a", &row.a}, std::pair{"alpha", &row.alpha},
                             std::pair{"d", &row.d}, std::pair{"theta", &row.theta}}) {
      auto it = fields.find(key);
      if (it == fields.end()) continue;
      if (auto v = expression(it->second.value, it->second.key, what + " " + key, names, true)) {
        if (!is_real_valued(*v)) {
          error(anchor(it->second),
                what + " " + key + " is not a real number; expected a real length or angle");
          continue;
        }
        *slot = *v;
        if (std::string(key) == "alpha" || std::string(key) == "theta") {
          const SourceLocation at = where(anchor(it->second));
          const std::string& text = it->second.value.Scalar();
          check_degrees(*v, text, what + " " + key, at);
          if (const auto s = snap_angle(*v, angles_)) {
            *slot = s->exact;
            snapped_differences_.push_back(s->difference);
            assumptions_.push_back(at.file + ":" + std::to_string(at.line) + ":" +
                                   std::to_string(at.column) + ": " +
                                   snap_assumption(what + " " + key, text, *s));
          } else if (const auto n = near_sixth(*v, angles_)) {
            notice(at,
                   near_sixth_sentence(what + " " + key, text, *n) + "; write " + n->degrees +
                       " (or " + n->text + ") for an exact analysis" + near_sixth_reason(*n),
                   Severity::note);
          }
        }
      }
    }
  }

  /// False if `e` is a number (after evaluation) with an imaginary part.
  static bool is_real_valued(const GiNaC::ex& e) {
    try {
      const GiNaC::ex v = GiNaC::evalf(e);
      return !GiNaC::is_a<GiNaC::numeric>(v) || GiNaC::ex_to<GiNaC::numeric>(v).is_real();
    } catch (const std::exception&) {
      return false;
    }
  }

  void read_joints(const Entry& e, const std::vector<std::string>& names, Chain& chain) {
    if (!e.value.IsSequence()) {
      error(anchor(e), "joints is " + yaml_node_text(e.value) +
                           "; expected a list of joints, e.g. - {type: R, a: a2}");
      return;
    }
    if (e.value.size() == 0) {
      error(anchor(e), "joints is empty; expected at least one joint");
      return;
    }
    if (e.value.size() > max_joints) {
      error(anchor(e), "too many joints (" + std::to_string(e.value.size()) +
                           "); expected at most " + std::to_string(max_joints));
      return;
    }
    static const std::vector<std::string> keys{"type",  "a",    "alpha", "d",
                                               "theta", "name", "limits"};
    std::map<std::string, SourceLocation> variables;
    std::size_t index = 0;
    for (const YAML::Node& node : e.value) {
      ++index;
      const std::string what = "joint " + std::to_string(index);
      if (!node.IsMap()) {
        error(node.Mark().line >= 0 ? node : e.key,
              what + " is " + yaml_node_text(node) +
                  "; expected a map such as {type: R, a: a2, alpha: pi/2}");
        continue;
      }
      auto fields = entries(node, keys, what);
      Joint j;
      j.where = where(node);
      if (auto it = fields.find("type"); it == fields.end()) {
        error(node, what + " has no type; expected type: R (revolute) or type: P (prismatic)");
      } else if (auto s = scalar(it->second, what + " type")) {
        if (*s == "R")
          j.type = JointType::revolute;
        else if (*s == "P")
          j.type = JointType::prismatic;
        else
          error(anchor(it->second), what + " has unknown type '" + *s +
                                        "'; expected R (revolute) or P (prismatic)" +
                                        did_you_mean(*s, {"R", "P"}));
      }
      read_row(fields, names, what, j.dh);

      j.variable = default_variable(index);
      SourceLocation name_at = j.where;
      if (auto it = fields.find("name"); it != fields.end()) {
        if (auto s = scalar(it->second, what + " name")) {
          name_at = where(anchor(it->second));
          if (!is_identifier(*s))
            error(name_at, what + " name '" + *s +
                               "' is not a valid variable name; expected letters, digits and '_'" +
                               (is_reserved_name(*s) ? " (and not a reserved word)" : ""));
          else
            j.variable = *s;
        }
      }
      if (std::find(names.begin(), names.end(), j.variable) != names.end())
        error(name_at,
              what + " variable '" + j.variable +
                  "' clashes with the parameter of that name; expected a distinct joint name");
      if (auto [it, fresh] = variables.emplace(j.variable, name_at); !fresh)
        error(name_at, what + " variable '" + j.variable +
                           "' is already the variable of a joint at line " +
                           std::to_string(it->second.line) + "; expected a distinct joint name");

      const bool revolute = j.type == JointType::revolute;
      j.limits = revolute ? Limits{-GiNaC::Pi, GiNaC::Pi} : Limits{-1, 1};
      if (auto it = fields.find("limits"); it != fields.end())
        read_limits(it->second, what, revolute, j.limits);
      chain.joints.push_back(std::move(j));
    }
  }

  void read_limits(const Entry& e, const std::string& what, bool revolute, Limits& limits) {
    if (!e.value.IsSequence() || e.value.size() != 2) {
      error(anchor(e),
            what + " limits is " + yaml_node_text(e.value) +
                (e.value.IsSequence() ? " of " + std::to_string(e.value.size()) + " values" : "") +
                "; expected [lo, hi]");
      return;
    }
    auto lo = expression(e.value[0], e.key, what + " lower limit", {});
    auto hi = expression(e.value[1], e.key, what + " upper limit", {});
    if (!lo || !hi) return;
    const GiNaC::ex l = GiNaC::evalf(*lo), h = GiNaC::evalf(*hi);
    if (!GiNaC::is_a<GiNaC::numeric>(l) || !GiNaC::is_a<GiNaC::numeric>(h) ||
        !GiNaC::ex_to<GiNaC::numeric>(l).is_real() || !GiNaC::ex_to<GiNaC::numeric>(h).is_real()) {
      error(anchor(e), what + " limits are not real numbers; expected [lo, hi] with lo < hi");
      return;
    }
    if (!(GiNaC::ex_to<GiNaC::numeric>(l) < GiNaC::ex_to<GiNaC::numeric>(h))) {
      error(anchor(e), what + " limits [" + to_expression_string(*lo) + ", " +
                           to_expression_string(*hi) +
                           "] are empty; expected [lo, hi] with lo < hi");
      return;
    }
    limits = {*lo, *hi};
    if (revolute) {
      check_degrees(*lo, e.value[0].Scalar(), what + " lower limit", where(e.value[0]));
      check_degrees(*hi, e.value[1].Scalar(), what + " upper limit", where(e.value[1]));
    }
  }

  std::optional<std::vector<TaskRow>> read_task(const Entry& e) {
    std::vector<std::string> choices = task_names();
    for (TaskRow r : all_task_rows) choices.emplace_back(to_string(r));
    if (e.value.IsScalar()) {
      if (auto rows = named_task(e.value.Scalar())) return rows;
      if (auto row = task_row_from_string(e.value.Scalar())) return std::vector<TaskRow>{*row};
      error(anchor(e), "unknown task '" + e.value.Scalar() + "'; expected a task name (" +
                           alternatives_text(task_names()) +
                           ") or a list of rows from vx vy vz wx wy wz" +
                           did_you_mean(e.value.Scalar(), choices));
      return std::nullopt;
    }
    if (!e.value.IsSequence() || e.value.size() == 0) {
      error(anchor(e), "task is " + yaml_node_text(e.value) +
                           "; expected a task name or a list of rows such as [vx, vy, wz]");
      return std::nullopt;
    }
    std::vector<TaskRow> rows;
    for (const YAML::Node& n : e.value) {
      const std::optional<TaskRow> row =
          task_row_from_string(n.IsScalar() ? n.Scalar() : std::string());
      const YAML::Node& at = n.Mark().line >= 0 ? n : e.key;
      if (!row.has_value()) {
        error(at, "unknown task row " + yaml_node_text(n) + "; expected vx, vy, vz, wx, wy or wz" +
                      (n.IsScalar() ? did_you_mean(n.Scalar(), choices) : std::string()));
        return std::nullopt;
      }
      if (std::find(rows.begin(), rows.end(), *row) != rows.end()) {
        error(at, "task row '" + n.Scalar() + "' given twice; expected each row once");
        return std::nullopt;
      }
      rows.push_back(*row);
    }
    return rows;
  }

  std::string_view text_;
  const std::string& file_;
  AngleReading angles_;
  /// Decimal angles taken as multiples of pi/4, and the sentences of warnings_, in reading order.
  std::vector<std::string> assumptions_;
  std::vector<Diagnostic> warnings_;
  std::vector<double> snapped_differences_;
  std::vector<Diagnostic> diagnostics_;
};

// ---- writer ---------------------------------------------------------------------------------

/// A YAML scalar for `s`: plain when that reads back unchanged, else double-quoted.
std::string yaml_scalar(const std::string& s) {
  const bool plain = !s.empty() &&
                     s.find_first_not_of(
                         "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                         "0123456789_.+-*/^() ") == std::string::npos &&
                     s.front() != ' ' && s.back() != ' ' && s != "~" && s != "null" &&
                     !(s.front() == '-' && (s.size() == 1 || s[1] == ' '));
  if (plain) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

/// A number the way DH files are written (0.4318, not 2159/5000); both read back identically.
std::string expr(const GiNaC::ex& e) { return yaml_scalar(to_decimal_string(e)); }

void write_row(std::ostringstream& os, const DhRow& row, const std::string& indent) {
  for (auto [key, value] : {std::pair{"a", &row.a}, std::pair{"alpha", &row.alpha},
                            std::pair{"d", &row.d}, std::pair{"theta", &row.theta}})
    if (!value->is_zero()) os << indent << key << ": " << expr(*value) << '\n';
}

}  // namespace

Chain parse_dh(std::string_view text, const std::string& file, const AngleReading& angles) {
  try {
    return DhReader(text, file, angles).read();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(std::string("cannot read the DH file: ") + e.what(),
                     SourceLocation{file, 1, 1});
  }
}

Chain load_dh_file(const std::string& path, const AngleReading& angles) {
  return parse_dh(read_input_file(path, "DH"), path, angles);
}

std::string to_dh_file(const Chain& chain) {
  if (chain.has_origin_axis())
    throw InputError("'" + chain.name +
                     "' is given by URDF origins and axes, which a DH file (format 1) cannot hold");
  std::ostringstream os;
  os << "name: " << yaml_scalar(chain.name) << '\n';
  if (!chain.description.empty()) os << "description: " << yaml_scalar(chain.description) << '\n';
  if (!chain.source.empty()) os << "source: " << yaml_scalar(chain.source) << '\n';
  os << "convention: " << to_string(chain.convention) << '\n';
  if (!chain.parameters.empty()) {
    os << "parameters:\n";
    for (const Parameter& p : chain.parameters)
      os << "  " << p.name << ": " << (p.value ? expr(*p.value) : std::string("~")) << '\n';
  }
  os << "joints:\n";
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    const Joint& j = chain.joints[i];
    os << "  - type: " << to_string(j.type) << '\n';
    if (j.variable != default_variable(i + 1)) os << "    name: " << j.variable << '\n';
    write_row(os, j.dh, "    ");
    os << "    limits: [" << expr(j.limits.lo) << ", " << expr(j.limits.hi) << "]\n";
  }
  if (chain.tool) {
    os << "tool:\n";
    std::ostringstream row;
    write_row(row, *chain.tool, "  ");
    os << (row.str().empty() ? std::string("  d: 0\n") : row.str());
  }
  if (chain.task) {
    const std::string name = task_name(*chain.task);
    if (named_task(name)) {
      os << "task: " << name << '\n';
    } else {
      os << "task: [";
      for (std::size_t i = 0; i < chain.task->size(); ++i)
        os << (i ? ", " : "") << to_string((*chain.task)[i]);
      os << "]\n";
    }
  }
  return os.str();
}

}  // namespace singscope::manipulators
