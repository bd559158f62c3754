#pragma once
// Instruments of the explorer that read a run's recorded steps: the history
// of one macro field at chosen Gauss points (the selected one and the
// compared one: β, the broken fraction, the void ratio, the strain
// increment, the stresses, the localisation indicator — whatever field the
// mesh shows), and the data of shown plots as CSV. No GL: the explorer and
// the unit tests use them alike.
#include <cstdint>
#include <string>
#include <vector>

#include "femxdem/frame/plot.hpp"
#include "femxdem/frame/run_view.hpp"

namespace femxdem::frame {

// The Gauss-point field `field` (RunSnapshot::fields index) against ε11 [%]
// at `gp`, and dashed at `other` (≥ 0 and ≠ gp), one value per recorded
// step, the step shown marked. Steps where the field is missing (a run
// written with output_every > 1 between outputs, an indicator not yet
// computed) are NaN: gaps. Empty series if `field` is a node field (the
// out-of-balance force: no value at a Gauss point) or out of range, or gp is.
PlotFrame run_field_history_plot(const RunSnapshot& s, int field, std::int32_t gp,
                                 std::int32_t other = -1);

// The data of `plots` as CSV: a header "plot,series,index,x,y" and one row
// per point of every series (x and y as plotted, %.17g so a reader gets the
// doubles back; NaN as "nan"). Labels are quoted when they hold a comma or
// a quote.
std::string plots_csv(const std::vector<PlotFrame>& plots);

}  // namespace femxdem::frame
