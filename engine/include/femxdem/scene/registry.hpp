#pragma once
// The scenes shipped in assets/scenes/, embedded at build time so the
// program runs with no file; one registry for the CLI, GUI, tests and benches.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace femxdem {

struct LoadedScene {
  nlohmann::json json;
  std::string name;    // file stem, e.g. "cgm2-ve"
  std::string where;   // for messages: a path, or "embedded:NAME.json"
  std::string folder;  // where relative paths in the scene are resolved
};

std::vector<std::string> embedded_scene_names();

// The front ends that open a scene when none is named.
enum class FrontEnd {
  Cli,       // `femxdem run` with no scene, and `femxdem` alone
  Explorer,  // femxdem-explorer, and scripts/explore.sh's headless frames of it
  Browser,   // the explorer in a browser (gui/web)
};
// The embedded scene each front end opens when none is named. The one place
// that names them: the table, with each choice's reason, is in registry.cpp.
const char* default_scene(FrontEnd front_end);

// A path to a .json file, or the name of an embedded scene ("cgm2-ve" or
// "cgm2-ve.json"). Throws InputError if neither exists, the path is a folder
// or another non-file, or the JSON is malformed (json_text.hpp) or not a scene
// object.
// A "preset" key in the scene is resolved here (presets.hpp): the returned
// JSON holds the preset's values under the scene's own.
LoadedScene load_scene(const std::string& path_or_name);

// A scene is a JSON object without nulls (a key is left out for its
// default): InputError naming `where` and the key otherwise. load_scene and
// the scene parsers check it.
void check_scene_shape(const nlohmann::json& scene, const std::string& where);

}  // namespace femxdem
