#include "femxdem/scene/fem_config.hpp"

#include <cmath>
#include <limits>
#include <sstream>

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
  c.width = r.number("width", c.width, 0, 1e6, true);
  c.height = r.number("height", c.height, 0, 1e6, true);
  c.nx = r.integer("nx", c.nx, 1, 1000);
  c.ny = r.integer("ny", c.ny, 1, 1000);
  c.sigma3 = r.number("sigma3", c.sigma3, kSigma3Min, kSigma3Max);
  c.axial_strain_target = r.number("axial_strain_target", c.axial_strain_target, 0, 0.5, true);
  c.load_step = r.number("load_step", c.load_step, 0, 0.5, true);
  c.top_platen =
      parse_top_platen(r.choice("top_platen", top_platen_name(c.top_platen), {"smooth", "rough"}));
  c.weak_element = r.integer("weak_element", c.weak_element, 0, 1000000);
  c.output_every = r.integer("output_every", c.output_every, 1, 1000000);
  c.second_gradient =
      r.choice("regularisation", "none", {"none", "second_gradient"}) == "second_gradient";
  {
    SceneReader g = r.object("second_gradient");
    c.second_gradient_modulus =
        g.number("modulus", c.second_gradient_modulus, 0, 1e12, true);  // D [N], (0, 1e12]
    g.finish();
  }
  if (r.has("second_gradient") && !c.second_gradient)
    r.fail("second_gradient", "is read only with regularisation \"second_gradient\"");

  SceneReader n = r.object("newton");
  c.newton.tol_force = n.number("tol_force", c.newton.tol_force, 0, 1, true);
  c.newton.tol_disp = n.number("tol_disp", c.newton.tol_disp, 0, 1, true);
  c.newton.max_iterations = n.integer("max_iterations", c.newton.max_iterations, 1, 1000);
  c.newton.max_cuts = n.integer("max_cuts", c.newton.max_cuts, 0, 30);
  c.newton.accept_unconverged = n.boolean("accept_unconverged", c.newton.accept_unconverged);
  c.newton.max_correction_ratio =
      n.number("max_correction_ratio", c.newton.max_correction_ratio, 0, 1e6);
  c.newton.divergence_factor = n.number("divergence_factor", c.newton.divergence_factor, 0, 1e12);
  c.newton.accept_within = n.number("accept_within", c.newton.accept_within, 0, 1e6);
  c.newton.accept_limit = n.number("accept_limit", c.newton.accept_limit, 0, 1e6);
  c.newton.final_restarts = n.integer("final_restarts", c.newton.final_restarts, 0, 10);
  c.newton.restart_check = n.boolean("restart_check", c.newton.restart_check);
  c.newton.refresh_on_stall = n.integer("refresh_on_stall", c.newton.refresh_on_stall, 0, 100);
  c.newton.stall_test =
      n.choice("stall_test", stall_test_name(c.newton.stall_test), {"last", "best"}) == "best"
          ? StallTest::Best
          : StallTest::Last;
  c.newton.disp_test = n.choice("disp_test", disp_test_name(c.newton.disp_test),
                                {"correction", "estimated_error"}) == "estimated_error"
                           ? DispTest::EstimatedError
                           : DispTest::Correction;
  c.newton.predictor = n.choice("predictor", predictor_name(c.newton.predictor),
                                {"tangent", "previous_step"}) == "previous_step"
                           ? Predictor::PreviousStep
                           : Predictor::Tangent;
  n.finish();

  SceneReader t = r.object("tangent");
  c.tangent.strategy = parse_strategy(t.choice("operator", strategy_name(c.tangent.strategy),
                                               {"cto_aeo", "cto", "aeo", "elastic", "analytic"}));
  c.tangent.epsilon = t.number("epsilon", c.tangent.epsilon, 0, 0.01, true);
  c.tangent.peak_drop = t.number("peak_drop", c.tangent.peak_drop, 0, 0.999);
  c.tangent.aeo_on_cto_failure = t.boolean("aeo_on_cto_failure", c.tangent.aeo_on_cto_failure);
  c.tangent.elastic_on_aeo_failure =
      t.boolean("elastic_on_aeo_failure", c.tangent.elastic_on_aeo_failure);
  c.tangent.reuse_base = t.boolean("reuse_base", c.tangent.reuse_base);
  c.tangent.freeze = t.choice("freeze", freeze_rule_name(c.tangent.freeze),
                              {"first_drop", "confirmed"}) == "confirmed"
                         ? FreezeRule::Confirmed
                         : FreezeRule::FirstDrop;
  c.tangent.confirm_drop = t.number("confirm_drop", c.tangent.confirm_drop, 0, 0.5);
  c.tangent.confirm_steps = t.integer("confirm_steps", c.tangent.confirm_steps, 1, 1000);
  t.finish();
  r.finish();
  // The step count is an int: a tiny load_step inside (0, 0.5] would
  // overflow it and run no step. Refused here with the key and its range.
  if (const double steps = std::ceil(c.axial_strain_target / c.load_step - 1e-9);
      !(steps <= kMaxLoadSteps)) {
    std::ostringstream msg;
    msg << "= " << c.load_step << " gives " << steps
        << " load steps to axial_strain_target = " << c.axial_strain_target << ", more than "
        << kMaxLoadSteps << "; allowed range [" << c.axial_strain_target / kMaxLoadSteps << ", "
        << c.axial_strain_target << "]";
    r.fail("load_step", msg.str());
  }
  validate(c);  // the cross-field rules (load_step ≤ target, weak_element ≤ nx·ny)
  return c;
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
