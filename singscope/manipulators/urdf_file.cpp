// URDF input. urdfdom checks the file (tree structure, joint types, required elements); its
// TinyXML document gives the element positions for messages and the attribute texts, which are
// parsed exactly (urdfdom itself keeps doubles and turns rpy into quaternions). urdfdom's log
// messages are captured, never printed: each becomes one diagnostic.
#include "singscope/manipulators/urdf_file.hpp"

#include <console_bridge/console.h>
#include <iconv.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/manipulators/dh_file.hpp"
#include "singscope/manipulators/expression.hpp"
#include "singscope/manipulators/input_file.hpp"
#include "singscope/manipulators/suggest.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::manipulators {

namespace {

using GiNaC::ex;
using Fixed = std::array<Vec3, 2>;  ///< xyz, rpy

/// Collects urdfdom's error messages while installed (console_bridge's handler is process-wide,
/// so parse_urdf holds a lock around it).
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

std::mutex& urdfdom_mutex() {
  static std::mutex m;
  return m;
}

/// Refuses text that is not UTF-8, or holds a NUL byte, before TinyXML sees it. TinyXML 2.6 steps
/// over a multi-byte sequence by its lead byte's length, so a sequence cut short at the end of the
/// buffer makes it read past the terminating NUL (found by fuzz_urdf); a NUL would silently end
/// the document. glibc's iconv decides what UTF-8 is; the error names the first bad byte.
void check_encoding(const std::string& xml, const std::string& file) {
  std::size_t bad = xml.find('\0');
  const char* reason = "a NUL byte";
  iconv_t cd = iconv_open("UTF-8", "UTF-8");  // built into glibc: no gconv module is needed
  if (cd == reinterpret_cast<iconv_t>(-1))
    throw std::runtime_error("iconv cannot open UTF-8 to check a URDF file's encoding");
  {
    std::vector<char> scratch(4096);
    char* in = const_cast<char*>(xml.data());
    std::size_t in_left = xml.size();
    while (in_left > 0) {
      char* out = scratch.data();
      std::size_t out_left = scratch.size();
      if (iconv(cd, &in, &in_left, &out, &out_left) != static_cast<std::size_t>(-1)) break;
      if (errno == E2BIG) continue;  // scratch full: convert the rest
      const auto at = static_cast<std::size_t>(in - xml.data());
      if (at < bad) {
        bad = at;
        reason = errno == EINVAL ? "a UTF-8 sequence cut short" : "a byte that is not UTF-8";
      }
      break;
    }
    iconv_close(cd);
  }
  if (bad == std::string::npos) return;
  const std::size_t newline = bad == 0 ? std::string::npos : xml.rfind('\n', bad - 1);
  const int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + bad, '\n'));
  const int column = static_cast<int>(newline == std::string::npos ? bad + 1 : bad - newline);
  throw InputError(
      std::string("the file holds ") + reason + "; a URDF file must be UTF-8 text (ASCII is)",
      {file, line, column});
}

/// Refuses a '%' in any attribute value before urdfdom reads the file: urdfdom 3.0 passes some
/// attribute texts (an unparsable rpy, for one) to console_bridge as the printf format itself,
/// so "%n" in one wrote through a null pointer (found by fuzz_urdf). No URDF number or name
/// needs '%'; comments may hold it (urdfdom never prints them).
void check_percent_signs(const TiXmlElement* e, const std::string& file) {
  for (; e; e = e->NextSiblingElement()) {
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
      if (std::string_view(a->Value()).find('%') != std::string_view::npos)
        throw InputError(
            "attribute " + std::string(a->Name()) + " of <" + e->ValueStr() +
                "> holds '%', which no URDF number or name contains",
            {file, a->Row() > 0 ? a->Row() : e->Row(), a->Row() > 0 ? a->Column() : e->Column()});
    check_percent_signs(e->FirstChildElement(), file);
  }
}

/// The TinyXML view of the file: elements by name, for locations and attribute texts.
class Elements {
 public:
  Elements(const TiXmlElement* robot, std::string file) : file_(std::move(file)) {
    for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
         e = e->NextSiblingElement("joint"))
      if (const char* n = e->Attribute("name")) joints_.emplace(n, e);
    for (const TiXmlElement* e = robot->FirstChildElement("link"); e;
         e = e->NextSiblingElement("link"))
      if (const char* n = e->Attribute("name")) links_.emplace(n, e);
  }
  SourceLocation at(const TiXmlNode* e) const {
    return {file_, e ? e->Row() : 0, e ? e->Column() : 0};
  }
  SourceLocation joint_at(const std::string& name) const { return at(joint(name)); }
  const TiXmlElement* joint(const std::string& name) const {
    const auto it = joints_.find(name);
    return it == joints_.end() ? nullptr : it->second;
  }
  /// The location of the joint or link a urdfdom message names in brackets ("Joint [j] ...").
  SourceLocation locate(const std::string& message) const {
    for (std::size_t open = message.find('['); open != std::string::npos;
         open = message.find('[', open + 1)) {
      const std::size_t close = message.find(']', open);
      if (close == std::string::npos) break;
      const std::string name = message.substr(open + 1, close - open - 1);
      if (const auto j = joints_.find(name); j != joints_.end()) return at(j->second);
      if (const auto l = links_.find(name); l != links_.end()) return at(l->second);
    }
    return {file_, 0, 0};
  }
  const std::map<std::string, const TiXmlElement*>& joints() const { return joints_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::map<std::string, const TiXmlElement*> joints_, links_;
};

std::string attribute(const TiXmlElement* e, const char* name) {
  const char* v = e ? e->Attribute(name) : nullptr;
  return v ? v : "";
}

/// The tree checks whose urdfdom messages do not name the element: a link with two parents and
/// cycles of joints.
void check_tree(const Elements& el) {
  std::map<std::string, std::string> parent_joint;  // child link -> joint
  std::map<std::string, std::string> parent_link;   // child link -> parent link
  for (const auto& [name, e] : el.joints()) {
    const TiXmlElement* p = e->FirstChildElement("parent");
    const TiXmlElement* c = e->FirstChildElement("child");
    if (!p || !c) continue;  // urdfdom names the joint
    const std::string parent = attribute(p, "link"), child = attribute(c, "link");
    if (const auto it = parent_joint.find(child); it != parent_joint.end())
      throw InputError("link '" + child + "' is the child of both joint '" + it->second +
                           "' and joint '" + name + "'; a URDF must be a tree",
                       el.at(e));
    parent_joint[child] = name;
    parent_link[child] = parent;
  }
  for (const auto& [start, first_joint] : parent_joint) {
    std::string link = start;
    std::vector<std::string> path;
    std::set<std::string> seen;
    while (parent_link.count(link) && !seen.count(link)) {
      seen.insert(link);
      path.push_back(parent_joint[link]);
      link = parent_link[link];
    }
    if (link == start) {
      std::string joints;
      for (const std::string& j : path) joints += (joints.empty() ? "'" : ", '") + j + "'";
      throw InputError("joints " + joints + " form a cycle (link '" + start +
                           "' is its own ancestor); a URDF must be a tree",
                       el.joint_at(first_joint));
    }
  }
}

/// Three exact numbers from an attribute text such as "0 0.13585 -1e-3" (absent: `fallback`).
Vec3 numbers(const TiXmlElement* e, const char* attr, const Vec3& fallback, const std::string& what,
             const Elements& el) {
  const char* text = e ? e->Attribute(attr) : nullptr;
  if (!text) return fallback;
  std::istringstream words(text);
  std::vector<ex> values;
  for (std::string word; words >> word;) {
    try {
      const ex v = parse_expression(word, {});
      if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_rational())
        throw ExpressionError("not a decimal number", 1);
      values.push_back(v);
    } catch (const ExpressionError& err) {
      throw InputError(what + ": " + attr + "=\"" + text + "\": '" + word + "' is not a number (" +
                           err.what() + "); expected three decimal numbers",
                       el.at(e));
    }
  }
  if (values.size() != 3)
    throw InputError(what + ": " + attr + "=\"" + text + "\" has " + std::to_string(values.size()) +
                         " numbers; expected three",
                     el.at(e));
  return {values[0], values[1], values[2]};
}

/// One exact number from an attribute (absent: nullopt).
std::optional<ex> number(const TiXmlElement* e, const char* attr, const std::string& what,
                         const Elements& el) {
  const char* text = e ? e->Attribute(attr) : nullptr;
  if (!text) return std::nullopt;
  try {
    const ex v = parse_expression(text, {});
    if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_rational()) return v;
  } catch (const ExpressionError&) {
  }
  throw InputError(what + ": " + attr + "=\"" + text + "\" is not a decimal number", el.at(e));
}

/// Where attribute `name` of `e` is (the element when TinyXML gives no position).
SourceLocation attribute_at(const TiXmlElement* e, const char* name, const Elements& el) {
  for (const TiXmlAttribute* a = e ? e->FirstAttribute() : nullptr; a; a = a->Next())
    if (std::string_view(a->Name()) == name && a->Row() > 0)
      return {el.file(), a->Row(), a->Column()};
  return el.at(e);
}

/// A warning or note about valid input: for stderr, and (located) among the assumptions.
void notice(Chain& chain, SourceLocation at, std::string message, Severity severity) {
  Diagnostic d{std::move(at), std::move(message), severity};
  chain.assumptions.push_back(d.located());
  chain.warnings.push_back(std::move(d));
}

/// Warns when `value` (written `text`) looks like degrees, which URDF cannot mean.
void check_degrees(Chain& chain, const ex& value, const std::string& text, const std::string& what,
                   const SourceLocation& at) {
  const auto degrees = looks_like_degrees(value);
  if (!degrees) return;
  std::ostringstream radians;
  radians.precision(8);
  radians << GiNaC::ex_to<GiNaC::numeric>(value).to_double() * M_PI / 180;
  notice(chain, at,
         degrees_sentence(what, text, *degrees) + "; URDF angles are radians: write " +
             radians.str() + " if " + text + " degrees were meant",
         Severity::warning);
}

/// rpy angles near k pi/4 become k pi/4 (angle_snapping.hpp); each such change is an assumption
/// that quotes the attribute's own text (`text`, may be null). An angle that looks like degrees
/// gets a warning, one near a multiple of pi/6 a note (both located at `at`).
Vec3 snap_rpy(const Vec3& rpy, const char* text, const std::string& what,
              const AngleReading& angles, const SourceLocation& at, Chain& chain) {
  static const char* names[3] = {"roll", "pitch", "yaw"};
  std::vector<std::string> words;
  std::istringstream in(text ? text : "");
  for (std::string w; in >> w;) words.push_back(w);
  Vec3 out = rpy;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string written = i < words.size() ? words[i] : to_expression_string(rpy[i]);
    check_degrees(chain, rpy[i], written, what + " <origin> rpy " + names[i], at);
    const auto s = snap_angle(rpy[i], angles);
    if (!s) {
      if (const auto n = near_sixth(rpy[i], angles))
        notice(chain, at,
               near_sixth_sentence(what + " <origin> rpy " + names[i], written, *n) +
                   ", which a URDF cannot write exactly: it is kept as written; write " +
                   n->degrees + " in a DH file for an exact analysis" + near_sixth_reason(*n),
               Severity::note);
      continue;
    }
    out[i] = s->exact;
    chain.snapped_angles.push_back(s->difference);
    chain.assumptions.push_back(snap_assumption(what + ": rpy " + names[i], written, *s));
  }
  return out;
}

/// The unit axis with rational components: `axis` divided by its length, which must be rational.
Vec3 unit_axis(const Vec3& axis, const std::string& what, const SourceLocation& where) {
  const ex norm2 = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).expand();
  if (norm2.is_zero())
    throw InputError(what + ": the axis is the zero vector; expected a direction", where);
  const ex norm = GiNaC::sqrt(norm2);
  if (!GiNaC::is_a<GiNaC::numeric>(norm) || !GiNaC::ex_to<GiNaC::numeric>(norm).is_rational())
    throw InputError(what + ": the axis has length " + to_expression_string(norm) +
                         ", which is not rational; give an axis whose length is rational, such as "
                         "0 0 1 or 3 4 0",
                     where);
  return {axis[0] / norm, axis[1] / norm, axis[2] / norm};
}

bool all_zero(const Vec3& v) { return v[0].is_zero() && v[1].is_zero() && v[2].is_zero(); }

/// Appends one fixed transform, merging it into the previous one when that has no rotation
/// (Trans(a) Trans(b) R = Trans(a + b) R, exactly).
void append(std::vector<Fixed>& list, const Fixed& f) {
  if (all_zero(f[0]) && all_zero(f[1])) return;
  if (!list.empty() && all_zero(list.back()[1])) {
    const Vec3& a = list.back()[0];
    list.back() = {Vec3{a[0] + f[0][0], a[1] + f[0][1], a[2] + f[0][2]}, f[1]};
    return;
  }
  list.push_back(f);
}

/// The folded transforms as an OriginAxis (the last one its own origin, the rest before it).
OriginAxis take(std::vector<Fixed>& pending) {
  OriginAxis g;
  if (!pending.empty()) {
    g.xyz = pending.back()[0];
    g.rpy = pending.back()[1];
    pending.pop_back();
    g.fixed_before = pending;
  }
  pending.clear();
  return g;
}

std::string type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

std::vector<std::string> link_names(const urdf::ModelInterface& model) {
  std::vector<std::string> out;
  for (const auto& [name, link] : model.links_) out.push_back(name);
  return out;
}

urdf::LinkConstSharedPtr find_link(const urdf::ModelInterface& model, const std::string& name,
                                   const char* option) {
  if (auto l = model.getLink(name)) return l;
  throw InputError(std::string(option) + " '" + name + "': robot '" + model.getName() +
                   "' has no such link" + did_you_mean(name, link_names(model)));
}

void collect_leaves(const urdf::LinkConstSharedPtr& link, std::vector<std::string>& out) {
  if (link->child_links.empty()) out.push_back(link->name);
  for (const auto& c : link->child_links) collect_leaves(c, out);
}

}  // namespace

Chain parse_urdf(std::string_view text, const std::string& file, const UrdfChainOptions& options) {
  if (text.size() > max_dh_file_bytes)
    throw LimitError(file + ": the input is larger than " + std::to_string(max_dh_file_bytes) +
                     " bytes, the limit for a robot description");
  const std::string xml(text);
  check_encoding(xml, file);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw InputError(std::string("malformed XML: ") + doc.ErrorDesc(),
                     {file, doc.ErrorRow(), doc.ErrorCol()});
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot)
    throw InputError("no <robot> element; expected a URDF robot description", {file, 0, 0});
  check_percent_signs(robot, file);
  const Elements el(robot, file);
  check_tree(el);

  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> errors;
  {
    const std::lock_guard<std::mutex> lock(urdfdom_mutex());
    CaptureHandler capture;
    console_bridge::useOutputHandler(&capture);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      capture.errors.push_back(e.what());
    }
    console_bridge::restorePreviousOutputHandler();
    errors = std::move(capture.errors);
  }
  if (!model) {
    // One diagnostic per located message (naming a joint or link); the others add detail to the
    // first of those, or stand alone when none is located.
    std::vector<Diagnostic> ds;
    std::string detail;
    for (const std::string& m : errors) {
      const SourceLocation where = el.locate(m);
      if (where.known()) {
        ds.push_back({where, "urdfdom: " + m});
      } else if (m.find("not initialized correctly") == std::string::npos || errors.size() == 1) {
        detail += (detail.empty() ? "" : "; ") + m;
      }
    }
    if (ds.empty() && !detail.empty())
      ds.push_back({SourceLocation{file, 0, 0}, "urdfdom: " + detail});
    else if (!detail.empty())
      ds.front().message += " (" + detail + ")";
    if (ds.empty())
      throw InputError("urdfdom rejected the robot description", SourceLocation{file, 0, 0});
    throw InputError(std::move(ds));
  }

  const urdf::LinkConstSharedPtr base =
      options.base.empty() ? model->getRoot() : find_link(*model, options.base, "--base");
  if (!base) throw InputError("robot '" + model->getName() + "' has no root link", {file, 0, 0});
  urdf::LinkConstSharedPtr tip;
  if (!options.tip.empty()) {
    tip = find_link(*model, options.tip, "--tip");
  } else {
    std::vector<std::string> leaves;
    collect_leaves(base, leaves);
    if (leaves.size() != 1) {
      std::string list;
      for (const std::string& l : leaves) list += (list.empty() ? "" : ", ") + l;
      throw InputError("the link tree of robot '" + model->getName() + "' branches below '" +
                       base->name +
                       "'; choose the chain's end with --tip LINK, one of the leaves: " + list);
    }
    tip = model->getLink(leaves.front());
  }
  std::vector<urdf::JointConstSharedPtr> path;  // tip to base
  for (urdf::LinkConstSharedPtr l = tip; l != base; l = l->getParent()) {
    if (!l->getParent())
      throw InputError("link '" + tip->name + "' (--tip) is not below link '" + base->name +
                       "' (--base)");
    path.push_back(l->parent_joint);
  }

  Chain chain;
  chain.name = model->getName();
  chain.description = "URDF chain from link " + base->name + " to link " + tip->name;
  chain.source = file;
  std::vector<Fixed> pending;
  std::string last_fixed;  // names the tool origin
  std::vector<Diagnostic> problems;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Joint& uj = **it;
    const TiXmlElement* e = el.joint(uj.name);
    const std::string what = "joint '" + uj.name + "'";
    const SourceLocation where = el.at(e);
    if (uj.mimic) {
      problems.push_back(
          {where, what + " mimics joint '" + uj.mimic->joint_name +
                      "'; mimic joints are not supported, expected independent joints"});
      continue;
    }
    if (uj.type != urdf::Joint::REVOLUTE && uj.type != urdf::Joint::CONTINUOUS &&
        uj.type != urdf::Joint::PRISMATIC && uj.type != urdf::Joint::FIXED) {
      problems.push_back({where, what + " is " + type_name(uj.type) +
                                     "; expected revolute, continuous, prismatic or fixed"});
      continue;
    }
    const TiXmlElement* origin = e ? e->FirstChildElement("origin") : nullptr;
    const Vec3 xyz = numbers(origin, "xyz", Vec3{0, 0, 0}, what + " <origin>", el);
    const Vec3 rpy = snap_rpy(numbers(origin, "rpy", Vec3{0, 0, 0}, what + " <origin>", el),
                              origin ? origin->Attribute("rpy") : nullptr, what, options.angles,
                              attribute_at(origin, "rpy", el), chain);
    append(pending, {xyz, rpy});
    if (uj.type == urdf::Joint::FIXED) {
      last_fixed = uj.name;
      continue;
    }

    Joint j;
    j.type = uj.type == urdf::Joint::PRISMATIC ? JointType::prismatic : JointType::revolute;
    j.variable = "q";
    j.variable += std::to_string(chain.joints.size() + 1);
    j.where = where;
    OriginAxis g = take(pending);
    const TiXmlElement* axis = e ? e->FirstChildElement("axis") : nullptr;
    g.axis = unit_axis(numbers(axis, "xyz", Vec3{1, 0, 0}, what + " <axis>", el), what,
                       el.at(axis ? axis : e));
    g.name = uj.name;
    j.origin_axis = g;
    const bool revolute = j.type == JointType::revolute;
    j.limits = revolute ? Limits{-GiNaC::Pi, GiNaC::Pi} : Limits{-1, 1};
    if (uj.type != urdf::Joint::CONTINUOUS) {
      const TiXmlElement* limit = e ? e->FirstChildElement("limit") : nullptr;
      const auto lo = number(limit, "lower", what + " <limit>", el),
                 hi = number(limit, "upper", what + " <limit>", el);
      if (lo && hi && GiNaC::ex_to<GiNaC::numeric>(*lo) < GiNaC::ex_to<GiNaC::numeric>(*hi)) {
        j.limits = Limits{*lo, *hi};
        if (revolute) {
          check_degrees(chain, *lo, attribute(limit, "lower"), what + " <limit> lower",
                        attribute_at(limit, "lower", el));
          check_degrees(chain, *hi, attribute(limit, "upper"), what + " <limit> upper",
                        attribute_at(limit, "upper", el));
        }
      } else
        chain.assumptions.push_back(what + ": no usable <limit lower upper>; sampled over [" +
                                    to_expression_string(j.limits.lo) + ", " +
                                    to_expression_string(j.limits.hi) + "]");
    }
    chain.joints.push_back(std::move(j));
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  if (chain.joints.empty())
    throw InputError("no revolute, continuous or prismatic joint between link '" + base->name +
                         "' and link '" + tip->name + "'; nothing to analyse",
                     {file, 0, 0});
  if (chain.joints.size() > max_joints)
    throw InputError("the chain has " + std::to_string(chain.joints.size()) +
                         " moving joints; at most " + std::to_string(max_joints) + " are supported",
                     {file, 0, 0});
  if (!pending.empty()) {
    chain.tool_origin = take(pending);
    chain.tool_origin->name = last_fixed;
  }
  return chain;
}

Chain load_urdf_file(const std::string& path, const UrdfChainOptions& options) {
  return parse_urdf(read_input_file(path, "URDF"), path, options);
}

}  // namespace singscope::manipulators
