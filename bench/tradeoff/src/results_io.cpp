// A study point's result on disk, so that `femxdem-tradeoff --resume` can
// continue a study that was stopped (an hour-long run must survive a kill,
// like a macro run's checkpoint): the metrics with the fingerprint of what
// produced them.
#include <cmath>

#include "femxdem/error.hpp"
#include "femxdem/tradeoff.hpp"

namespace femxdem::tradeoff {
namespace {

constexpr int kFormat = 1;

// JSON has no NaN: absent metrics are written as null.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}
double number_of(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) throw InputError(where + ": `" + key + "` is missing");
  const auto& v = j.at(key);
  if (v.is_null()) return Metrics::nan;
  if (!v.is_number()) throw InputError(where + ": `" + key + "` is not a number");
  return v.get<double>();
}

}  // namespace

std::string point_fingerprint(const Study& study, const Point& p) {
  // The point's scene and the reference's (whose DEM and driver prepare the
  // packing): everything the point's simulation reads.
  nlohmann::json f;
  f["level"] = p.level == Level::ve ? "ve" : "macro";
  f["scene"] = point_scene(study, p).json;
  f["reference"] = point_scene(study, Point{p.level, "", "", "", {}, "", true}).json;
  return f.dump();
}

nlohmann::json point_result_json(const Study& study, const Point& p, const Metrics& m) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["fingerprint"] = point_fingerprint(study, p);
  j["knob"] = p.knob;
  j["value"] = p.value;
  j["measured_at"] = m.measured_at;
  j["wall_s"] = number(m.wall_s);
  j["prep_s"] = number(m.prep_s);
  j["peak_q"] = number(m.peak_q);
  j["eps_peak"] = number(m.eps_peak);
  j["plateau_q"] = number(m.plateau_q);
  j["eps_v_end"] = number(m.eps_v_end);
  j["band_angle_deg"] = number(m.band_angle_deg);
  j["newton_iterations"] = m.newton_iterations;
  j["flagged_steps"] = m.flagged_steps;
  j["cut_steps"] = m.cut_steps;
  j["capped"] = m.capped;
  j["dem_steps"] = m.dem_steps;
  j["failed"] = m.failed;
  j["failure"] = m.failure;
  return j;
}

std::optional<Metrics> point_result_from_json(const Study& study, const Point& p,
                                              const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("format") || j.at("format") != kFormat)
    throw InputError(where + ": not a study point result of format " + std::to_string(kFormat));
  if (!j.contains("fingerprint") || j.at("fingerprint") != point_fingerprint(study, p))
    return std::nullopt;  // another point, or the same knob on another scene: run it again
  Metrics m;
  m.wall_s = number_of(j, "wall_s", where);
  m.prep_s = number_of(j, "prep_s", where);
  m.peak_q = number_of(j, "peak_q", where);
  m.eps_peak = number_of(j, "eps_peak", where);
  m.plateau_q = number_of(j, "plateau_q", where);
  m.eps_v_end = number_of(j, "eps_v_end", where);
  m.band_angle_deg = number_of(j, "band_angle_deg", where);
  try {
    m.newton_iterations = j.at("newton_iterations").get<long long>();
    m.flagged_steps = j.at("flagged_steps").get<int>();
    m.cut_steps = j.at("cut_steps").get<int>();
    m.capped = j.at("capped").get<long long>();
    m.dem_steps = j.at("dem_steps").get<long long>();
    m.failed = j.at("failed").get<bool>();
    m.failure = j.at("failure").get<std::string>();
    m.measured_at = j.at("measured_at").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": " + e.what());
  }
  m.reused = true;
  return m;
}

}  // namespace femxdem::tradeoff
