#pragma once
// Each `replay` subcommand registers itself on the CLI11 app; its callback runs the library
// function and sets `exitCode` (0 ok, 1 failure, 2 usage).

#include <CLI/CLI.hpp>

namespace kicklab::replay::cli {

void addDecideCommand(CLI::App& app, int& exitCode);
void addDemoCommand(CLI::App& app, int& exitCode);
void addImportCommand(CLI::App& app, int& exitCode);
void addRunCommand(CLI::App& app, int& exitCode);
void addSyncCommand(CLI::App& app, int& exitCode);
void addFrameCommand(CLI::App& app, int& exitCode);
void addLabelsCommand(CLI::App& app, int& exitCode);
void addReportCommand(CLI::App& app, int& exitCode);
void addExperimentCommand(CLI::App& app, int& exitCode);
void addInspectCommand(CLI::App& app, int& exitCode);

}  // namespace kicklab::replay::cli
