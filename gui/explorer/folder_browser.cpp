#include "folder_browser.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "femxdem/frame/step_journal.hpp"

namespace femxdem::explorer {

namespace fs = std::filesystem;

FolderListing list_folder(const std::string& dir) {
  FolderListing l;
  std::error_code ec;
  fs::path d = fs::absolute(dir.empty() ? fs::path(".") : fs::path(dir), ec).lexically_normal();
  if (!d.has_filename() && d != d.root_path()) d = d.parent_path();  // "a/b/" → "a/b"
  l.dir = d.string();
  if (d != d.root_path()) l.parent = d.parent_path().string();
  fs::directory_iterator it(d, ec), end;
  if (ec) {
    l.error = ec.message();
    return l;
  }
  for (; !ec && it != end; it.increment(ec)) {
    std::error_code e2;
    if (!it->is_directory(e2)) continue;
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    const fs::path p = it->path();
    const bool run =
        fs::is_regular_file(p / frame::kStepsFile, e2) && fs::is_regular_file(p / "macro.csv", e2);
    l.folders.push_back({name, p.string(), run});
  }
  std::sort(l.folders.begin(), l.folders.end(),
            [](const FolderEntry& a, const FolderEntry& b) { return a.name < b.name; });
  return l;
}

bool FolderBrowser::draw(char* path, std::size_t path_size, EventLog& log) {
  if (!listed_) listing_ = list_folder(start_), listed_ = true;
  std::string go;  // the folder to list next
  bool picked = false;
  ImGui::TextWrapped("in %s", listing_.dir.c_str());
  if (!listing_.error.empty()) ImGui::TextWrapped("cannot read it: %s", listing_.error.c_str());
  const bool log_now = logged_ != listing_.dir;
  if (log_now) log.write("browse dir %s", listing_.dir.c_str());
  const auto log_at = [&](const std::string& name, const char* what) {
    if (!log_now) return;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    log.write("browse entry %s at %d %d %s", name.c_str(), static_cast<int>(0.5f * (a.x + b.x)),
              static_cast<int>(0.5f * (a.y + b.y)), what);
  };
  if (!listing_.parent.empty()) {
    if (ImGui::Selectable("[up] ..")) go = listing_.parent;
    log_at("..", "up");
  }
  for (const FolderEntry& f : listing_.folders) {
    const std::string label = (f.run ? "[run] " : "") + f.name + (f.run ? "" : "/");
    const bool chosen = f.run && f.path == path;
    if (ImGui::Selectable(label.c_str(), chosen)) {
      if (f.run) {
        std::snprintf(path, path_size, "%s", f.path.c_str());
        picked = true;
      } else {
        go = f.path;
      }
    }
    log_at(f.name, f.run ? "run" : "folder");
  }
  if (listing_.folders.empty() && listing_.error.empty()) ImGui::TextDisabled("(no folders)");
  if (log_now) logged_ = listing_.dir;
  if (!go.empty()) listing_ = list_folder(go);
  return picked;
}

}  // namespace femxdem::explorer
