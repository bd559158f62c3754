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

const char* default_scene_name() {
  return "cgm2-ve";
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
