// purkinje: the command-line front end. Each subcommand lives in its own *_command.cc.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <exception>
#include <map>

#include "app/command_registry.h"

namespace purkinje::app {
std::vector<CommandSpec>& Commands() {
  static std::vector<CommandSpec> commands;
  return commands;
}
}  // namespace purkinje::app

int main(int argc, char** argv) {
  using namespace purkinje::app;
  CLI::App app{"Purkinje: stereo IR eye-gaze tracking for surgical robotics, with its simulator"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Debug logging");
  auto& specs = Commands();
  std::sort(specs.begin(), specs.end(), [](auto& a, auto& b) { return a.name < b.name; });
  std::map<CLI::App*, CommandRun> runs;
  for (auto& spec : specs) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    runs[sub] = spec.setup(*sub);
  }
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info);
  // Flush on every info-or-worse line so that a crash loses at most the line being written.
  spdlog::flush_on(spdlog::level::info);
  for (auto& [sub, run] : runs) {
    if (sub->parsed()) {
      try {
        const int rc = run();
        spdlog::default_logger()->flush();
        return rc;
      } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
        spdlog::default_logger()->flush();
        return 1;
      }
    }
  }
  return 2;
}
