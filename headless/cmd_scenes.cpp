// `femxdem scenes`: the embedded scenes (assets/scenes/), one name a line.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "commands.hpp"
#include "femxdem/scene/registry.hpp"

namespace femxdem::cli {

Command add_scenes_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("scenes", "List the embedded scenes");
  return {cmd, [] {
            for (const auto& n : embedded_scene_names()) std::printf("%s\n", n.c_str());
            return 0;
          }};
}

}  // namespace femxdem::cli
