// sws: the testbed's one command-line tool. See `sws --help` and docs/cli.md.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "apps/sws/commands.h"
#include "stack/common/error.h"
#include "stack/common/version.h"

int main(int argc, char** argv) {
  CLI::App app{"sws: simulation-first testbed and autonomy stack for smart wheelchairs on city sidewalks"};
  app.set_version_flag("--version", std::string("sws ") + sws::kVersion);
  app.require_subcommand(1);
  int verbosity = 0;
  app.add_flag("-v,--verbose", verbosity, "More log output (-v info, -vv debug)");
  app.parse_complete_callback([&] {
    spdlog::set_level(verbosity >= 2 ? spdlog::level::debug : verbosity == 1 ? spdlog::level::info : spdlog::level::warn);
  });
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  sws::app::AddWorldCommand(app);
  sws::app::AddSimCommand(app);
  sws::app::AddLogCommand(app);
  sws::app::AddClipCommand(app);
  sws::app::AddBenchCommand(app);
  sws::app::AddMapCommand(app);
  sws::app::AddImportCommand(app);
  sws::app::AddLocalizeCommand(app);
  sws::app::AddCalibrateCommand(app);
  sws::app::AddRunCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad command line exits 2, like every other bad input.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const sws::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const sws::app::ExitStatus& e) {
    return e.code;
  }
  return 0;
}
