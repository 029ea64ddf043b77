// Subcommands of `purkinje study`, one file each (study_gaze3d_command.cc, ...). Each adds its
// subcommand to `study` and returns it with what runs when it is chosen; study_command.cc
// owns the top-level `study` command and dispatches.
#pragma once

#include <CLI/CLI.hpp>

#include "app/command_registry.h"

namespace purkinje::app {

struct StudySubcommand {
  CLI::App* app = nullptr;
  CommandRun run;
};

/// `purkinje study gaze2d`: the 2D gaze accuracy study (eval/gaze2d/gaze2d_study.h).
StudySubcommand AddGaze2dStudyCommand(CLI::App& study);

/// `purkinje study gaze3d`: the 3D gaze protocol and report (eval/gaze3d/gaze3d_study.h).
StudySubcommand AddGaze3dStudyCommand(CLI::App& study);

}  // namespace purkinje::app
