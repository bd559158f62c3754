#include "femxdem/io/json_text.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "femxdem/error.hpp"

namespace femxdem {

using nlohmann::json;

namespace {

// Where the parser is, for messages: one frame per open object or array.
struct Frame {
  bool object = false;
  std::set<std::string> keys;  // keys seen so far (objects)
  std::string key;             // the last key (objects)
  long index = -1;             // the last element (arrays)
};

std::string path_of(const std::vector<Frame>& stack) {
  std::string p;
  for (const Frame& f : stack) {
    if (f.object) {
      if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
    } else if (f.index >= 0) {
      p += "[" + std::to_string(f.index) + "]";
    }
  }
  return p;
}

// The token of nlohmann's "number overflow parsing '1e400'".
std::string quoted_token(const std::string& message) {
  const auto a = message.find('\''), b = message.rfind('\'');
  return a != std::string::npos && b > a ? message.substr(a + 1, b - a - 1) : "a number";
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& where, bool* not_json) {
  // nlohmann's lexer takes a NUL byte for the end of the input: anything
  // after one (`{...}\0 garbage }}}`) would be accepted unread. No JSON text
  // holds one (inside strings it must be written \u0000).
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    if (not_json) {
      *not_json = true;
      return json();
    }
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n');
    throw InputError(
        where + ": a NUL byte at byte " + std::to_string(nul) + " (line " + std::to_string(line) +
        "): a scene is JSON text (no NUL byte in it, nothing but white space after its object)");
  }
  std::vector<Frame> stack;
  auto in = [&](const std::string& what) {
    std::string p = path_of(stack);
    if (p.size() > 80) p = p.substr(0, 80) + "...";
    return where + ": " + (p.empty() ? "" : p + ": ") + what;
  };
  // An array element starts: count it, for the path.
  auto element = [&]() {
    if (!stack.empty() && !stack.back().object) ++stack.back().index;
  };
  const json::parser_callback_t check = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        element();
        if (static_cast<int>(stack.size()) >= kMaxJsonDepth)
          throw InputError(in("nested deeper than " + std::to_string(kMaxJsonDepth) +
                              " levels (a scene needs a handful)"));
        stack.push_back(Frame{event == json::parse_event_t::object_start, {}, {}, -1});
        break;
      case json::parse_event_t::key: {
        Frame& f = stack.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second)
          throw InputError(in("given twice in the same object (a key may appear once)"));
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        stack.pop_back();
        break;
      case json::parse_event_t::value:
        // A scalar (objects and arrays come as *_start and *_end).
        element();
        break;
    }
    return true;
  };
  try {
    return json::parse(text, check);
  } catch (const json::parse_error& e) {
    if (not_json) {
      *not_json = true;
      return json();
    }
    throw InputError(where + ": malformed JSON (" + std::string(e.what()) + ")");
  } catch (const json::out_of_range& e) {
    // The overflowing number is the value being read: its array element has
    // not been counted yet.
    element();
    throw InputError(
        in(quoted_token(e.what()) + " is too large for a number (a double holds at most 1.8e308)"));
  } catch (const json::exception& e) {
    throw InputError(where + ": malformed JSON (" + std::string(e.what()) + ")");
  }
}

std::string find_null(const json& value, const std::string& prefix) {
  if (value.is_null()) return prefix.empty() ? "(the whole value)" : prefix;
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string p = find_null(*it, prefix.empty() ? it.key() : prefix + "." + it.key());
      if (!p.empty()) return p;
    }
  } else if (value.is_array()) {
    for (std::size_t k = 0; k < value.size(); ++k) {
      const std::string p = find_null(value[k], prefix + "[" + std::to_string(k) + "]");
      if (!p.empty()) return p;
    }
  }
  return "";
}

}  // namespace femxdem
