// The small exception set of singscope; cli/ maps each onto the contract's exit codes
// (docs/command-line.md).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "singscope/vocabulary/source_location.hpp"

namespace singscope {

/// How bad a Diagnostic is: an error stops the run (InputError); a warning is valid input that
/// is likely a mistake (degrees written without `deg`); a note says how to write it exactly.
enum class Severity { error, warning, note };

/// One problem in the input, with its location when it comes from a file.
struct Diagnostic {
  SourceLocation where;
  std::string message;  ///< "what is wrong; expected ..." without the "error:" prefix
  Severity severity = Severity::error;
  /// "FILE:LINE:COL: error: message" ("warning:", "note:"; "error: message" without a location).
  std::string format() const;
  /// "FILE:LINE:COL: message": the sentence without the severity, as reports list it.
  std::string located() const;
};

/// Invalid input or usage (exit 2). Carries every problem found, one message each.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  explicit InputError(std::string message, SourceLocation where = {});
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A resource limit was reached (exit 3): what was reached and what to try.
class LimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace singscope
