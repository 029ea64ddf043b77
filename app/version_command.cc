// `purkinje version`: prints the version and the libraries it was built with.
#include <fmt/format.h>

#include <opencv2/core/version.hpp>

#include "app/command_registry.h"

namespace purkinje::app {
namespace {
CommandRegistrar reg("version", "Print version and library versions", [](CLI::App&) -> CommandRun {
  return [] {
    fmt::print("purkinje 0.1.0 (OpenCV {})\n", CV_VERSION);
    return 0;
  };
});
}  // namespace
}  // namespace purkinje::app
