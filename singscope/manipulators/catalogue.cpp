// The catalogue parses the embedded YAML files (catalogue_files.hpp) with the same reader as user
// files, so a built-in arm is exactly what its YAML file says.
#include "singscope/manipulators/catalogue.hpp"

#include <filesystem>
#include <iostream>

#include "singscope/manipulators/catalogue_files.hpp"
#include "singscope/manipulators/dh_file.hpp"
#include "singscope/manipulators/input_file.hpp"
#include "singscope/manipulators/parallel.hpp"
#include "singscope/manipulators/suggest.hpp"
#include "singscope/manipulators/urdf_file.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::manipulators {

namespace {

std::string builtin_file_name(std::string_view name) { return "builtin:" + std::string(name); }

std::string unknown_robot_message(const std::string& spec) {
  std::vector<std::string> names = builtin_names();
  for (const ParallelEntry& p : parallel_catalogue()) names.push_back(p.name);
  return "unknown robot '" + spec +
         "'; expected a DH file, '-' for standard input or a built-in name" +
         did_you_mean(spec, names) + " (singscope list shows them all)";
}

std::string read_stdin() {
  std::string text;
  char buffer[65536];
  while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(std::cin.gcount()));
    if (text.size() > max_dh_file_bytes)
      throw LimitError("<stdin>: the input is larger than " + std::to_string(max_dh_file_bytes) +
                       " bytes, the limit for a DH file");
  }
  return text;
}

}  // namespace

const std::vector<CatalogueEntry>& catalogue() {
  static const std::vector<CatalogueEntry> entries = [] {
    std::vector<CatalogueEntry> out;
    for (std::size_t i = 0; i < detail::embedded_catalogue_size; ++i) {
      const detail::EmbeddedFile& f = detail::embedded_catalogue[i];
      const Chain chain = parse_dh(f.text, builtin_file_name(f.name));
      out.push_back({f.name, chain.name, chain.size(), chain.description, chain.source, f.text});
    }
    return out;
  }();
  return entries;
}

std::vector<std::string> builtin_names() {
  std::vector<std::string> out;
  for (const CatalogueEntry& e : catalogue()) out.push_back(e.name);
  return out;
}

const CatalogueEntry* find_builtin(std::string_view name) {
  for (const CatalogueEntry& e : catalogue())
    if (e.name == name) return &e;
  return nullptr;
}

namespace {

/// The embedded file of a built-in arm, without parsing the whole catalogue (one arm is parsed
/// per run: a few milliseconds of start-up saved).
const detail::EmbeddedFile* embedded_file(std::string_view name) {
  for (std::size_t i = 0; i < detail::embedded_catalogue_size; ++i)
    if (detail::embedded_catalogue[i].name == name) return &detail::embedded_catalogue[i];
  return nullptr;
}

}  // namespace

Chain builtin(std::string_view name) {
  const detail::EmbeddedFile* f = embedded_file(name);
  if (!f) throw InputError(unknown_robot_message(std::string(name)));
  return parse_dh(f->text, builtin_file_name(f->name));
}

Chain load_robot(const std::string& spec, const UrdfChainOptions& urdf) {
  if (spec == "-") {
    const std::string text = read_stdin();
    if (looks_like_xml(text)) return parse_urdf(text, "<stdin>", urdf);
    if (!urdf.base.empty() || !urdf.tip.empty())
      throw InputError("--base and --tip pick the chain of a URDF; standard input holds a DH file");
    return parse_dh(text, "<stdin>", urdf.angles);
  }
  std::error_code ec;
  const std::filesystem::path path(spec);
  if (std::filesystem::is_directory(path, ec))
    throw InputError("'" + spec + "' is a directory; expected a DH file or a built-in name");
  if (std::filesystem::exists(path, ec)) {
    // .urdf is URDF and .yaml/.yml a DH file; any other name (arm.xml, robot_description) is
    // read by its content, as standard input is.
    const std::string ext = path.extension().string();
    if (ext == ".urdf") return load_urdf_file(spec, urdf);
    const auto dh_only = [&] {
      if (!urdf.base.empty() || !urdf.tip.empty())
        throw InputError("--base and --tip pick the chain of a URDF file; '" + spec +
                         "' is a DH file");
    };
    if (ext == ".yaml" || ext == ".yml") {
      dh_only();
      return load_dh_file(spec, urdf.angles);
    }
    const std::string text = read_input_file(spec, "DH");
    if (looks_like_xml(text)) return parse_urdf(text, spec, urdf);
    dh_only();
    return parse_dh(text, spec, urdf.angles);
  }
  if (!urdf.base.empty() || !urdf.tip.empty())
    throw InputError("--base and --tip pick the chain of a .urdf file; '" + spec + "' is not one");
  if (embedded_file(spec)) return builtin(spec);
  const bool looks_like_path = spec.find('/') != std::string::npos || path.has_extension();
  if (looks_like_path)
    throw InputError("no such file '" + spec +
                     "'; expected a DH file, a .urdf file or a built-in name");
  throw InputError(unknown_robot_message(spec));
}

}  // namespace singscope::manipulators
