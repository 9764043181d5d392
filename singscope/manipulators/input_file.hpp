// Reading an input file (DH, URDF, parallel mechanism) with the size limit every reader shares.
#pragma once

#include <string>
#include <string_view>

namespace singscope::manipulators {

/// The whole file at `path`. A missing or unreadable file is an InputError naming `kind` ("DH",
/// "URDF"); one larger than max_dh_file_bytes (dh_file.hpp) a LimitError.
std::string read_input_file(const std::string& path, const std::string& kind);

/// True if `text` starts with '<' after an optional UTF-8 byte-order mark and blanks: XML (a
/// URDF), which no DH file (YAML) starts with.
bool looks_like_xml(std::string_view text);

}  // namespace singscope::manipulators
