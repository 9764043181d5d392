// libFuzzer target: parse_dh() on arbitrary bytes. Bad input must end in an InputError (CONTRACT 3,
// exit 2); anything else escaping, a crash, a sanitizer report or a hang is a bug. A file that
// parses must survive the round trip through to_dh_file().
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

#include "manipulators/dh_file.hpp"
#include "manipulators/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > singscope::max_dh_file_bytes) return 0;  // load_dh_file() refuses these (LimitError)
  const std::string text(reinterpret_cast<const char*>(data), size);
  singscope::Chain chain;
  try {
    chain = singscope::parse_dh(text, "fuzz.yaml");
  } catch (const singscope::InputError&) {
    return 0;
  }
  const std::string printed = singscope::to_dh_file(chain);
  try {
    const singscope::Chain again = singscope::parse_dh(printed, "printed.yaml");
    if (!singscope::same_model(chain, again)) {
      std::fprintf(stderr, "round trip changed the model; printed file:\n%s\n", printed.c_str());
      std::abort();
    }
  } catch (const singscope::InputError& e) {
    std::fprintf(stderr, "printed file does not parse (%s):\n%s\n", e.what(), printed.c_str());
    std::abort();
  }
  return 0;
}
