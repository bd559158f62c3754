#include "femxdem/scene/fem_config.hpp"

#include <limits>

#include "femxdem/error.hpp"
#include "femxdem/scene/reader.hpp"

namespace femxdem::fem {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

BiaxialConfig biaxial_config_from_json(const nlohmann::json& j, const std::string& where,
                                       const std::string& path) {
  SceneReader r(j, where, path);
  BiaxialConfig c;
  FEMXDEM_READ_SETTINGS(r, c, FEMXDEM_BIAXIAL_SETTINGS);
  c.sigma3 = r.number("sigma3", c.sigma3, kSigma3Min, kSigma3Max);
  {
    // A list of [eps11_until, load_step] pairs; the order and ranges are
    // validate()'s (the rules a config made in code meets too).
    const nlohmann::json sched = r.raw("load_schedule");
    const char* shape =
        "must be a list of [eps11_until, load_step] pairs of numbers, eps11_until increasing "
        "(e.g. [[0.006, 2.5e-4], [0.012, 1e-3]])";
    if (!sched.is_null() && !sched.is_array()) r.fail("load_schedule", shape);
    for (const auto& e : sched) {
      if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number())
        r.fail("load_schedule", std::string(shape) + ", got the entry " + e.dump());
      c.load_schedule.push_back({e[0].get<double>(), e[1].get<double>()});
    }
  }
  {
    SceneReader g = r.object("second_gradient");
    FEMXDEM_READ_SETTINGS(g, c.second_gradient, FEMXDEM_SECOND_GRADIENT_SETTINGS);
    g.finish();
  }
  if (r.has("second_gradient") && c.regularisation != Regularisation::SecondGradient)
    r.fail("second_gradient", "is read only with regularisation \"second_gradient\"");
  SceneReader newton = r.object("newton");
  FEMXDEM_READ_SETTINGS(newton, c.newton, FEMXDEM_NEWTON_SETTINGS);
  newton.finish();
  SceneReader tangent = r.object("tangent");
  FEMXDEM_READ_SETTINGS(tangent, c.tangent, FEMXDEM_TANGENT_SETTINGS);
  tangent.finish();
  r.finish();
  // The rules between keys (load_step ≤ target and the step count,
  // weak_element ≤ nx·ny), with the scene named.
  try {
    validate(c);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  return c;
}

std::vector<SettingInfo> biaxial_settings_table() {
  return join_settings(
      {FEMXDEM_SETTING_INFOS("macro", FEMXDEM_BIAXIAL_SETTINGS),
       FEMXDEM_SETTING_INFOS("macro.newton", FEMXDEM_NEWTON_SETTINGS),
       FEMXDEM_SETTING_INFOS("macro.tangent", FEMXDEM_TANGENT_SETTINGS),
       FEMXDEM_SETTING_INFOS("macro.second_gradient", FEMXDEM_SECOND_GRADIENT_SETTINGS)});
}

std::unique_ptr<Material> closed_form_material_from_json(const nlohmann::json& j,
                                                         const std::string& where,
                                                         const std::string& path) {
  SceneReader r(j, where, path);
  const std::string type = r.choice("type", "linear_elastic", {"linear_elastic", "neo_hookean"});
  if (type == "linear_elastic") {
    LinearElasticParams p;
    p.E = r.number("E", p.E, 0, kInf, true);
    p.nu = r.number("nu", p.nu, -0.999, 0.499);
    p.initial_pressure = r.number("initial_pressure", p.initial_pressure, -kInf, kInf);
    p.weak_factor = r.number("weak_factor", p.weak_factor, 0, 1, true);
    r.finish();
    return std::make_unique<LinearElastic>(p);
  }
  NeoHookeanParams p;
  p.E = r.number("E", p.E, 0, kInf, true);
  p.nu = r.number("nu", p.nu, -0.999, 0.499);
  p.weak_factor = r.number("weak_factor", p.weak_factor, 0, 1, true);
  r.finish();
  return std::make_unique<NeoHookean>(p);
}

}  // namespace femxdem::fem
