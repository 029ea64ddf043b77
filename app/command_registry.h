// Subcommands of the `purkinje` program register themselves here, one file each
// (render_command.cc, track_command.cc, ...), so the executable stays thin:
//
//   static CommandRegistrar reg("render", "Render synthetic IR eye images", [](CLI::App& c) {
//     auto opts = std::make_shared<RenderOptions>();
//     c.add_option("--scene", opts->scene, "...")->required();
//     return [opts] { return RunRender(*opts); };   // exit code
//   });
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace purkinje::app {

using CommandRun = std::function<int()>;
using CommandSetup = std::function<CommandRun(CLI::App&)>;

struct CommandSpec {
  std::string name;
  std::string description;
  CommandSetup setup;
};

std::vector<CommandSpec>& Commands();

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string description, CommandSetup setup) {
    Commands().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

}  // namespace purkinje::app
