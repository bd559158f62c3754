#pragma once
// Scene JSON for the macro problem and the closed-form materials, read with
// SceneReader (femxdem/scene/reader.hpp). Keys are plain names; every key is
// optional (defaults of biaxial.hpp, newton.hpp, tangent.hpp,
// linear_elastic.hpp, neo_hookean.hpp), ranges as documented there, and
// unknown keys are rejected, so a typo is reported rather than ignored.
//
//   { "width": 1, "height": 2, "nx": 5, "ny": 10, "sigma3": 1e5,
//     "axial_strain_target": 0.06, "load_step": 1e-4,
//     "top_platen": "smooth" | "rough", "weak_element": 0, "output_every": 10,
//     "newton": { "tol_force": 1e-3, "tol_disp": 1e-3, "max_iterations": 20,
//                 "max_cuts": 4, "accept_unconverged": false },
//     "tangent": { "operator": "cto_aeo" | "cto" | "aeo" | "elastic" | "analytic",
//                  "epsilon": 1e-6, "peak_drop": 0 } }
//
//   material: { "type": "linear_elastic", "E": …, "nu": …, "initial_pressure": 0, "weak_factor": 1
//   }
//             { "type": "neo_hookean", "E": …, "nu": …, "weak_factor": 1 }
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/linear_elastic.hpp"
#include "femxdem/fem/neo_hookean.hpp"

namespace femxdem::fem {

// The range of the top-level `sigma3` [Pa] of every scene kind. The floor is
// not physics but arithmetic: forces, stresses and their products scale with
// σ3, and below about 1e-150 Pa the squares in q and the Newton norms
// underflow to 0 (q/σ3 = 0 on every row, force_ratio 0, a test that means
// nothing); 1e-3 Pa keeps every product far from the underflow, 8 orders of
// magnitude below the shipped scenes' 1e5 Pa (docs/scenes.md).
inline constexpr double kSigma3Min = 1e-3;
inline constexpr double kSigma3Max = 1e12;

// Both throw InputError naming the key and its allowed range; `where`
// prefixes messages (a file name), `path` is the key prefix (e.g. "fem").
BiaxialConfig biaxial_config_from_json(const nlohmann::json& j, const std::string& where = "scene",
                                       const std::string& path = "");
// The rows of the tables biaxial_config_from_json reads (macro.*,
// macro.newton.*, macro.tangent.*), keys as a macro scene spells them.
std::vector<SettingInfo> biaxial_settings_table();

std::unique_ptr<Material> closed_form_material_from_json(const nlohmann::json& j,
                                                         const std::string& where = "scene",
                                                         const std::string& path = "material");

}  // namespace femxdem::fem
