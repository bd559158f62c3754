#include "femxdem/dem/model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "femxdem/error.hpp"
#include "femxdem/settings_table.hpp"

namespace femxdem::dem {
double mean_diameter(const DiscArrays& discs) {
  if (discs.size() == 0) return 0;
  double sum = 0;
  for (double r : discs.r) sum += r;
  return 2.0 * sum / static_cast<double>(discs.size());
}

void assign_disc_masses(DiscArrays& discs, double density) {
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const double r = discs.r[i];
    const double m = density * std::numbers::pi * r * r;
    discs.inv_mass[i] = 1.0 / m;
    discs.inv_inertia[i] = 2.0 / (m * r * r);
  }
}

VeModel make_ve_model(const DemSettings& s, const DiscArrays& discs) {
  require_setting_range("sigma3", s.sigma3, 0, 1e12, true);
  // The ranges of the settings tables (model.hpp), for settings made in code.
  FEMXDEM_CHECK_SETTINGS("contact", s, FEMXDEM_CONTACT_SETTINGS);
  FEMXDEM_CHECK_SETTINGS("dem", s, FEMXDEM_DEM_SETTINGS);
  if (discs.size() == 0)
    throw InputError("ve.discs: the packing has no disc; allowed range [2, 100000]");
  for (std::size_t i = 0; i < discs.size(); ++i) {
    if (!(discs.r[i] > 0) || !std::isfinite(discs.r[i])) {
      std::ostringstream msg;
      msg << "disc " << i << ": radius " << discs.r[i] << " is out of range (0, inf)";
      throw InputError(msg.str());
    }
  }

  VeModel m;
  m.sigma3 = s.sigma3;
  m.mean_diameter = mean_diameter(discs);
  m.r_min = *std::min_element(discs.r.begin(), discs.r.end());
  m.r_max = *std::max_element(discs.r.begin(), discs.r.end());
  m.density = s.density;
  m.damping = s.local_damping;
  m.skin = s.skin_factor * m.mean_diameter;
  m.max_overlap_ratio = s.max_overlap_ratio;

  const double l = s.rolling_length_factor * m.mean_diameter;
  ContactParams& c = m.contact;
  c.kn = s.stiffness_level * s.sigma3;
  c.kt = s.kt_over_kn * c.kn;
  c.kr = s.rolling ? c.kn * l * l : 0.0;
  c.mu = s.friction;
  c.mu_r = s.rolling ? s.friction * l : 0.0;
  c.lambda = s.lambda;
  c.alpha = s.alpha;
  c.strength_scale = m.mean_diameter * s.sigma3;
  c.rolling = s.rolling && l > 0;
  c.bonds = s.bonds;

  // Stability of the explicit scheme, from the stiffest two-disc oscillator of
  // the lightest discs: normal (ω² = 2kn/m), tangential with the rotations
  // it drives (ω² = 6kt/m, since 1/m + r²/I = 3/m per disc) and rolling
  // (ω² = 2kr/I). dt_crit = 2/ω_max.
  const double m_min = s.density * std::numbers::pi * m.r_min * m.r_min;
  const double i_min = 0.5 * m_min * m.r_min * m.r_min;
  const double w2 = std::max({2.0 * c.kn / m_min, 6.0 * c.kt / m_min, 2.0 * c.kr / i_min});
  m.dt_critical = 2.0 / std::sqrt(w2);
  m.dt = s.time_step_factor * std::sqrt(m_min / c.kn);
  // Values at the far ends of their ranges (sigma3 = 5e-324, a density of
  // 1e-300) can make the time scale sqrt(m/kn) 0 or infinite: that is their
  // fault, not time_step_factor's.
  const double scale = std::sqrt(m_min / c.kn);
  if (!(std::isfinite(scale) && scale > 0 && std::isfinite(m.dt_critical) && m.dt_critical > 0)) {
    std::ostringstream msg;
    msg << "sigma3 = " << s.sigma3 << " Pa, contact.stiffness_level = " << s.stiffness_level
        << " and dem.density = " << s.density << " kg/m^3 give a contact stiffness kn = " << c.kn
        << " N/m and a lightest disc of " << m_min
        << " kg: the DEM time scale sqrt(m/kn) = " << scale
        << " s is not a finite positive number; use physical values (sigma3 and "
        << "dem.density far from 0)";
    throw InputError(msg.str());
  }
  if (m.dt > m.dt_critical) {
    // The largest factor, dt_critical / sqrt(m_min/kn), depends on the
    // stiffness ratios only: computed from them, it stays finite.
    const double kr_over_kn = s.rolling ? l * l : 0.0;
    const double factor_max =
        2.0 /
        std::sqrt(std::max({2.0, 6.0 * s.kt_over_kn, 4.0 * kr_over_kn / (m.r_min * m.r_min)}));
    std::ostringstream msg;
    msg << "dem.time_step_factor = " << s.time_step_factor << " gives dt = " << m.dt
        << " s, above the critical time step " << m.dt_critical << " s; allowed range (0, "
        << factor_max << "]";
    throw InputError(msg.str());
  }
  return m;
}

}  // namespace femxdem::dem
