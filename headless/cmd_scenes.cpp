// `femxdem scenes`: the embedded scenes (assets/scenes/), one name a line;
// `femxdem scenes --settings`: the settings tables' rows as docs/scenes.md
// shows them (femxdem/settings_table.hpp), to paste when a table changes.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"
#include "femxdem/scene/ve_scene.hpp"

namespace femxdem::cli {

Command add_scenes_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("scenes", "List the embedded scenes");
  auto settings = std::make_shared<bool>(false);
  cmd->add_flag("--settings", *settings,
                "Print the settings tables' rows as docs/scenes.md shows them instead");
  return {cmd, [settings] {
            if (*settings) {
              for (const SettingInfo& s : ve_settings_table())
                std::printf("%s\n", setting_markdown_row(s).c_str());
              for (const SettingInfo& s : macro_settings_table())
                std::printf("%s\n", setting_markdown_row(s).c_str());
              return 0;
            }
            for (const auto& n : embedded_scene_names()) std::printf("%s\n", n.c_str());
            return 0;
          }};
}

}  // namespace femxdem::cli
