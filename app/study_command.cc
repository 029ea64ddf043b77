// `purkinje study <protocol>`: the thesis' evaluation protocols with their reports.
#include <memory>
#include <vector>

#include "app/study_commands.h"

namespace purkinje::app {
namespace {
CommandRegistrar reg("study", "Run an evaluation protocol and write its report",
                     [](CLI::App& c) -> CommandRun {
                       c.require_subcommand(1);
                       auto subs = std::make_shared<std::vector<StudySubcommand>>();
                       subs->push_back(AddGaze2dStudyCommand(c));
                       subs->push_back(AddGaze3dStudyCommand(c));
                       return [subs]() -> int {
                         for (const auto& s : *subs)
                           if (s.app->parsed()) return s.run();
                         return 2;
                       };
                     });
}  // namespace
}  // namespace purkinje::app
