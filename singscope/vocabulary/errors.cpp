#include "singscope/vocabulary/errors.hpp"

namespace singscope {

namespace {
std::string location_prefix(const SourceLocation& where) {
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.known()) out += ':' + std::to_string(where.line) + ':' + std::to_string(where.column);
    out += ": ";
  } else if (where.known()) {
    out += "<input>:" + std::to_string(where.line) + ':' + std::to_string(where.column) + ": ";
  }
  return out;
}
}  // namespace

std::string Diagnostic::format() const {
  const char* word = severity == Severity::warning ? "warning: "
                     : severity == Severity::note  ? "note: "
                                                   : "error: ";
  std::string out = location_prefix(where);
  out += word;
  out += message;
  return out;
}

std::string Diagnostic::located() const { return location_prefix(where) + message; }

namespace {
std::string join(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const auto& d : ds) {
    if (!out.empty()) out += '\n';
    out += d.format();
  }
  return out;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(std::string message, SourceLocation where)
    : InputError(std::vector<Diagnostic>{Diagnostic{std::move(where), std::move(message)}}) {}

}  // namespace singscope
