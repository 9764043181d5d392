#include "manipulators/chain.hpp"

#include "manipulators/symbols.hpp"

namespace singscope {

std::vector<GiNaC::symbol> Chain::variables() const {
  std::vector<GiNaC::symbol> out;
  out.reserve(joints.size());
  for (const Joint& j : joints) out.push_back(symbol_named(j.variable));
  return out;
}

GiNaC::exmap Chain::parameter_values() const {
  GiNaC::exmap m;
  for (const Parameter& p : parameters)
    if (p.value) m[symbol_named(p.name)] = *p.value;
  return m;
}

const Parameter* Chain::find_parameter(const std::string& n) const {
  for (const Parameter& p : parameters)
    if (p.name == n) return &p;
  return nullptr;
}

namespace {
bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); }
bool same(const DhRow& a, const DhRow& b) {
  return same(a.a, b.a) && same(a.alpha, b.alpha) && same(a.d, b.d) && same(a.theta, b.theta);
}
}  // namespace

bool same_model(const Chain& a, const Chain& b) {
  if (a.name != b.name || a.convention != b.convention || a.joints.size() != b.joints.size() ||
      a.parameters.size() != b.parameters.size() || a.task != b.task ||
      a.tool.has_value() != b.tool.has_value())
    return false;
  if (a.tool && !same(*a.tool, *b.tool)) return false;
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    const auto &p = a.parameters[i], &q = b.parameters[i];
    if (p.name != q.name || p.value.has_value() != q.value.has_value()) return false;
    if (p.value && !same(*p.value, *q.value)) return false;
  }
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    const auto &j = a.joints[i], &k = b.joints[i];
    if (j.type != k.type || j.variable != k.variable || !same(j.dh, k.dh) ||
        !same(j.limits.lo, k.limits.lo) || !same(j.limits.hi, k.limits.hi))
      return false;
  }
  return true;
}

}  // namespace singscope
