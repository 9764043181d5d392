#include "symbolic/expression_text.hpp"

#include <array>
#include <cctype>
#include <sstream>

namespace singscope::symbolic {

std::string to_text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << GiNaC::dflt << e;
  return os.str();
}

std::string tex_identifier(const std::string& name) {
  static constexpr std::array<const char*, 17> greek{"alpha", "beta", "gamma", "delta", "epsilon", "zeta",
                                                     "eta", "theta", "iota", "kappa", "lambda", "mu",
                                                     "nu", "phi", "psi", "omega", "sigma"};
  std::size_t split = name.size();
  while (split > 0 && std::isdigit(static_cast<unsigned char>(name[split - 1]))) --split;
  std::string base = name.substr(0, split), digits = name.substr(split);
  if (base.empty()) return name;
  for (const char* g : greek)
    if (base == g) base = std::string("\\") + g;
  if (base.size() > 1 && base[0] != '\\') base = "\\mathit{" + base + "}";
  return digits.empty() ? base : base + "_{" + digits + "}";
}

std::string to_tex(const GiNaC::ex& e) {
  // Plain symbols without a TeX name of their own get one (the ring's pairs already have theirs).
  GiNaC::exmap renamed;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) {
      const auto& s = GiNaC::ex_to<GiNaC::symbol>(*it);
      const std::string name = s.get_name();
      if (name.find('(') == std::string::npos && !renamed.count(*it))
        renamed[*it] = GiNaC::symbol(name, tex_identifier(name));
    }
  std::ostringstream os;
  os << GiNaC::latex << (renamed.empty() ? e : e.subs(renamed));
  return os.str();
}

}  // namespace singscope::symbolic
