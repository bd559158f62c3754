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
#include <vector>

#include "femxdem/dem/model.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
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

// Every table's rows, VE and macro, as `femxdem scenes --settings` prints them.
std::vector<SettingInfo> all_settings() {
  std::vector<SettingInfo> rows = ve_settings_table();
  const std::vector<SettingInfo> macro = macro_settings_table();
  rows.insert(rows.end(), macro.begin(), macro.end());
  return rows;
}

// A key's section: everything before its last '.' ("macro.newton").
std::string section_of(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

TEST_CASE("scene settings tables match docs/scenes.md", "[scene][settings_table]") {
  const std::string doc =
      read_text(fs::path(FEMXDEM_TEST_DATA) / ".." / ".." / "docs" / "scenes.md");
  REQUIRE(!doc.empty());
  std::map<std::string, std::string> doc_rows;  // key -> the row as documented
  std::istringstream lines(doc);
  for (std::string line; std::getline(lines, line);)
    if (const std::string k = row_key(line); !k.empty()) doc_rows.emplace(k, line);
  const std::vector<SettingInfo> rows = all_settings();
  std::set<std::string> sections, table_keys;
  for (const SettingInfo& s : rows) {
    sections.insert(section_of(s.key));
    table_keys.insert(s.key);
    INFO("docs/scenes.md should have the row (femxdem scenes --settings prints them all):\n"
         << setting_markdown_row(s));
    REQUIRE(doc_rows.count(s.key) == 1);
    CHECK(doc_rows.at(s.key) == setting_markdown_row(s));
  }
  // Every section's tables are there: contact, dem, driver and the macro ones.
  for (const char* section :
       {"ve", "bonds", "contact", "dem", "driver", "test", "material", "material.elastic_skip",
        "macro", "macro.newton", "macro.tangent", "macro.output", "macro.output.ve_snapshots"})
    CHECK(sections.count(section) == 1);
  // And no documented key of those sections that the tables do not have,
  // but for the keys whose values no table row can hold, read by hand: a
  // choice that decides which other keys exist (material.type), the
  // closed-form laws' parameters, and lists of points and strains.
  const std::set<std::string> by_hand = {"material.type",
                                         "material.E",
                                         "material.initial_pressure",
                                         "material.weak_factor",
                                         "macro.output.ve_snapshots.gauss",
                                         "macro.output.ve_snapshots.eps11",
                                         "macro.output.gauss_points",
                                         "macro.load_schedule",
                                         "test.snapshots",
                                         "ve.packing_file"};
  for (const auto& [key, line] : doc_rows)
    if (sections.count(section_of(key)) && !by_hand.count(key)) {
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
    if (s.type == SettingType::Boolean || s.type == SettingType::Choice) continue;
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
  // An enum row: the paper's bond layouts (CGM1 to CGM3 and none), by name.
  CHECK(by_key.at("bonds.layout").choices ==
        std::vector<std::string>{"none", "uniform-weak", "uniform-strong", "meso-grains"});
  CHECK(by_key.at("bonds.layout").fallback_choice == "meso-grains");
  const std::string bad_layout =
      message_of(R"({"kind": "ve-biaxial", "bonds": {"layout": "uniform"}})");
  CHECK(bad_layout.find("bonds.layout") != std::string::npos);
  CHECK(bad_layout.find("uniform-weak") != std::string::npos);
  CHECK(by_key.at("test.strain_increment").fallback == dem::BiaxialSettings{}.strain_increment);
  CHECK(by_key.at("bonds.clusters").type == SettingType::Integer);
  CHECK(by_key.at("ve.radius_ratio").fallback == dem::PackingSettings{}.radius_ratio);
  CHECK(by_key.at("ve.discs").lo == 16);  // the narrowest periodic cell that holds (docs/scenes.md)
  // make_ve_model checks the same ranges for settings made in code.
  dem::DemSettings bad;
  bad.friction = -0.1;
  dem::DiscArrays discs;
  discs.resize(2);
  discs.r = {1e-3, 1e-3};
  CHECK_THROWS_WITH(dem::make_ve_model(bad, discs),
                    Catch::Contains("contact.friction") && Catch::Contains("[0, 100]"));
}

namespace {
std::string macro_message_of(const std::string& assignment) {
  LoadedScene s = load_scene("femxdem-tiny");
  apply_override(s.json, assignment);
  try {
    parse_macro_scene(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("the macro settings tables give the ranges and the choices", "[scene][settings_table]") {
  const auto rows = macro_settings_table();
  std::map<std::string, SettingInfo> by_key;
  for (const SettingInfo& s : rows) by_key.emplace(s.key, s);
  REQUIRE(by_key.size() == rows.size());  // no key twice
  // The defaults are the structs' (a scene that leaves a key out gets them).
  const fem::BiaxialConfig config;
  CHECK(by_key.at("macro.load_step").fallback == config.load_step);
  CHECK(by_key.at("macro.newton.divergence_factor").fallback == config.newton.divergence_factor);
  CHECK(by_key.at("macro.tangent.confirm_steps").fallback == config.tangent.confirm_steps);
  CHECK(by_key.at("macro.tangent.operator").fallback_choice == "cto_aeo");
  CHECK(by_key.at("material.trial_start").fallback_choice == "committed");
  CHECK(by_key.at("macro.top_platen").choices == std::vector<std::string>{"smooth", "rough"});
  for (const SettingInfo& s : rows) {
    INFO(s.key);
    if (s.type == SettingType::Boolean) {
      // A bool row takes true and false, and refuses anything else.
      CHECK(macro_message_of(s.key + "=" + (s.fallback != 0 ? "false" : "true")).empty());
      CHECK(macro_message_of(s.key + "=1").find(s.key) != std::string::npos);
    } else if (s.type == SettingType::Choice) {
      // Every listed name is taken; another is refused, naming the key and
      // every allowed name.
      for (const std::string& c : s.choices) CHECK(macro_message_of(s.key + "=" + c).empty());
      const std::string msg = macro_message_of(s.key + "=no_such_value");
      CHECK(msg.find(s.key) != std::string::npos);
      for (const std::string& c : s.choices) CHECK(msg.find("\"" + c + "\"") != std::string::npos);
    } else {
      // Just above the range: refused, naming the key and the table's range.
      const double above = s.type == SettingType::Integer ? s.hi + 1 : s.hi * (1 + 1e-9) + 1e-12;
      std::ostringstream value;
      value.precision(17);
      if (s.type == SettingType::Integer)
        value << static_cast<long long>(above);
      else
        value << above;
      const std::string msg = macro_message_of(s.key + "=" + value.str());
      CHECK(msg.find(s.key) != std::string::npos);
      CHECK(msg.find("out of range") != std::string::npos);
    }
  }
}

TEST_CASE("fem::validate checks the tables' ranges for settings made in code",
          "[scene][settings_table]") {
  fem::BiaxialConfig c;
  CHECK_NOTHROW(fem::validate(c));
  c.newton.tol_force = 2;
  CHECK_THROWS_WITH(fem::validate(c),
                    Catch::Contains("macro.newton.tol_force") && Catch::Contains("(0, 1]"));
  c = {};
  c.tangent.confirm_steps = 0;
  CHECK_THROWS_WITH(fem::validate(c),
                    Catch::Contains("macro.tangent.confirm_steps") && Catch::Contains("[1, 1000]"));
  c = {};
  c.nx = 0;
  CHECK_THROWS_WITH(fem::validate(c), Catch::Contains("macro.nx") && Catch::Contains("[1, 1000]"));
  // The rules between keys: load_step at most the target, weak_element in the mesh.
  c = {};
  c.load_step = 2 * c.axial_strain_target;
  CHECK_THROWS_WITH(fem::validate(c), Catch::Contains("macro.load_step"));
  c = {};
  c.weak_element = c.nx * c.ny + 1;
  CHECK_THROWS_WITH(fem::validate(c), Catch::Contains("macro.weak_element"));
  c.weak_element = c.nx * c.ny;
  CHECK_NOTHROW(fem::validate(c));
}

TEST_CASE("settings numbers are written as the docs write them", "[scene][settings_table]") {
  CHECK(format_setting_number(1000) == "1000");
  CHECK(format_setting_number(0.5) == "0.5");
  CHECK(format_setting_number(1e9) == "1e9");
  CHECK(format_setting_number(1e8) == "1e8");
  CHECK(format_setting_number(1e-4) == "0.0001");
  CHECK(format_setting_number(2e-5) == "2e-5");
  CHECK(format_setting_number(2147483647) == "2147483647");
  const SettingInfo s =
      make_setting_info<double>("contact.alpha", 1, 0, 1e6, true, "", "ft0/|fn0|");
  CHECK(setting_markdown_row(s) == "| `contact.alpha` | 1 | (0, 1e6] | ft0/\\|fn0\\| |");
  // An enum row: its default and its allowed names as JSON strings.
  const SettingInfo c = make_setting_info<fem::Predictor>(
      "macro.newton.predictor", fem::Predictor::PreviousStep, 0, 0, false, "", "first iterate");
  CHECK(setting_markdown_row(c) ==
        "| `macro.newton.predictor` | `\"previous_step\"` | `\"tangent\"`, `\"previous_step\"` | "
        "first iterate |");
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
