// The JSON report (docs/report.md) and its reader, from one field table per struct: each
// fields() below lists the keys of one struct in their written order and says which of them a
// reader requires; the same function writes (io = Writer) and reads (io = Reader), so the two
// directions cannot drift apart. Keys come out in that fixed order (nlohmann::ordered_json keeps
// insertion order), so the output is byte-identical across runs.
#include "singscope/reports/json_report.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "singscope/reports/detail/text_util.hpp"

namespace singscope::reports {

namespace {

using Json = nlohmann::ordered_json;

/// A struct as one direction sees it: const for the writer, mutable for the reader.
template <class T, class IO>
using Like = std::conditional_t<IO::reading, T, const T>;

// ---- the field tables -------------------------------------------------------------------------
// io.required(key, member)    written always; a report without it is refused.
// io.optional(key, member)    written always (a std::optional only when set); may be absent.
// io.optional_or(key, m, v)   the same, read as v when absent.
// io.nullable(key, optional)  written always, null when unset; may be absent.
// io.nonempty(key, member)    written when not empty; may be absent.
// io.when(cond, key, member)  written when cond holds; may be absent.
// io.present(key, optional)   whether the optional is set (writing) or the key is there (reading,
//                             which then sets it): for a value spread over several keys.
// io.written(key, compute)    derived from other fields: written, not read back.
// io.check(cond, key, what)   a reader's check on values it has read; the writer ignores it.
// io.required_object(key, fn), io.optional_object(key, fn)  an object of keys that fn lists.
// A struct-valued member is written by its own fields(), or by the layout given after it.

template <class IO>
void joint_fields(IO& io, Like<JointReport, IO>& j, bool with_variable) {
  if (with_variable) {
    io.required("type", j.type);
    io.check(j.type == "R" || j.type == "P", "type",
             "expected \"R\" or \"P\", got \"" + j.type + "\"");
    io.required("variable", j.variable);
  }
  io.required("a", j.a.text);
  io.required("alpha", j.alpha.text);
  io.required("d", j.d.text);
  io.required("theta", j.theta.text);
  if (with_variable) io.required("limits", std::tie(j.lo, j.hi));
  io.optional_object("tex", [&](auto& tex) {
    tex.optional("a", j.a.tex);
    tex.optional("alpha", j.alpha.tex);
    tex.optional("d", j.d.tex);
    tex.optional("theta", j.theta.tex);
  });
}

/// A row of a DH table, and a tool (the constant parts only).
constexpr auto dh_row = [](auto& io, auto& joint) { joint_fields(io, joint, true); };
constexpr auto dh_tool = [](auto& io, auto& joint) { joint_fields(io, joint, false); };

template <class IO>
void fields(IO& io, Like<JointMapReport, IO>& m) {
  io.required("variable", m.variable);
  io.required("sign", m.sign);
  io.required("offset", m.offset.text);
  io.optional("offset_tex", m.offset.tex);
}

/// One equivalent DH table: the table, the joint-offset map and what was assumed, or why there
/// is none.
template <class IO>
void fields(IO& io, Like<EquivalentDhReport, IO>& e) {
  io.required("convention", e.convention);
  bool exists = e.why_not.empty();
  io.required("exists", exists);
  if (!exists) {
    io.required("why_not", e.why_not);
    io.check(!e.why_not.empty(), "why_not", "expected the reason there is no table");
    return;
  }
  io.required("dh_table", e.joints, dh_row);
  io.optional("tool", e.tool, dh_tool);
  io.optional("parameters", e.parameters);
  io.required("joint_map", e.map);
  io.nonempty("tip_rotation", e.tip_rotation);
  io.optional("notes", e.notes);
  io.optional("check", e.check);
}

template <class IO>
void fields(IO& io, Like<OriginAxisReport, IO>& o) {
  io.optional("name", o.name);
  io.optional("xyz", o.xyz);
  io.optional("rpy", o.rpy);
  io.optional("folded_fixed", o.folded);
  const bool joint = !o.variable.empty();  // the tool has no variable, axis or limits
  io.when(joint, "type", o.type);
  io.when(joint, "variable", o.variable);
  io.when(joint, "axis", o.axis);
  io.when(joint, "limits", std::tie(o.lo, o.hi));
}

template <class IO>
void fields(IO& io, Like<ManipulatorReport, IO>& m) {
  io.required("name", m.name);
  io.required("convention", m.convention);
  io.check(m.convention == "standard" || m.convention == "modified" || m.convention == "parallel",
           "convention",
           "expected \"standard\", \"modified\" or \"parallel\", got \"" + m.convention + "\"");
  std::size_t joints = m.variables.size();
  io.required("joints", joints);
  io.required("variables", m.variables);
  io.check(joints == m.variables.size(), "joints",
           "joint count " + std::to_string(joints) + " differs from the " +
               std::to_string(m.variables.size()) + " variables");
  io.required("parameters", m.parameters);
  io.optional("description", m.description);
  io.optional("source", m.source);
  io.optional("dh_table", m.joints, dh_row);
  io.check(m.joints.empty() || m.joints.size() == m.variables.size(), "dh_table",
           "expected one row per joint variable");
  io.optional("tool", m.tool, dh_tool);
  io.nonempty("origin_axis_table", m.origins);
  io.nonempty("equivalent_dh", m.equivalent_dh);
  io.nonempty("assumptions", m.assumptions);
}

template <class IO>
void fields(IO& io, Like<DirectionReport, IO>& d) {
  io.required("configuration", d.configuration);
  io.required("degenerate_direction", d.degenerate_direction);
  io.required("self_motion", d.self_motion);
  io.optional("sigma_min", d.sigma_min);
  io.optional("description", d.description);
}

/// One entry of a `factors` list (det J's, or det Jq's / det Jx's of a parallel mechanism).
template <class IO>
void fields(IO& io, Like<FactorReport, IO>& f) {
  io.required("expression", f.expression.text);
  io.required("multiplicity", f.multiplicity);
  io.check(f.multiplicity >= 1, "multiplicity", "expected a positive integer");
  io.required("variables", f.variables);
  io.required("class", f.klass);
  io.optional("tex", f.expression.tex);
  io.optional("meaning", f.meaning);
  io.nonempty("evidence", f.evidence);
  io.optional("components", f.components);
  io.optional("direction", f.direction);
  io.optional("real", f.real);
  io.nonempty("real_certificate", f.real_certificate);
}

template <class IO>
void fields(IO& io, Like<DeterminantReport, IO>& d) {
  io.required("square", d.square);
  // det J as one expression: square Jacobians only.
  if (d.square && io.present("expression", d.expression)) {
    io.required("expression", d.expression->text);
    io.optional("expression_tex", d.expression->tex);
  }
  io.check(!d.square || d.expression.has_value(),
           "missing required key \"expression\" (the Jacobian is square)");
  io.required("constant", d.constant.text);
  io.optional("constant_tex", d.constant.tex);
  io.nonempty("field", d.field);
  io.required("factors", d.factors);
  io.optional("degenerate", d.degenerate);
  io.optional("degenerate_if", d.degenerate_if);
  io.optional("loose_components", d.loose_components);
  io.optional("frame", d.frame);
  io.optional("reference_point", d.reference_point);
  io.optional("method", d.method);
}

/// det Jq or det Jx: the layout of `determinant` without square, field and the degenerate keys,
/// ending in the frame, reference point and method that it has no use for (written as 0, "" and
/// "", as they always were).
template <class IO>
void fields(IO& io, Like<ConstraintDeterminantReport, IO>& d) {
  io.required("expression", d.expression.text);
  io.optional("expression_tex", d.expression.tex);
  io.required("constant", d.constant.text);
  io.optional("constant_tex", d.constant.tex);
  io.required("factors", d.factors);
  io.written("frame", [] { return 0; });
  io.written("reference_point", [] { return std::string(); });
  io.written("method", [] { return std::string(); });
}

template <class IO>
void fields(IO& io, Like<RankStratum, IO>& s) {
  io.required("rank", s.rank);
  io.required("codimension", s.codimension);
  io.required("dimension", s.dimension);
  io.required("must_be_empty", s.must_be_empty);
  std::string found = detail::stratum_found(s);  // in words; empty unless the witness has this rank
  io.optional("found", found);
  if constexpr (IO::reading) s.witness_here = !found.empty();
}

template <class IO>
void fields(IO& io, Like<GenericityReport, IO>& g) {
  io.required("joints", g.joints);
  io.required("task", g.task);
  io.required("verdict", g.verdict);
  io.required("conditions", g.conditions);
  io.required("witness", g.witness);
  io.required("method", g.method);
  io.optional("part", g.part);
  io.optional("degenerate_if", g.degenerate_if);
  io.nonempty("degenerate_if_false_at_values", g.degenerate_if_false_at_values);
  io.optional("witness_rank", g.witness_rank);
  io.optional("witness_rank_bounds", g.witness_rank_bounds);
  io.nonempty("witness_rank_method", g.witness_rank_method);
  io.when(!g.witness.empty(), "witness_exact", g.witness_exact);
  io.optional("witness_inside_limits", g.witness_inside_limits);
  io.optional("certificate", g.certificate);
  io.written("explanation", [&] { return detail::genericity_explanation(g); });
  io.optional("rank_strata", g.strata);
}

/// docs/singular-set.md: one prime component of a reducible family.
template <class IO>
void fields(IO& io, Like<PrimeComponentReport, IO>& p) {
  io.required("equations", p.equations);
  io.required("dimension", p.dimension);
}

/// docs/singular-set.md: one family of "singular_set".components.
template <class IO>
void fields(IO& io, Like<SingularComponentReport, IO>& c) {
  io.required("equations", c.equations);
  io.required("dimension", c.dimension);
  io.required("codimension", c.codimension);
  io.required("expected_codimension", c.expected_codimension);
  io.required("rank_on_component", c.rank_on_component);
  io.required("real", c.real);
  io.required("witness", c.witness);
  io.required("witness_exact", c.witness_exact);
  io.required("class", c.klass);
  io.required("meaning", c.meaning);
  io.nonempty("evidence", c.evidence);
  io.required("joints", c.joints);
  io.required("within_limits", c.within_limits);
  io.optional("limits_method", c.limits_method);
  io.nonempty("limits_point", c.limits_point);
  io.when(!c.limits_point.empty(), "limits_point_exact", c.limits_point_exact);
  io.required("irreducible", c.irreducible);
  io.optional("irreducible_reason", c.irreducible_reason);
  io.nonempty("prime_components", c.primes);
}

template <class IO>
void fields(IO& io, Like<SingularSetReport, IO>& s) {
  io.required("rank", s.rank);
  io.required("complete", s.complete);
  io.required("method", s.method);
  io.required("components", s.components);
}

/// docs/path-and-codegen.md: "thresholds": {method, isolation_degrees, functions: [...]}.
template <class IO>
void fields(IO& io, Like<ThresholdRow, IO>& r) {
  io.required("degrees", r.degrees);
  io.required("points", r.points);
  io.required("min", r.min);
  io.required("median", r.median);
  io.required("max", r.max);
  io.required("worst", r.worst);
}

template <class IO>
void fields(IO& io, Like<FunctionThresholds, IO>& f) {
  io.required("factor", f.factor);
  io.required("zero_points", f.zero_points);
  io.required("rows", f.rows);
}

template <class IO>
void fields(IO& io, Like<ThresholdsReport, IO>& t) {
  io.required("method", t.method);
  io.required("isolation_degrees", t.isolation);
  io.required("functions", t.functions);
}

template <class IO>
void fields(IO& io, Like<HistogramBin, IO>& b) {
  io.required("lo", b.lo);
  io.required("hi", b.hi);
  io.required("count", b.count);
}

template <class IO>
void fields(IO& io, Like<NumericReport, IO>& n) {
  io.required("samples", n.samples);
  io.required("seed", n.seed);
  io.required("min_sigma", n.min_sigma);
  io.required("unexplained_near_singular", n.unexplained_near_singular);
  io.required("spurious_factors", n.spurious_factors);
  io.optional("unconfirmed_factors", n.unconfirmed_factors);
  io.optional("witness_candidates", n.witness_candidates);
  io.optional("genericity_disagreements", n.genericity_disagreements);
  io.optional("near_singular", n.near_singular);
  io.optional("near_singular_threshold", n.near_singular_threshold);
  io.optional("distance_tolerance", n.distance_tolerance);
  io.optional("length_scale", n.length_scale);
  io.optional("manipulability_mean", n.manipulability_mean);
  io.optional("manipulability_max", n.manipulability_max);
  io.optional("condition_min", n.condition_min);
  io.optional("sigma_histogram", n.sigma_histogram);
  io.optional("notes", n.notes);
  // Run details, only on request: the same seed gives the same report whatever the threads.
  io.when(io.timings(), "threads", n.threads);
  io.when(io.timings(), "seconds", n.seconds);
}

template <class IO>
void fields(IO& io, Like<TimingReport, IO>& t) {
  io.optional("jacobian_seconds", t.jacobian_seconds);
  io.optional("determinant_seconds", t.determinant_seconds);
  io.optional("factor_seconds", t.factor_seconds);
  io.optional("genericity_seconds", t.genericity_seconds);
  io.optional("singular_set_seconds", t.singular_set_seconds);
  io.optional("minors_seconds", t.minors_seconds);
  io.optional("numeric_seconds", t.numeric_seconds);
  io.optional("total_seconds", t.total_seconds);
}

template <class IO>
void fields(IO& io, Like<ParallelNumericReport, IO>& n) {
  io.required("samples", n.samples);
  io.optional_or("samples_requested", n.requested, n.samples);  // older reports: as many as drawn
  io.required("assembled", n.assembled);
  io.optional("seed", n.seed);
  io.optional("threshold", n.threshold);
  io.required("near_singular_inverse", n.near_singular_inverse);
  io.required("near_singular_direct", n.near_singular_direct);
  io.optional("unexplained_near_singular", n.unexplained_near_singular);
  io.optional("spurious_factors", n.spurious_factors);
  io.optional("min_sigma_inverse", n.min_sigma_inverse);
  io.optional("min_sigma_direct", n.min_sigma_direct);
}

const std::vector<std::string> kNoOrder;

/// docs/parallel.md: "parallel": {platform, ..., "inverse": {expression, constant, factors},
/// "direct": {...}, "numeric": {...}}. Constraints and Jacobian entries are written as text only.
template <class IO>
void fields(IO& io, Like<ParallelReport, IO>& p) {
  io.order_maps_by(kNoOrder);  // its maps (factor directions) are written in name order
  io.optional("platform", p.platform);
  io.optional("actuated", p.q_variables);
  io.optional("platform_variables", p.x_variables);
  io.optional("constraints", p.constraints);
  io.optional("jx", p.jx);
  io.optional("jq", p.jq);
  io.required("inverse", p.inverse);
  io.required("direct", p.direct);
  io.optional("numeric", p.numeric);
}

template <class IO>
void fields(IO& io, Like<Analysis, IO>& a) {
  io.required("schema", a.schema);
  io.check(a.schema == "singscope.report/1", "schema",
           "expected \"singscope.report/1\", got \"" + a.schema + "\"");
  io.optional("version", a.version);
  io.optional("complete", a.complete);
  io.optional("notes", a.notes);
  io.required("manipulator", a.manipulator);
  io.order_maps_by(a.manipulator.variables);  // configurations list the joints in the arm's order
  io.required_object("task", [&](auto& task) {
    task.required("rows", a.task_rows);
    task.optional("name", a.task_name);
  });
  io.required("determinant", a.determinant);
  io.required("genericity", a.genericity);
  io.optional("singular_set", a.singular_set);
  io.optional("numeric", a.numeric);
  io.optional("thresholds", a.thresholds);
  io.optional("parallel", a.parallel);
  io.when(io.timings(), "timings", a.timings);
  // Not written: the picture grids (a.pictures), and the TeX of parallel constraints and Jacobians.
}

/// A struct-valued member's default layout: its fields().
struct Table {
  template <class IO, class T>
  void operator()(IO& io, T& value) const {
    fields(io, value);
  }
};

// ---- value types --------------------------------------------------------------------------------

template <class T>
inline constexpr bool is_optional = false;
template <class T>
inline constexpr bool is_optional<std::optional<T>> = true;
template <class T>
inline constexpr bool is_vector = false;
template <class T>
inline constexpr bool is_vector<std::vector<T>> = true;
template <class T>
inline constexpr bool is_map = false;
template <class T>
inline constexpr bool is_map<std::map<std::string, T>> = true;
/// A two-entry array: a pair, or two members tied together ([lo, hi]).
template <class T>
inline constexpr bool is_two = false;
template <class A, class B>
inline constexpr bool is_two<std::pair<A, B>> = true;
template <class A, class B>
inline constexpr bool is_two<std::tuple<A, B>> = true;

/// "a, b or c": an enum's spellings, its enumerators being 0, 1, ... (vocabulary/outcomes.hpp).
template <class Enum, class Parse>
std::string spellings(Parse parse) {
  std::vector<std::string> words;
  for (int i = 0;; ++i) {
    const auto value = static_cast<Enum>(i);
    const auto word = to_string(value);
    if (parse(word) != std::optional<Enum>(value)) break;
    words.emplace_back(word);
  }
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}

template <class Enum>
std::optional<Enum> parse_enum(std::string_view text) {
  if constexpr (std::is_same_v<Enum, FactorClass>)
    return factor_class_from_string(text);
  else if constexpr (std::is_same_v<Enum, VerdictKind>)
    return verdict_from_string(text);
  else
    return genericity_part_from_string(text);
}

// ---- writing ------------------------------------------------------------------------------------

class Writer {
 public:
  static constexpr bool reading = false;

  Writer(Json& out, const std::vector<std::string>* order, bool timings)
      : out_(out), order_(order), timings_(timings) {}

  template <class T, class Layout = Table>
  void required(const char* key, const T& value, Layout layout = {}) {
    out_[key] = encode(value, layout);
  }
  template <class T, class Layout = Table>
  void optional(const char* key, const T& value, Layout layout = {}) {
    if constexpr (is_optional<T>) {
      if (value) out_[key] = encode(*value, layout);
    } else {
      out_[key] = encode(value, layout);
    }
  }
  template <class T>
  void optional_or(const char* key, const T& value, const T&) {
    out_[key] = encode(value, Table{});
  }
  template <class T>
  void nullable(const char* key, const std::optional<T>& value) {
    out_[key] = encode(value, Table{});
  }
  template <class T, class Layout = Table>
  void nonempty(const char* key, const T& value, Layout layout = {}) {
    if (!value.empty()) out_[key] = encode(value, layout);
  }
  template <class T>
  void when(bool condition, const char* key, const T& value) {
    if (condition) out_[key] = encode(value, Table{});
  }
  template <class T>
  bool present(const char*, const std::optional<T>& value) const {
    return value.has_value();
  }
  template <class Compute>
  void written(const char* key, Compute compute) {
    out_[key] = encode(compute(), Table{});
  }
  void check(bool, const char*, const std::string&) const {}
  void check(bool, const std::string&) const {}
  template <class Fn>
  void required_object(const char* key, Fn fn) {
    Json object = Json::object();
    Writer inner(object, order_, timings_);
    fn(inner);
    out_[key] = std::move(object);
  }
  template <class Fn>
  void optional_object(const char* key, Fn fn) {
    required_object(key, fn);
  }
  /// Maps keyed by joint variable are written in this order, then the rest by name.
  void order_maps_by(const std::vector<std::string>& order) { order_ = &order; }
  bool timings() const { return timings_; }

 private:
  template <class T, class Layout>
  Json encode(const T& value, const Layout& layout) const {
    if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, bool> ||
                  std::is_integral_v<T>) {
      return value;
    } else if constexpr (std::is_floating_point_v<T>) {
      return std::isfinite(value) ? Json(value) : Json(nullptr);  // shortest round-trip form
    } else if constexpr (std::is_enum_v<T>) {
      return std::string(to_string(value));
    } else if constexpr (std::is_same_v<T, ExprText>) {
      return value.text;  // where the TeX is kept, it has a key of its own
    } else if constexpr (std::is_same_v<T, std::vector<ParameterReport>>) {
      Json out = Json::object();
      for (const auto& p : value) out[p.name] = encode(p.value, layout);
      return out;
    } else if constexpr (is_vector<T>) {
      Json out = Json::array();
      for (const auto& item : value) out.push_back(encode(item, layout));
      return out;
    } else if constexpr (is_map<T>) {
      Json out = Json::object();
      if (order_) {
        for (const auto& name : *order_)
          if (auto it = value.find(name); it != value.end()) out[name] = encode(it->second, layout);
      }
      for (const auto& [name, item] : value)
        if (!out.contains(name)) out[name] = encode(item, layout);
      return out;
    } else if constexpr (is_optional<T>) {
      return value ? encode(*value, layout) : Json(nullptr);
    } else if constexpr (is_two<T>) {
      return Json::array({encode(std::get<0>(value), layout), encode(std::get<1>(value), layout)});
    } else {
      Json out = Json::object();
      Writer inner(out, order_, timings_);
      layout(inner, value);
      return out;
    }
  }

  Json& out_;
  const std::vector<std::string>* order_;
  bool timings_;
};

// ---- reading ------------------------------------------------------------------------------------

/// A JSON value with its key path ("determinant.factors[1].class"), so that every error says where.
class Node {
 public:
  Node(const Json& value, std::string path) : value_(value), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(
        "singscope report: " + (path_.empty() ? std::string("top level") : path_) + ": " + what);
  }

  bool has(const std::string& key) const { return value_.is_object() && value_.contains(key); }

  Node at(const std::string& key) const {
    if (!value_.is_object()) fail("expected an object, got " + type());
    if (!value_.contains(key)) fail("missing required key \"" + key + "\"");
    return Node(value_.at(key), path_.empty() ? key : path_ + "." + key);
  }

  std::vector<Node> items() const {
    if (!value_.is_array()) fail("expected an array, got " + type());
    std::vector<Node> out;
    for (std::size_t i = 0; i < value_.size(); ++i)
      out.emplace_back(value_[i], path_ + "[" + std::to_string(i) + "]");
    return out;
  }

  std::vector<std::pair<std::string, Node>> members() const {
    if (!value_.is_object()) fail("expected an object, got " + type());
    std::vector<std::pair<std::string, Node>> out;
    for (auto it = value_.begin(); it != value_.end(); ++it)
      out.emplace_back(it.key(), Node(it.value(), path_ + "." + it.key()));
    return out;
  }

  bool is_null() const { return value_.is_null(); }

  std::string string() const {
    if (!value_.is_string()) fail("expected a string, got " + type());
    return value_.get<std::string>();
  }

  bool boolean() const {
    if (!value_.is_boolean()) fail("expected true or false, got " + type());
    return value_.get<bool>();
  }

  template <class Integer>
  Integer integer() const {
    using Limits = std::numeric_limits<Integer>;
    if (!value_.is_number_integer()) fail("expected an integer, got " + type());
    if (value_.is_number_unsigned()) {
      const auto v = value_.get<unsigned long long>();
      if (v > static_cast<unsigned long long>(Limits::max())) fail("integer out of range");
      return static_cast<Integer>(v);
    }
    if constexpr (std::is_unsigned_v<Integer>) {
      fail("expected a non-negative integer, got " + type());
    } else {
      const auto v = value_.get<long long>();
      if (v < static_cast<long long>(Limits::min()) || v > static_cast<long long>(Limits::max()))
        fail("integer out of range");
      return static_cast<Integer>(v);
    }
  }

  /// A double; null stands for a non-finite value (written as null).
  double real() const {
    if (value_.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!value_.is_number()) fail("expected a number, got " + type());
    return value_.get<double>();
  }

 private:
  std::string type() const { return value_.type_name(); }

  const Json& value_;
  std::string path_;
};

class Reader {
 public:
  static constexpr bool reading = true;

  explicit Reader(Node node) : node_(std::move(node)) {}

  template <class T, class Layout = Table>
  void required(const char* key, T&& value, Layout layout = {}) {
    decode(node_.at(key), value, layout);
  }
  template <class T, class Layout = Table>
  void optional(const char* key, T& value, Layout layout = {}) {
    if (!node_.has(key)) return;
    if constexpr (is_optional<T>) {
      decode(node_.at(key), value.emplace(), layout);
    } else {
      decode(node_.at(key), value, layout);
    }
  }
  template <class T>
  void optional_or(const char* key, T& value, const T& fallback) {
    if (node_.has(key))
      decode(node_.at(key), value, Table{});
    else
      value = fallback;
  }
  template <class T>
  void nullable(const char* key, std::optional<T>& value) {
    if (node_.has(key)) decode(node_.at(key), value, Table{});
  }
  template <class T, class Layout = Table>
  void nonempty(const char* key, T& value, Layout layout = {}) {
    if (node_.has(key)) decode(node_.at(key), value, layout);
  }
  template <class T>
  void when(bool, const char* key, T&& value) {
    if (node_.has(key)) decode(node_.at(key), value, Table{});
  }
  template <class T>
  bool present(const char* key, std::optional<T>& value) const {
    if (!node_.has(key)) return false;
    value.emplace();
    return true;
  }
  template <class Compute>
  void written(const char*, Compute) const {}
  void check(bool holds, const char* key, const std::string& what) const {
    if (!holds) node_.at(key).fail(what);
  }
  void check(bool holds, const std::string& what) const {
    if (!holds) node_.fail(what);
  }
  template <class Fn>
  void required_object(const char* key, Fn fn) const {
    Reader inner(node_.at(key));
    fn(inner);
  }
  template <class Fn>
  void optional_object(const char* key, Fn fn) const {
    if (node_.has(key)) required_object(key, fn);
  }
  void order_maps_by(const std::vector<std::string>&) const {}
  bool timings() const { return false; }

 private:
  template <class T, class Layout>
  static void decode(const Node& node, T& value, const Layout& layout) {
    if constexpr (std::is_same_v<T, std::string>) {
      value = node.string();
    } else if constexpr (std::is_same_v<T, bool>) {
      value = node.boolean();
    } else if constexpr (std::is_integral_v<T>) {
      value = node.integer<T>();
    } else if constexpr (std::is_floating_point_v<T>) {
      value = node.real();
    } else if constexpr (std::is_enum_v<T>) {
      const std::string word = node.string();
      const auto parsed = parse_enum<T>(word);
      if (!parsed) node.fail("expected " + spellings<T>(parse_enum<T>) + ", got \"" + word + "\"");
      value = *parsed;
    } else if constexpr (std::is_same_v<T, ExprText>) {
      value = ExprText{node.string(), ""};
    } else if constexpr (std::is_same_v<T, std::vector<ParameterReport>>) {
      for (const auto& [name, item] : node.members()) {
        ParameterReport p{name, std::nullopt};
        decode(item, p.value, layout);
        value.push_back(std::move(p));
      }
    } else if constexpr (is_vector<T>) {
      for (const auto& item : node.items()) decode(item, value.emplace_back(), layout);
    } else if constexpr (is_map<T>) {
      for (const auto& [name, item] : node.members()) decode(item, value[name], layout);
    } else if constexpr (is_optional<T>) {
      if (node.is_null())
        value.reset();
      else
        decode(node, value.emplace(), layout);
    } else if constexpr (is_two<T>) {
      const auto items = node.items();
      if (items.size() != 2) node.fail("expected two entries, got " + std::to_string(items.size()));
      decode(items[0], std::get<0>(value), layout);
      decode(items[1], std::get<1>(value), layout);
    } else {
      Reader inner(node);
      layout(inner, value);
    }
  }

  Node node_;
};

}  // namespace

std::string render_json(const Analysis& analysis, const RenderOptions& options) {
  Json out = Json::object();
  Writer writer(out, nullptr, options.timings);
  fields(writer, analysis);
  // Invalid UTF-8 (say, from a mis-encoded DH file) is replaced rather than thrown on.
  return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

Analysis analysis_from_json(const std::string& text) {
  Json json;
  try {
    json = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(std::string("singscope report: not valid JSON: ") + e.what());
  }
  const Node root(json, "");
  if (!json.is_object()) root.fail("expected a JSON object, got " + std::string(json.type_name()));
  Analysis a;
  Reader reader(root);
  fields(reader, a);
  return a;
}

}  // namespace singscope::reports
