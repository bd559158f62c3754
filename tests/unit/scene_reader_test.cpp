// Scene JSON the plain parser would take silently or crash on (issue 16):
// duplicate keys, nulls, numbers beyond a double, deep nesting, a scene that
// is not an object, a folder given as a scene. Each is an InputError that
// names the key.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "femxdem/error.hpp"
#include "femxdem/io/json_text.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/reader.hpp"
#include "femxdem/scene/registry.hpp"
#include "femxdem/scene/ve_scene.hpp"

using namespace femxdem;
using Catch::Contains;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError");
  return "";
}

std::string parse_error(const std::string& text) {
  return error_of([&] { parse_json_text(text, "s.json"); });
}

}  // namespace

TEST_CASE("a key given twice is refused with its path", "[scenes][json]") {
  CHECK_THAT(parse_error(R"({"seed": 1, "seed": 7})"), Contains("s.json: seed: given twice"));
  CHECK_THAT(parse_error(R"({"ve": {"discs": 60, "seed": 2, "discs": 61}})"),
             Contains("ve.discs: given twice"));
  // The same key in different objects is no duplicate.
  CHECK_NOTHROW(
      parse_json_text(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 1}, {"x": 2}]})", "s.json"));
}

TEST_CASE("a number beyond a double is refused with its key, not aborted", "[scenes][json]") {
  CHECK_THAT(parse_error(R"({"sigma3": 1e400})"), Contains("sigma3: 1e400 is too large"));
  CHECK_THAT(parse_error(R"({"test": {"snapshots": [0.1, -2e999]}})"),
             Contains("test.snapshots[1]: -2e999 is too large"));
}

TEST_CASE("nesting deeper than the limit is refused before it is built", "[scenes][json]") {
  const std::string deep = "{\"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  CHECK_THAT(parse_error(deep), Contains("nested deeper than"));
  std::string ok = "{\"x\": ";
  for (int k = 0; k < kMaxJsonDepth - 2; ++k) ok += "[";
  for (int k = 0; k < kMaxJsonDepth - 2; ++k) ok += "]";
  CHECK_NOTHROW(parse_json_text(ok + "}", "s.json"));
}

TEST_CASE("text that is not JSON is a string for --set, an error for a scene", "[scenes][json]") {
  bool not_json = false;
  CHECK(parse_json_text("rough", "--set x", &not_json).is_null());
  CHECK(not_json);
  CHECK_THAT(parse_error(R"({"a": 1,})"), Contains("malformed JSON"));
  // --set takes the bare word as a string, but not a duplicated or deep value.
  nlohmann::json scene = nlohmann::json::object();
  apply_override(scene, "macro.top_platen=rough");
  CHECK(scene["macro"]["top_platen"] == "rough");
  CHECK_THAT(error_of([&] { apply_override(scene, R"(ve={"discs": 1, "discs": 2})"); }),
             Contains("--set ve: discs: given twice"));
  CHECK_THAT(error_of([&] { apply_override(scene, "sigma3=1e400"); }),
             Contains("--set sigma3: 1e400 is too large"));
}

TEST_CASE("a null is refused, naming the key, wherever it comes from", "[scenes][json]") {
  nlohmann::json scene = load_scene("cgm2-ve-small").json;
  CHECK_THAT(error_of([&] { apply_override(scene, "ve.discs=null"); }),
             Contains("--set ve.discs=null: null is not a value"));
  CHECK_THAT(error_of([&] { apply_override(scene, R"(ve={"discs": null})"); }),
             Contains("discs is null"));
  // In a scene built in memory (the GUI, the tests): the parser refuses it.
  LoadedScene s = load_scene("cgm2-ve-small");
  s.json["contact"]["friction"] = nullptr;
  CHECK_THAT(error_of([&] { parse_ve_scene(s); }), Contains("contact.friction is null"));
  LoadedScene m = load_scene("femxdem-tiny");
  m.json["macro"]["output"] = nullptr;
  CHECK_THAT(error_of([&] { parse_macro_scene(m); }), Contains("macro.output is null"));
  // And a SceneReader asked for a null key says so (it is not its default).
  SceneReader r(nlohmann::json{{"discs", nullptr}}, "here", "ve");
  CHECK_THAT(error_of([&] { r.integer("discs", 400, 2, 100000); }), Contains("ve.discs is null"));
}

TEST_CASE("a scene must be an object of a known kind", "[scenes][json]") {
  const auto dir =
      std::filesystem::temp_directory_path() / ("femxdem-scene-json-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto file = [&](const std::string& name, const std::string& text) {
    const std::string p = (dir / name).string();
    std::FILE* f = std::fopen(p.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return p;
  };
  CHECK_THAT(error_of([&] { load_scene(file("array.json", "[1, 2, 3]")); }),
             Contains("must be a JSON object") && Contains("array"));
  CHECK_THAT(error_of([&] { load_scene(file("null.json", "null")); }),
             Contains("must be a JSON object") && Contains("null"));
  CHECK_THAT(error_of([&] { load_scene(dir.string()); }), Contains("is a folder"));
  const LoadedScene k = load_scene(file("kind.json", R"({"kind": 5})"));
  CHECK_THAT(error_of([&] { scene_kind(k.json, k.where); }), Contains("kind = 5 is not one of"));
  CHECK(scene_kind(nlohmann::json::object(), "x") == SceneKind::VeBiaxial);
  CHECK(scene_kind(nlohmann::json{{"kind", "fem-biaxial"}}, "x") == SceneKind::FemBiaxial);
  CHECK_THAT(error_of([&] {
               scene_kind(nlohmann::json{{"kind", "fem"}}, "x");
             }),
             Contains("kind = \"fem\" is not one of \"ve-biaxial\", \"fem-biaxial\""));
  std::filesystem::remove_all(dir);
}

TEST_CASE("an integer above 2^63 is out of range, not wrapped negative", "[scenes][json]") {
  SceneReader r(parse_json_text(R"({"discs": 18446744073709551615})", "here"), "here");
  CHECK_THAT(error_of([&] { r.integer("discs", 400, 2, 100000); }),
             Contains("discs = 18446744073709551615 is out of range [2, 100000]"));
}
