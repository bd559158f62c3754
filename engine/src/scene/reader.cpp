#include "femxdem/scene/reader.hpp"

#include <cmath>
#include <sstream>

#include "femxdem/error.hpp"

namespace femxdem {

using nlohmann::json;

namespace {
// SceneReader::record_keys: the keys this thread's readers ask for.
thread_local std::set<std::string>* key_recorder = nullptr;
}  // namespace

void SceneReader::record_keys(std::set<std::string>* into) {
  key_recorder = into;
}

SceneReader::SceneReader(const json& node, std::string where, std::string path)
    : node_(node.is_null() ? json::object() : node),
      where_(std::move(where)),
      path_(std::move(path)) {
  if (!node_.is_object()) {
    throw InputError(where_ + ": " + (path_.empty() ? "the scene" : path_) +
                     " must be a JSON object");
  }
}

void SceneReader::fail(const std::string& key, const std::string& what) const {
  throw InputError(where_ + ": " + full(key) + " " + what);
}

const json* SceneReader::get(const std::string& key) {
  read_.insert(key);
  if (key_recorder) key_recorder->insert(full(key));
  auto it = node_.find(key);
  if (it == node_.end()) return nullptr;
  if (it->is_null()) fail(key, "is null: give a value, or leave the key out for its default");
  return &*it;
}

bool SceneReader::has(const std::string& key) const {
  auto it = node_.find(key);
  return it != node_.end() && !it->is_null();
}

json SceneReader::raw(const std::string& key) {
  const json* v = get(key);
  return v ? *v : json();
}

double SceneReader::number(const std::string& key, double fallback, double lo, double hi,
                           bool lo_open) {
  const json* v = get(key);
  std::ostringstream range;
  range << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
  if (!v) return fallback;
  if (!v->is_number()) fail(key, "must be a number in " + range.str());
  const double x = v->get<double>();
  if (!std::isfinite(x) || (lo_open ? !(x > lo) : !(x >= lo)) || !(x <= hi)) {
    std::ostringstream msg;
    msg << "= " << x << " is out of range " << range.str();
    fail(key, msg.str());
  }
  return x;
}

int SceneReader::integer(const std::string& key, int fallback, int lo, int hi) {
  const json* v = get(key);
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!v) return fallback;
  if (!v->is_number_integer()) fail(key, "must be an integer in " + range);
  // Above 2^63 − 1 the value is only held unsigned: get<long long> would wrap.
  if (v->is_number_unsigned() && v->get<unsigned long long>() > static_cast<unsigned long long>(hi))
    fail(key, "= " + v->dump() + " is out of range " + range);
  const auto x = v->get<long long>();
  if (x < lo || x > hi) fail(key, "= " + std::to_string(x) + " is out of range " + range);
  return static_cast<int>(x);
}

bool SceneReader::boolean(const std::string& key, bool fallback) {
  const json* v = get(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "must be true or false");
  return v->get<bool>();
}

std::string SceneReader::choice(const std::string& key, const std::string& fallback,
                                const std::vector<std::string>& allowed) {
  const json* v = get(key);
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "must be one of " + list);
  const auto s = v->get<std::string>();
  for (const auto& a : allowed) {
    if (s == a) return s;
  }
  fail(key, "= \"" + s + "\" is not one of " + list);
}

std::string SceneReader::text(const std::string& key, const std::string& fallback) {
  const json* v = get(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "must be a string");
  return v->get<std::string>();
}

std::vector<double> SceneReader::number_list(const std::string& key,
                                             const std::vector<double>& fallback, double lo,
                                             double hi) {
  const json* v = get(key);
  if (!v) return fallback;
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  if (!v->is_array()) fail(key, "must be a list of numbers in " + range.str());
  std::vector<double> out;
  for (const auto& e : *v) {
    if (!e.is_number()) fail(key, "must be a list of numbers in " + range.str());
    const double x = e.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) {
      std::ostringstream msg;
      msg << "contains " << x << ", out of range " << range.str();
      fail(key, msg.str());
    }
    out.push_back(x);
  }
  return out;
}

SceneReader SceneReader::object(const std::string& key) {
  const json* v = get(key);
  if (key_recorder) key_recorder->erase(full(key));  // a section, not a key
  if (v && !v->is_object()) fail(key, "must be a JSON object");
  return SceneReader(v ? *v : json::object(), where_, full(key));
}

void SceneReader::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!read_.count(it.key())) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      fail(it.key(), "is not a known key here (known: " + known + ")");
    }
  }
}

void apply_override(json& scene, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + assignment + ": expected key=value, e.g. contact.friction=0.3");
  }
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  bool not_json = false;
  json value = parse_json_text(text, "--set " + key, &not_json);
  if (not_json) value = text;
  if (const std::string null = find_null(value); !null.empty())
    throw InputError("--set " + assignment + ": " +
                     (value.is_null() ? "null is not a value (leave the --set out to keep the "
                                        "scene's value)"
                                      : null + " is null, which is not a value"));
  json* node = &scene;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (part.empty()) throw InputError("--set " + assignment + ": empty key component");
    if (!node->is_object())
      throw InputError("--set " + assignment + ": " + part + " is inside a non-object");
    if (dot == std::string::npos) {
      (*node)[part] = value;
      return;
    }
    node = &(*node)[part];
    if (node->is_null()) *node = json::object();
    start = dot + 1;
  }
}

}  // namespace femxdem
