#include "femxdem/scene/registry.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "femxdem/error.hpp"
#include "femxdem/scene/presets.hpp"
#include "femxdem/scene/reader.hpp"
#include "scene/embedded_file.hpp"

namespace femxdem {
namespace {

const EmbeddedFile kScenes[] = {
#include "embedded_scenes.inc"
};

}  // namespace

void check_scene_shape(const nlohmann::json& scene, const std::string& where) {
  if (!scene.is_object())
    throw InputError(
        where + ": the scene must be a JSON object ({...}), not " +
        (scene.is_null() ? std::string("null") : "a JSON " + std::string(scene.type_name())));
  if (const std::string key = find_null(scene); !key.empty())
    throw InputError(where + ": " + key +
                     " is null, which is not a value (leave the key out for its default)");
}

std::vector<std::string> embedded_scene_names() {
  std::vector<std::string> names;
  for (const auto& s : kScenes) {
    std::string f = s.file;
    names.push_back(f.substr(0, f.size() - 5));
  }
  return names;
}

const char* default_scene(FrontEnd front_end) {
  switch (front_end) {
    case FrontEnd::Cli:
      // The paper's CGM2 Volume Element alone (400 discs to 6 %, about 12 s):
      // what `femxdem run` with no scene has always run, as the README
      // ("Using femxdem") and docs/scenes.md document, a quick answer to a
      // bare command. Not the README's main job: scripts/explore.sh runs the
      // explorer's scene and names it.
      return "cgm2-ve";
    case FrontEnd::Explorer:
      // The explorer shows macro runs only ("kind": "fem-biaxial"); this is
      // the reduced CGM2 FEM×DEM biaxial test that forms its shear band to
      // 6 % in 2–3 minutes on 2 cores: the README's main job, live or, with
      // no display, as headless frames (scripts/explore.sh).
      return "cgm2-teaching";
    case FrontEnd::Browser:
      // One engine thread in WebAssembly: a femxdem-tiny load step takes
      // about a second there, a cgm2-teaching one tens of seconds, too long
      // for a page that must answer (docs/explorer.md, "In a browser").
      return "femxdem-tiny";
  }
  return "cgm2-ve";  // not reached: every FrontEnd is a case above
}

LoadedScene load_scene(const std::string& arg) {
  namespace fs = std::filesystem;
  LoadedScene out;
  std::error_code ec;
  const fs::file_status status = fs::status(arg, ec);
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw InputError("scene " + arg + ": is " +
                     (fs::is_directory(status) ? "a folder" : "not a regular file") +
                     ", not a scene file (.json)");
  if (fs::is_regular_file(status)) {
    std::ifstream in(arg);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) throw InputError(arg + ": cannot be read");
    out.where = arg;
    out.name = fs::path(arg).stem().string();
    out.folder = fs::absolute(fs::path(arg)).parent_path().string();
    out.json = parse_json_text(text.str(), arg);
    check_scene_shape(out.json, out.where);
    resolve_scene_preset(out.json, out.where);
    return out;
  }
  std::string name = arg;
  if (name.size() > 5 && name.substr(name.size() - 5) == ".json") name.resize(name.size() - 5);
  for (const auto& s : kScenes) {
    std::string f = s.file;
    if (f.substr(0, f.size() - 5) == name) {
      out.where = "embedded:" + f;
      out.name = name;
      out.folder = fs::current_path().string();
      out.json = parse_json_text(s.text, out.where);
      check_scene_shape(out.json, out.where);
      resolve_scene_preset(out.json, out.where);
      return out;
    }
  }
  std::string known;
  for (const auto& n : embedded_scene_names()) known += " " + n;
  throw InputError("scene " + arg +
                   ": no such file, and no embedded scene of that name (embedded:" + known + ")");
}

}  // namespace femxdem
