#include "export_names.hpp"

#include <cstdio>
#include <filesystem>
#include <initializer_list>

namespace femxdem::explorer {

namespace {

namespace fs = std::filesystem;

// The first of base + ext, base-2 + ext, ... for which none of `taken`'s
// suffixes names a file in `folder`.
std::string unused(const std::string& folder, const std::string& base, const std::string& ext,
                   std::initializer_list<const char*> taken) {
  const fs::path dir = folder.empty() ? "." : folder;
  std::error_code ec;
  const auto used = [&](const std::string& stem) {
    for (const char* t : taken)
      if (fs::exists(dir / (stem + t), ec)) return true;
    return false;
  };
  std::string stem = base;
  for (int k = 2; used(stem); ++k) stem = base + "-" + std::to_string(k);
  const std::string name = stem + ext;
  return folder.empty() ? name : (dir / name).string();
}

}  // namespace

std::string unused_shot_name(const std::string& folder, long long step) {
  char base[64];
  std::snprintf(base, sizeof base, "explorer-step%05lld", step);
  return unused(folder, base, "", {".png", "-macro.png"});
}

std::string unused_csv_name(const std::string& folder, long long step) {
  char base[64];
  std::snprintf(base, sizeof base, "explorer-step%05lld-plots", step);
  return unused(folder, base, ".csv", {".csv"});
}

std::string unused_panel_png(const std::string& folder, long long step, const std::string& panel,
                             int w, int h) {
  char base[96];
  std::snprintf(base, sizeof base, "explorer-step%05lld-%s-%dx%d", step, panel.c_str(), w, h);
  return unused(folder, base, ".png", {".png"});
}

std::string unused_frames_dir(const std::string& folder, const std::string& panel, int first,
                              int last) {
  char base[96];
  std::snprintf(base, sizeof base, "explorer-frames-%s-step%05d-%05d", panel.c_str(), first, last);
  return unused(folder, base, "", {""});
}

std::string frame_file_name(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame-%05d.png", k);
  return name;
}

}  // namespace femxdem::explorer
