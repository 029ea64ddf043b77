// `purkinje generate-endoscope-assets --out assets/endoscope`: writes the endoscope scene's
// procedural meshes (OBJ+MTL) and their landmark files (sim/endoscope/endoscope_assets.h).
#include <spdlog/spdlog.h>

#include <memory>
#include <string>

#include "app/command_registry.h"
#include "sim/endoscope/endoscope_assets.h"

namespace purkinje::app {
namespace {

CommandRegistrar reg("generate-endoscope-assets",
                     "Write the endoscope scene meshes (OBJ/MTL) and landmarks",
                     [](CLI::App& c) -> CommandRun {
                       auto out = std::make_shared<std::string>("assets/endoscope");
                       c.add_option("--out", *out, "Output folder")->capture_default_str();
                       return [out] {
                         const auto files = sim::WriteEndoscopeAssets(*out);
                         spdlog::info("wrote {} files to {}", files.size(), *out);
                         return 0;
                       };
                     });

}  // namespace
}  // namespace purkinje::app
