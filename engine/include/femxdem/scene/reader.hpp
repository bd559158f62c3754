#pragma once
// Reading a JSON scene with validation: every key has a default and an
// allowed range; a value out of range, of the wrong type, or a key nobody
// asked for is an InputError naming the full key ("contact.friction") and
// what is allowed. A null is refused like a wrong type: a key is left out
// for its default, never set to null.
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "femxdem/io/json_text.hpp"  // parse_json_text
#include "femxdem/settings_table.hpp"

namespace femxdem {

class SceneReader {
 public:
  // `where` prefixes messages (a file name); `path` is the key prefix.
  SceneReader(const nlohmann::json& node, std::string where, std::string path = "");

  double number(const std::string& key, double fallback, double lo, double hi,
                bool lo_open = false);
  int integer(const std::string& key, int fallback, int lo, int hi);
  bool boolean(const std::string& key, bool fallback);
  // A settings-table row (femxdem/settings_table.hpp): reads `key` into
  // `value` (whose current value is the default) by its type, in its range.
  void field(const std::string& key, double& value, double lo, double hi, bool lo_open) {
    value = number(key, value, lo, hi, lo_open);
  }
  void field(const std::string& key, int& value, double lo, double hi, bool) {
    value = integer(key, value, static_cast<int>(lo), static_cast<int>(hi));
  }
  void field(const std::string& key, bool& value, double, double, bool) {
    value = boolean(key, value);
  }
  template <class E>
  requires std::is_enum_v<E>
  void field(const std::string& key, E& value, double, double, bool) {
    parse_setting_choice(choice(key, setting_choice_name(value), setting_choice_names<E>()), value);
  }
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  std::string text(const std::string& key, const std::string& fallback);
  std::vector<double> number_list(const std::string& key, const std::vector<double>& fallback,
                                  double lo, double hi);
  bool has(const std::string& key) const;
  // The value as it is (null if missing), marked as read: for keys of
  // several shapes that the caller checks itself (then fail() on a bad one).
  nlohmann::json raw(const std::string& key);
  SceneReader object(const std::string& key);  // a missing object reads as empty
  // Throws on keys that were never read.
  void finish() const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // While set (on the calling thread; nullptr stops it), every key any
  // reader asks for is added to `into` by its full path ("contact.friction";
  // sections are not): how a test holds docs/scenes.md to the keys the
  // readers know.
  static void record_keys(std::set<std::string>* into);

 private:
  const nlohmann::json* get(const std::string& key);
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  nlohmann::json node_;
  std::string where_, path_;
  std::set<std::string> read_;
};

// Reads every row of a settings table (femxdem/settings_table.hpp) from
// `reader` into the struct `settings`, in table order, each by
// SceneReader::field (the member's value is the default):
//   FEMXDEM_READ_SETTINGS(newton_reader, config.newton, FEMXDEM_NEWTON_SETTINGS);
#define FEMXDEM_READ_SETTING_ROW(type, name, def, lo, hi, lo_open, unit, doc) \
  reader.field(::femxdem::setting_key(#name), object.name, lo, hi, lo_open);
#define FEMXDEM_READ_SETTINGS(scene_reader, settings, TABLE)                            \
  [](::femxdem::SceneReader& reader, auto& object) { TABLE(FEMXDEM_READ_SETTING_ROW) }( \
      scene_reader, settings)

// Applies "a.b.c=value" overrides (value parsed as JSON, else taken as a
// string). A null value, a duplicated key or a too deep value is refused.
void apply_override(nlohmann::json& scene, const std::string& assignment);

}  // namespace femxdem
