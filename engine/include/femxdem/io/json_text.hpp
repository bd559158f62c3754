#pragma once
// JSON text as femxdem reads it (scenes, presets, --set values): nlohmann's
// parser with three checks the plain parser does not make, each an InputError
// naming the key:
//  * a key given twice in one object (the plain parser keeps the last one
//    silently: "seed": 1, "seed": 7 would run seed 7);
//  * nesting deeper than kMaxJsonDepth (a 100 000-deep [[[…]]] would overflow
//    the stack in the recursive copy and dump of the parsed value);
//  * a number too large for a double (1e400): nlohmann reports it without
//    the key, as an exception the plain parse_error handler does not catch.
#include <nlohmann/json.hpp>
#include <string>

namespace femxdem {

inline constexpr int kMaxJsonDepth = 64;

// Parses `text`; every problem is an InputError prefixed by `where`. If
// `not_json` is given, text that is not JSON at all (a syntax error) sets it
// and returns null instead of throwing: --set takes such text as a string.
nlohmann::json parse_json_text(const std::string& text, const std::string& where,
                               bool* not_json = nullptr);

// The first null anywhere in `value`, as a key path ("ve.discs",
// "test.snapshots[1]"); empty if there is none. A null is never a default:
// scenes leave a key out for that.
std::string find_null(const nlohmann::json& value, const std::string& prefix = "");

}  // namespace femxdem
