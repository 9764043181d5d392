// singscope: the command-line program (CONTRACT 1-3).
#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"singscope: symbolic singularity and genericity analysis of robot manipulators"};
  app.set_version_flag("--version", std::string("singscope ") + SINGSCOPE_VERSION);
  app.require_subcommand(0, 1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (app.get_subcommands().empty()) std::cout << app.help();
  return 0;
}
