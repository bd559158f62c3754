// `femxdem presets`: the speed-accuracy presets (femxdem/scene/presets.hpp),
// one per line with what it trades.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "commands.hpp"
#include "femxdem/scene/presets.hpp"

namespace femxdem::cli {

Command add_presets_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("presets", "List the speed-accuracy presets");
  return {cmd, [] {
            for (const auto& n : preset_names())
              std::printf("%-10s %s\n", n.c_str(), find_preset(n).description.c_str());
            return 0;
          }};
}

}  // namespace femxdem::cli
