// sws log info
#include <cstdio>
#include <memory>

#include "apps/sws/commands.h"
#include "stack/io/swslog_summary.h"

namespace sws::app {

void AddLogCommand(CLI::App& app) {
  CLI::App* log = app.add_subcommand("log", "Inspect run logs (.swslog)");
  log->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* info = log->add_subcommand("info", "Streams, rates, duration and metadata of a log");
  info->add_option("log", *file, "The .swslog file")->required();
  info->add_flag("--json", *json, "Print JSON instead of the table");
  info->callback([file, json] {
    const io::LogSummary s = io::SummarizeLog(*file);
    if (*json) {
      std::printf("%s\n", io::LogSummaryJson(s).dump(2).c_str());
    } else {
      std::fputs(io::FormatLogSummary(s).c_str(), stdout);
    }
  });
}

}  // namespace sws::app
