#include "singscope/manipulators/input_file.hpp"

#include <fstream>

#include "singscope/manipulators/dh_file.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::manipulators {

std::string read_input_file(const std::string& path, const std::string& kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("cannot open " + kind + " file '" + path + "'; expected a readable file");
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_dh_file_bytes)
      throw LimitError(path + ": the file is larger than " + std::to_string(max_dh_file_bytes) +
                       " bytes, the limit for a robot description; a DH table is a few hundred "
                       "bytes, check the path");
  }
  if (in.bad()) throw InputError("cannot read " + kind + " file '" + path + "'");
  return text;
}

bool looks_like_xml(std::string_view text) {
  std::size_t first = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  first = text.find_first_not_of(" \t\r\n", first);
  return first != std::string_view::npos && text[first] == '<';
}

}  // namespace singscope::manipulators
