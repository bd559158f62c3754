#include "femxdem/scene/branch.hpp"

#include <map>

#include "femxdem/error.hpp"

namespace femxdem {
namespace {

// Leaves of a JSON object by dotted key (arrays and scalars are leaves).
void flatten(const nlohmann::json& j, const std::string& prefix,
             std::map<std::string, nlohmann::json>& out) {
  if (j.is_object() && !j.empty()) {
    for (const auto& [k, v] : j.items()) flatten(v, prefix.empty() ? k : prefix + "." + k, out);
  } else {
    out[prefix] = j;
  }
}

std::string shown(const nlohmann::json& v) {
  return v.is_null() ? std::string("(not set)") : v.dump();
}

}  // namespace

bool branch_may_change(const std::string& key) {
  return key.rfind("macro.newton.", 0) == 0;
}

std::vector<BranchChange> branch_changes(const nlohmann::json& parent,
                                         const nlohmann::json& branch) {
  std::map<std::string, nlohmann::json> a, b;
  flatten(parent, "", a);
  flatten(branch, "", b);
  std::map<std::string, BranchChange> diff;
  for (const auto& [k, v] : a) {
    const auto it = b.find(k);
    if (it == b.end() || it->second != v)
      diff[k] = {k, v, it == b.end() ? nlohmann::json() : it->second};
  }
  for (const auto& [k, v] : b)
    if (!a.count(k)) diff[k] = {k, nlohmann::json(), v};
  std::vector<BranchChange> out;
  for (auto& [k, c] : diff) {
    if (!branch_may_change(k))
      throw InputError("--branch: \"" + k + "\" differs from the checkpoint's scene (" +
                       shown(c.parent) + " there, " + shown(c.branch) +
                       " here); a branch may change only the Newton settings (macro.newton.*)");
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace femxdem
