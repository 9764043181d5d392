// Loading ROBOT for the verbs: one place, so every verb accepts the same paths, names and --task.
#include "cli/robot_input.hpp"

#include <algorithm>
#include <iostream>
#include <sstream>

#include "cli/usage_errors.hpp"
#include "singscope/manipulators/catalogue.hpp"
#include "singscope/manipulators/suggest.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::cli {

std::vector<TaskRow> parse_task(const std::string& text) {
  if (auto rows = named_task(text)) return *rows;
  std::string spaced = text;
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::istringstream words(spaced);
  std::vector<TaskRow> rows;
  std::vector<std::string> choices = task_names();
  for (TaskRow r : all_task_rows) choices.emplace_back(to_string(r));
  for (std::string word; words >> word;) {
    const auto row = task_row_from_string(word);
    if (!row.has_value() || std::find(rows.begin(), rows.end(), *row) != rows.end()) {
      std::string names;
      for (const std::string& n : task_names()) names += (names.empty() ? "" : ", ") + n;
      throw InputError("--task '" + text +
                       "': " + (row ? "row '" + word + "' given twice" : "unknown '" + word + "'") +
                       "; expected " + names + " or rows from vx vy vz wx wy wz" +
                       manipulators::did_you_mean(word, choices));
    }
    rows.push_back(*row);
  }
  if (rows.empty()) throw InputError("--task is empty; expected a task name or a list of rows");
  return rows;
}

void add_robot_options(CLI::App& command, RobotOptions& options) {
  command
      .add_option(
          "ROBOT", options.robot,
          "DH file (.yaml), URDF file (.urdf; another extension is read by its content), '-' for "
          "standard input, or a built-in name (singscope list)")
      ->required();
  command.add_option("--base", options.base,
                     "URDF: the chain's first link (default: the root link)");
  command.add_option("--tip", options.tip,
                     "URDF: the chain's last link (default: the single leaf below --base)");
  command.add_option(
      "--task", options.task,
      "task space: spatial, position, orientation, planar, planar-position, or rows like vx,vy,wz");
  command
      .add_option("--angles", options.angles,
                  "decimal angles of files (URDF rpy, DH alpha/theta): 'snapped' takes one within "
                  "--angle-tolerance of a multiple of pi/4 as that multiple (each listed as an "
                  "assumption); "
                  "'as-written' keeps every angle exactly as written")
      ->check(one_of({"snapped", "as-written"}))
      ->default_val("snapped");
  command
      .add_option("--angle-tolerance", options.angle_tolerance,
                  "radians: how close a decimal angle must be to a multiple of pi/4 to be snapped")
      ->check(CLI::Range(0.0, 0.1))
      ->default_val(1e-3);
}

manipulators::Chain load_robot(const RobotOptions& options) {
  const manipulators::AngleReading angles{options.angles == "as-written", options.angle_tolerance};
  manipulators::Chain chain = singscope::manipulators::load_robot(
      options.robot, manipulators::UrdfChainOptions{options.base, options.tip, angles});
  if (!options.task.empty()) chain.task = parse_task(options.task);
  // Valid input that is likely a mistake, or could be written exactly; the reports list the same
  // sentences among the assumptions.
  for (const Diagnostic& d : chain.warnings) std::cerr << d.format() << '\n';
  return chain;
}

}  // namespace singscope::cli
