// Reading "macro.output" (scene/macro_output_settings.hpp).
#include "femxdem/scene/macro_output_settings.hpp"

#include <algorithm>
#include <cstdio>

#include "femxdem/scene/reader.hpp"

namespace femxdem {

namespace {

// A JSON list of "ELEMENT:GP" strings (element 1 … elements, gp 1 … 4) →
// sorted, unique global indices 4·(E−1) + (G−1); `shapes` (what the key
// accepts) goes into the message of a bad entry.
std::vector<int> gauss_point_list(const SceneReader& r, const std::string& key,
                                  const nlohmann::json& list, int elements,
                                  const std::string& shapes) {
  std::vector<int> points;
  for (const auto& e : list) {
    if (!e.is_string()) r.fail(key, shapes);
    const std::string t = e.get<std::string>();
    int el = 0, gp = 0;
    char tail = 0;
    if (std::sscanf(t.c_str(), "%d:%d%c", &el, &gp, &tail) != 2 || el < 1 || el > elements ||
        gp < 1 || gp > 4)
      r.fail(key, "entry \"" + t + "\" out of range: " + shapes);
    points.push_back(4 * (el - 1) + (gp - 1));
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

}  // namespace

MacroOutputSettings read_macro_output(SceneReader& r, int elements) {
  MacroOutputSettings s;
  FEMXDEM_READ_SETTINGS(r, s, FEMXDEM_MACRO_OUTPUT_SETTINGS);
  SceneReader v = r.object("ve_snapshots");
  FEMXDEM_READ_SETTINGS(v, s, FEMXDEM_VE_SNAPSHOT_SETTINGS);
  s.eps11 = v.number_list("eps11", {}, 0, 0.5);
  std::sort(s.eps11.begin(), s.eps11.end());
  s.eps11.erase(std::unique(s.eps11.begin(), s.eps11.end()), s.eps11.end());
  const nlohmann::json g = v.raw("gauss");
  const std::string shapes =
      "must be \"band\", \"all\", \"none\" or a list of \"ELEMENT:GP\" strings (element 1 … " +
      std::to_string(elements) + ", gp 1 … 4, as in gauss.csv)";
  if (g.is_string()) {
    const std::string t = g.get<std::string>();
    if (t == "band")
      s.points = MacroOutputSettings::Points::Band;
    else if (t == "all")
      s.points = MacroOutputSettings::Points::All;
    else if (t == "none")
      s.points = MacroOutputSettings::Points::None;
    else
      v.fail("gauss", shapes + ", got \"" + t + "\"");
  } else if (g.is_array()) {
    s.points = MacroOutputSettings::Points::List;
    s.gauss = gauss_point_list(v, "gauss", g, elements, shapes);
  } else if (!g.is_null()) {
    v.fail("gauss", shapes);
  }
  if (s.points != MacroOutputSettings::Points::None && s.eps11.empty())
    v.fail("eps11", "is needed with gauss: the strains (fractions in [0, 0.5]) of the snapshots");
  v.finish();

  // The rows of gauss.csv: every point (default) or a non-empty list.
  const nlohmann::json rows = r.raw("gauss_points");
  const std::string rows_shapes =
      "must be \"all\" or a non-empty list of \"ELEMENT:GP\" strings (element 1 … " +
      std::to_string(elements) + ", gp 1 … 4, as in gauss.csv)";
  if (rows.is_array() && !rows.empty())
    s.gauss_csv = gauss_point_list(r, "gauss_points", rows, elements, rows_shapes);
  else if (!rows.is_null() && !(rows.is_string() && rows.get<std::string>() == "all"))
    r.fail("gauss_points", rows_shapes + ", got " + rows.dump());
  // The keyframes' path hashes are checked against ve_paths.bin: no
  // keyframe is usable without it.
  if (s.keyframes_every > 0 && !s.ve_paths)
    r.fail("keyframes_every",
           "needs ve_paths: true (a keyframe is used only where ve_paths.bin holds the paths "
           "that led to it), got " +
               std::to_string(s.keyframes_every) + " with ve_paths: false");
  return s;
}

}  // namespace femxdem
