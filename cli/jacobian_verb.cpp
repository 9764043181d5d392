// `singscope jacobian ROBOT [--frame K]`: the symbolic Jacobian (CONTRACT 2 and 8) as text, LaTeX
// or JSON (schema singscope.jacobian/1).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

#include "cli/analysis_options.hpp"
#include "cli/pipeline.hpp"
#include "cli/robot_input.hpp"
#include "cli/verbs.hpp"

namespace singscope::cli {

namespace {

std::string render_jacobian(const pipeline::JacobianView& v, Format format) {
  if (format == Format::json) {
    nlohmann::ordered_json j;
    j["schema"] = "singscope.jacobian/1";
    j["frame"] = v.frame;
    j["reference_point"] = v.reference_point;
    j["variables"] = v.variables;
    j["rows"] = v.rows;
    nlohmann::ordered_json m = nlohmann::ordered_json::array();
    for (const auto& row : v.matrix) {
      nlohmann::ordered_json r = nlohmann::ordered_json::array();
      for (const ExprText& e : row) r.push_back(e.text);
      m.push_back(r);
    }
    j["matrix"] = m;
    return j.dump(2) + "\n";
  }
  std::string out;
  if (format == Format::tex) {
    out += "% Jacobian in frame " + std::to_string(v.frame) + " about the " + v.reference_point + "\n";
    out += "J = \\begin{pmatrix}\n";
    for (const auto& row : v.matrix) {
      for (std::size_t c = 0; c < row.size(); ++c) out += (c ? " & " : "  ") + row[c].tex;
      out += " \\\\\n";
    }
    return out + "\\end{pmatrix}\n";
  }
  out += "Jacobian in frame " + std::to_string(v.frame) + " about the " + v.reference_point + "\n";
  out += "columns: ";
  for (std::size_t c = 0; c < v.variables.size(); ++c) out += (c ? ", " : "") + v.variables[c];
  out += "\n";
  std::size_t width = 1;
  for (const auto& row : v.matrix)
    for (const ExprText& e : row) width = std::max(width, e.text.size());
  for (std::size_t r = 0; r < v.matrix.size(); ++r) {
    out += v.rows[r] + " |";
    for (const ExprText& e : v.matrix[r]) out += "  " + e.text + std::string(width - e.text.size(), ' ');
    out += "\n";
  }
  return out;
}

}  // namespace

Verb add_jacobian_verb(CLI::App& app) {
  CLI::App* command = app.add_subcommand("jacobian", "print the symbolic geometric Jacobian");
  auto robot = std::make_shared<RobotOptions>();
  auto frame = std::make_shared<int>(0);
  auto format = std::make_shared<std::string>("text");
  add_robot_options(*command, *robot);
  command->add_option("--frame", *frame, "express J in frame K (0 = base, n = last frame)")->capture_default_str();
  command->add_option("--format", *format, "text, tex or json")->capture_default_str();
  return {command, [robot, frame, format] {
            const Format f = parse_format(*format, {Format::text, Format::tex, Format::json});
            std::cout << render_jacobian(pipeline::jacobian_view(load_robot(*robot), *frame), f);
            return 0;
          }};
}

}  // namespace singscope::cli
