#include "femxdem/settings_table.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "femxdem/error.hpp"

namespace femxdem {

std::vector<SettingInfo> join_settings(std::initializer_list<std::vector<SettingInfo>> tables) {
  std::vector<SettingInfo> rows;
  for (const std::vector<SettingInfo>& table : tables)
    rows.insert(rows.end(), table.begin(), table.end());
  return rows;
}

std::string format_setting_number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e6) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  char buf[40];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  // "1e+09" -> "1e9", "1e-04" -> "1e-4".
  std::string s = buf;
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
  std::string sign;
  if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) {
    if (exponent[0] == '-') sign = "-";
    exponent.erase(0, 1);
  }
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return mantissa + "e" + sign + exponent;
}

namespace {
std::string quoted(const std::string& name) {
  return "`\"" + name + "\"`";
}
}  // namespace

std::string setting_range_text(const SettingInfo& s) {
  if (s.type == SettingType::Boolean) return "bool";
  if (s.type == SettingType::Choice) {
    std::string list;
    for (const std::string& c : s.choices) list += (list.empty() ? "" : ", ") + quoted(c);
    return list;
  }
  return (s.lo_open ? "(" : "[") + format_setting_number(s.lo) + ", " +
         format_setting_number(s.hi) + "]";
}

std::string setting_markdown_row(const SettingInfo& s) {
  std::string fallback = s.type == SettingType::Boolean  ? (s.fallback != 0 ? "true" : "false")
                         : s.type == SettingType::Choice ? quoted(s.fallback_choice)
                                                         : format_setting_number(s.fallback);
  if (!s.unit.empty()) fallback += " " + s.unit;
  std::string doc;
  for (const char ch : s.doc) doc += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return "| `" + s.key + "` | " + fallback + " | " + setting_range_text(s) + " | " + doc + " |";
}

void require_setting_range(const std::string& key, double value, double lo, double hi,
                           bool lo_open) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (ok) return;
  std::ostringstream msg;
  msg << key << " = " << value << " is out of range " << (lo_open ? "(" : "[") << lo << ", " << hi
      << "]";
  throw InputError(msg.str());
}

}  // namespace femxdem
