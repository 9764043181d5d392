// Printing ring elements for reports: parser-readable text (docs/dh-files.md: cos(q2+q3), a2, 2159/5000)
// and LaTeX in textbook notation (c_{23}, s_{5}, a_{2}, \alpha_{2}).
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "symbolic/trig_ring.hpp"

namespace singscope::symbolic {

/// Text in the DH-file expression syntax (readable back by the parser).
std::string to_text(const GiNaC::ex& e);
/// LaTeX; parameter names get subscripts (a2 -> a_{2}) and Greek letters (alpha2 -> \alpha_{2}).
std::string to_tex(const GiNaC::ex& e);
/// The LaTeX name of an identifier as above.
std::string tex_identifier(const std::string& name);

}  // namespace singscope::symbolic
