#pragma once
// Settings from one table (MuJoCo's mjxmacro.h idea). A settings struct lists
// its scene keys once, as an X-macro of rows
//   X(type, name, default, lo, hi, lo_open, unit, doc)
// (type double, int, bool or an enum with a choice list; the range [lo, hi],
// or (lo, hi] when lo_open, unused for bool and enum rows; unit "" when
// dimensionless), and that one list makes
//   - the struct's members and their defaults,
//   - the scene reader's calls (SceneReader::field; scene/ve_scene.cpp,
//     scene/fem_config.cpp, scene/macro_scene.cpp),
//   - the range checks of code that takes the struct without a scene
//     (dem::make_ve_model, fem::validate),
//   - the rows of docs/scenes.md (setting_markdown_row; the test
//     "scene settings tables match docs/scenes.md" holds the page to them,
//     `femxdem scenes --settings` prints them).
// An enum row's allowed values are the enum's choice list
// (FEMXDEM_SETTING_CHOICES, found by argument-dependent lookup), which also
// names the values wherever the program writes them. A scene key that is a
// C++ keyword is spelled with a trailing underscore in its row (operator_):
// the key drops it.
#include <initializer_list>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace femxdem {

enum class SettingType { Number, Integer, Boolean, Choice };

// One allowed value of an enum row and its name in scenes and outputs.
template <class E>
struct SettingChoice {
  E value;
  const char* name;
};

// The choice list of enum E, in the order the docs list it (the first need
// not be the default):
//   FEMXDEM_SETTING_CHOICES(Predictor, {Predictor::Tangent, "tangent"}, …)
// in E's namespace defines setting_choices(E), which the helpers below find.
#define FEMXDEM_SETTING_CHOICES(E, ...)                                     \
  inline std::span<const ::femxdem::SettingChoice<E>> setting_choices(E) {  \
    static constexpr ::femxdem::SettingChoice<E> choices[] = {__VA_ARGS__}; \
    return choices;                                                         \
  }

// The name of an enum row's value ("?" for a value not in its list).
template <class E>
const char* setting_choice_name(E v) {
  for (const SettingChoice<E>& c : setting_choices(v))
    if (c.value == v) return c.name;
  return "?";
}

template <class E>
std::vector<std::string> setting_choice_names() {
  std::vector<std::string> names;
  for (const SettingChoice<E>& c : setting_choices(E{})) names.emplace_back(c.name);
  return names;
}

// The value named `name`; false (and `out` unchanged) if none is.
template <class E>
bool parse_setting_choice(const std::string& name, E& out) {
  for (const SettingChoice<E>& c : setting_choices(out))
    if (name == c.name) {
      out = c.value;
      return true;
    }
  return false;
}

template <class T>
constexpr SettingType setting_type_of() {
  if constexpr (std::is_enum_v<T>)
    return SettingType::Choice;
  else if constexpr (std::is_same_v<T, bool>)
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
  std::vector<std::string> choices;  // Choice: the allowed names, in the docs' order
  std::string fallback_choice;       // Choice: the default's name
};

// A row's scene key: its name without a trailing underscore (operator_).
inline std::string setting_key(std::string name) {
  if (!name.empty() && name.back() == '_') name.pop_back();
  return name;
}

template <class T>
SettingInfo make_setting_info(std::string key, T fallback, double lo, double hi, bool lo_open,
                              std::string unit, std::string doc) {
  SettingInfo s;
  s.key = std::move(key);
  s.type = setting_type_of<T>();
  if constexpr (std::is_enum_v<T>) {
    s.choices = setting_choice_names<T>();
    s.fallback_choice = setting_choice_name(fallback);
  } else {
    s.fallback = static_cast<double>(fallback);
  }
  s.lo = lo;
  s.hi = hi;
  s.lo_open = lo_open;
  s.unit = std::move(unit);
  s.doc = std::move(doc);
  return s;
}

// A table's rows as SettingInfo, keys prefixed with `section.`:
//   FEMXDEM_SETTING_INFOS("contact", FEMXDEM_CONTACT_SETTINGS)
#define FEMXDEM_SETTING_INFO_ROW(type, name, def, lo, hi, lo_open, unit, doc)                      \
  ::femxdem::make_setting_info<type>(prefix + ::femxdem::setting_key(#name), def, lo, hi, lo_open, \
                                     unit, doc),
#define FEMXDEM_SETTING_INFOS(section, TABLE)                                    \
  [] {                                                                           \
    const std::string prefix = std::string(section) + ".";                       \
    return std::vector<::femxdem::SettingInfo>{TABLE(FEMXDEM_SETTING_INFO_ROW)}; \
  }()

// Several tables' rows, one after the other.
std::vector<SettingInfo> join_settings(std::initializer_list<std::vector<SettingInfo>> tables);

// A number as the docs show it: an integer below a million in full, any
// other value as the shortest %g that reads back the same, with the exponent
// written 1e9, 1e-4.
std::string format_setting_number(double v);
// "[lo, hi]", "(lo, hi]", "bool", or the choices as `"a"`, `"b"`.
std::string setting_range_text(const SettingInfo& s);
// | `key` | default [unit] | range | doc |, with '|' in the doc escaped.
std::string setting_markdown_row(const SettingInfo& s);

// InputError "KEY = value is out of range [lo, hi]" unless value is in the
// row's range (a bool always is): for settings given in code, not a scene.
void require_setting_range(const std::string& key, double value, double lo, double hi,
                           bool lo_open);
inline void require_setting_range(const std::string& key, int value, double lo, double hi,
                                  bool lo_open) {
  require_setting_range(key, static_cast<double>(value), lo, hi, lo_open);
}
inline void require_setting_range(const std::string&, bool, double, double, bool) {}
template <class E>
requires std::is_enum_v<E>
void require_setting_range(const std::string&, E, double, double, bool) {}

// A table's range checks, keys prefixed with `section.`: for fem::validate
// and dem::make_ve_model, which take settings made in code.
//   FEMXDEM_CHECK_SETTINGS("macro.newton", s, FEMXDEM_NEWTON_SETTINGS)
#define FEMXDEM_CHECK_SETTING_ROW(type, name, def, lo, hi, lo_open, unit, doc)                  \
  ::femxdem::require_setting_range(prefix + ::femxdem::setting_key(#name), object.name, lo, hi, \
                                   lo_open);
#define FEMXDEM_CHECK_SETTINGS(section, settings, TABLE)   \
  [&](const auto& object) {                                \
    const std::string prefix = std::string(section) + "."; \
    TABLE(FEMXDEM_CHECK_SETTING_ROW)                       \
  }(settings)

}  // namespace femxdem
