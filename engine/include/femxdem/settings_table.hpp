#pragma once
// Settings from one table (MuJoCo's mjxmacro.h idea). A settings struct lists
// its scene keys once, as an X-macro of rows
//   X(type, name, default, lo, hi, lo_open, unit, doc)
// (type double, int or bool; the range [lo, hi], or (lo, hi] when lo_open;
// unit "" when dimensionless), and that one list makes
//   - the struct's members and their defaults,
//   - the scene reader's calls (SceneReader::field, scene/ve_scene.cpp),
//   - the range checks of code that takes the struct without a scene
//     (dem::make_ve_model),
//   - the rows of docs/scenes.md (setting_markdown_row; the test
//     "scene settings tables match docs/scenes.md" holds the page to them,
//     `femxdem scenes --settings` prints them).
#include <string>
#include <type_traits>
#include <vector>

namespace femxdem {

enum class SettingType { Number, Integer, Boolean };

template <class T>
constexpr SettingType setting_type_of() {
  if constexpr (std::is_same_v<T, bool>)
    return SettingType::Boolean;
  else if constexpr (std::is_integral_v<T>)
    return SettingType::Integer;
  else
    return SettingType::Number;
}

// One row of a table, with its full scene key ("contact.friction").
struct SettingInfo {
  std::string key;
  SettingType type = SettingType::Number;
  double fallback = 0;  // the default (a bool as 0 or 1)
  double lo = 0, hi = 0;
  bool lo_open = false;
  std::string unit;
  std::string doc;
};

// A table's rows as SettingInfo, keys prefixed with `section.`:
//   FEMXDEM_SETTING_INFOS("contact", FEMXDEM_CONTACT_SETTINGS)
#define FEMXDEM_SETTING_INFO_ROW(type, name, def, lo, hi, lo_open, unit, doc) \
  ::femxdem::SettingInfo{prefix + #name,                                      \
                         ::femxdem::setting_type_of<type>(),                  \
                         double(def),                                         \
                         lo,                                                  \
                         hi,                                                  \
                         lo_open,                                             \
                         unit,                                                \
                         doc},
#define FEMXDEM_SETTING_INFOS(section, TABLE)                                    \
  [] {                                                                           \
    const std::string prefix = std::string(section) + ".";                       \
    return std::vector<::femxdem::SettingInfo>{TABLE(FEMXDEM_SETTING_INFO_ROW)}; \
  }()

// A number as the docs show it: an integer below a million in full, any
// other value as the shortest %g that reads back the same, with the exponent
// written 1e9, 1e-4.
std::string format_setting_number(double v);
// "[lo, hi]", "(lo, hi]", or "bool".
std::string setting_range_text(const SettingInfo& s);
// | `key` | default [unit] | range | doc |, with '|' in the doc escaped.
std::string setting_markdown_row(const SettingInfo& s);

// InputError "KEY = value is out of range [lo, hi]" unless value is in the
// row's range (a bool always is): for settings given in code, not a scene.
void require_setting_range(const std::string& key, double value, double lo, double hi,
                           bool lo_open);
inline void require_setting_range(const std::string&, bool, double, double, bool) {}

}  // namespace femxdem
