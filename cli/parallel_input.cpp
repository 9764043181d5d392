#include "cli/parallel_input.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace singscope::cli {

std::optional<ParallelMechanism> load_parallel(const std::string& robot) {
  std::error_code ec;
  if (robot != "-" && std::filesystem::is_regular_file(robot, ec)) {
    std::ifstream in(robot, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!is_parallel_file(text.str())) return std::nullopt;
    return parse_parallel(text.str(), robot);
  }
  if (const ParallelEntry* e = find_parallel_builtin(robot)) return parse_parallel(e->yaml, e->name);
  return std::nullopt;
}

}  // namespace singscope::cli
