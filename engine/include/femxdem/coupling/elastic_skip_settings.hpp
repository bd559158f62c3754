#pragma once
// The elastic skip of DemMaterial (docs/performance.md "Elastic skip"): a
// trial whose increment the VE's relaxed elastic response
// (coupling/ve_elastic.hpp) predicts to stay elastic at every contact and
// bond gets its stress from that response instead of a DEM run. The
// scene keys material.elastic_skip.*, one table (femxdem/settings_table.hpp):
//   X(type, name, default, lo, hi, lo_open, unit, doc)
// safety: the prediction is linear and the VE's relaxation is not exact, so
// the predicted force increments are enlarged before the comparison.
#define FEMXDEM_ELASTIC_SKIP_SETTINGS(X)                                                         \
  X(bool, enabled, false, 0, 0, false, "",                                                       \
    "dem_ve: the elastic skip. A trial whose increment the VE's relaxed elastic operator "       \
    "predicts to stay inside every contact's and bond's elastic range (no sliding, rolling "     \
    "limit, bond failure, opening or closing contact, with the increments times `safety`) "      \
    "gets σ_ref + C:ΔF instead of a DEM run; its committed VE stays the DEM's, the increment " \
    "waits for the point's next DEM call. One process only (not with ranks). Counted in "        \
    "macro.csv `ve_skipped` ([performance.md](performance.md#elastic-skip)); off in every "      \
    "shipped scene and preset")                                                                  \
  X(int, check_every, 10, 1, 1000000, false, "",                                                 \
    "dem_ve, with `elastic_skip.enabled`: a point answered elastically this many commits in "    \
    "a row gets a DEM call at its next trial, whatever the prediction says")                     \
  X(double, safety, 2.0, 1, 100, false, "",                                                      \
    "dem_ve, with `elastic_skip.enabled`: the predicted contact force increments are "           \
    "multiplied by this before they are compared with the thresholds of the contact law")        \
  X(double, tolerance, 0.0, 0, 1, false, "",                                                     \
    "dem_ve, with `elastic_skip.enabled`: contacts predicted to slide or reach the rolling "     \
    "limit, unbonded contacts predicted to open and listed gaps predicted to close are "         \
    "allowed while the stress error they cause, (1/A)·Σ (force error·&#124;ℓ&#124; + "      \
    "2·moment error), stays within this times σ3 (0: any such event goes to the DEM). A "      \
    "predicted bond failure always goes to the DEM")

namespace femxdem {

struct ElasticSkipSettings {
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_ELASTIC_SKIP_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
};

}  // namespace femxdem
