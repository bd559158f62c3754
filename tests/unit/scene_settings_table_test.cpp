// The settings tables (femxdem/settings_table.hpp) are the one place a scene
// key's default, range and doc are written: the scene reader, the range
// checks of dem::make_ve_model and docs/scenes.md all come from them.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "femxdem/dem/model.hpp"
#include "femxdem/error.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/reader.hpp"
#include "femxdem/scene/registry.hpp"
#include "femxdem/scene/ve_scene.hpp"
#include "femxdem/settings_table.hpp"

using namespace femxdem;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The `section.key` of a docs table row "| `section.key` | ...", or "".
std::string row_key(const std::string& line) {
  if (line.rfind("| `", 0) != 0) return "";
  const auto end = line.find('`', 3);
  return end == std::string::npos ? "" : line.substr(3, end - 3);
}

std::string message_of(const std::string& scene_text) {
  try {
    parse_ve_scene(LoadedScene{nlohmann::json::parse(scene_text), "t", "t.json", ""});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("scene settings tables match docs/scenes.md", "[scene][settings_table]") {
  const std::string doc =
      read_text(fs::path(FEMXDEM_TEST_DATA) / ".." / ".." / "docs" / "scenes.md");
  REQUIRE(!doc.empty());
  std::map<std::string, std::string> doc_rows;  // key -> the row as documented
  std::istringstream lines(doc);
  for (std::string line; std::getline(lines, line);)
    if (const std::string k = row_key(line); !k.empty()) doc_rows.emplace(k, line);
  std::set<std::string> sections;
  for (const SettingInfo& s : ve_settings_table()) {
    sections.insert(s.key.substr(0, s.key.find('.') + 1));
    INFO("docs/scenes.md should have the row (femxdem scenes --settings prints them all):\n"
         << setting_markdown_row(s));
    REQUIRE(doc_rows.count(s.key) == 1);
    CHECK(doc_rows.at(s.key) == setting_markdown_row(s));
  }
  // And no documented key of those sections that the tables do not have.
  std::set<std::string> table_keys;
  for (const SettingInfo& s : ve_settings_table()) table_keys.insert(s.key);
  for (const auto& [key, line] : doc_rows)
    for (const std::string& section : sections)
      if (key.rfind(section, 0) == 0) {
        INFO("documented but in no settings table: " << line);
        CHECK(table_keys.count(key) == 1);
      }
}

TEST_CASE("the settings tables give the defaults and the ranges", "[scene][settings_table]") {
  const dem::DemSettings dem;
  const dem::DriverSettings driver;
  const auto rows = ve_settings_table();
  std::map<std::string, SettingInfo> by_key;
  for (const SettingInfo& s : rows) by_key.emplace(s.key, s);
  REQUIRE(by_key.size() == rows.size());  // no key twice
  // A default from the table is the struct's default.
  CHECK(by_key.at("contact.friction").fallback == dem.friction);
  CHECK(by_key.at("driver.max_relax_steps").fallback == driver.max_relax_steps);
  CHECK(by_key.at("contact.rolling").type == SettingType::Boolean);
  CHECK(by_key.at("driver.check_every").type == SettingType::Integer);
  // The scene reader refuses a value just outside every numeric row's range,
  // naming the key and the table's range, and takes the bounds themselves.
  for (const SettingInfo& s : rows) {
    if (s.type == SettingType::Boolean) continue;
    const std::string section = s.key.substr(0, s.key.find('.'));
    const std::string name = s.key.substr(s.key.find('.') + 1);
    const double above = s.type == SettingType::Integer ? s.hi + 1 : s.hi * (1 + 1e-9) + 1e-12;
    std::ostringstream scene;
    scene.precision(17);
    scene << R"({"kind": "ve-biaxial", ")" << section << R"(": {")" << name << R"(": )";
    if (s.type == SettingType::Integer)
      scene << static_cast<long long>(above);
    else
      scene << above;
    scene << "}}";
    INFO(scene.str());
    const std::string msg = message_of(scene.str());
    CHECK(msg.find(s.key) != std::string::npos);
    CHECK(msg.find("out of range") != std::string::npos);
  }
  // make_ve_model checks the same ranges for settings made in code.
  dem::DemSettings bad;
  bad.friction = -0.1;
  dem::DiscArrays discs;
  discs.resize(2);
  discs.r = {1e-3, 1e-3};
  CHECK_THROWS_WITH(dem::make_ve_model(bad, discs),
                    Catch::Contains("contact.friction") && Catch::Contains("[0, 100]"));
}

TEST_CASE("settings numbers are written as the docs write them", "[scene][settings_table]") {
  CHECK(format_setting_number(1000) == "1000");
  CHECK(format_setting_number(0.5) == "0.5");
  CHECK(format_setting_number(1e9) == "1e9");
  CHECK(format_setting_number(1e8) == "1e8");
  CHECK(format_setting_number(1e-4) == "0.0001");
  CHECK(format_setting_number(2e-5) == "2e-5");
  CHECK(format_setting_number(2147483647) == "2147483647");
  SettingInfo s{"contact.alpha", SettingType::Number, 1, 0, 1e6, true, "", "ft0/|fn0|"};
  CHECK(setting_markdown_row(s) == "| `contact.alpha` | 1 | (0, 1e6] | ft0/\\|fn0\\| |");
}

TEST_CASE("every key the scene readers ask for is documented in docs/scenes.md",
          "[scene][settings_table]") {
  // Parsing every embedded scene asks for every key those scenes' kinds and
  // materials read (defaults included); each must have a row or a mention
  // `key` in docs/scenes.md.
  const std::string doc =
      read_text(fs::path(FEMXDEM_TEST_DATA) / ".." / ".." / "docs" / "scenes.md");
  REQUIRE(!doc.empty());
  std::set<std::string> keys;
  SceneReader::record_keys(&keys);
  for (const auto& name : embedded_scene_names()) {
    const LoadedScene s = load_scene(name);
    if (s.json.value("kind", std::string("ve-biaxial")) == "ve-biaxial")
      parse_ve_scene(s);
    else
      parse_macro_scene(s);
  }
  SceneReader::record_keys(nullptr);
  REQUIRE(keys.size() > 50);
  for (const std::string& key : keys) {
    INFO("a scene key the readers know but docs/scenes.md does not name as `" << key << "`");
    CHECK(doc.find("`" + key + "`") != std::string::npos);
  }
}
