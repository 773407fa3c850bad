// Subcommand registration for the sws tool: each Add*Command adds its subcommands to the app and
// binds their handlers. Handlers throw sws::InputError for bad input; main turns that into a
// message and exit code 2.
#pragma once

#include <CLI/CLI.hpp>

namespace sws::app {

// Thrown by a handler that finished its work but must end with another exit status than 0 (the
// map build whose self-check does not trust its map: 3). main returns `code`.
struct ExitStatus {
  int code = 0;
};

void AddWorldCommand(CLI::App& app);
void AddSimCommand(CLI::App& app);
void AddLogCommand(CLI::App& app);
void AddClipCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddMapCommand(CLI::App& app);
void AddImportCommand(CLI::App& app);
void AddLocalizeCommand(CLI::App& app);
void AddCalibrateCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);

}  // namespace sws::app
