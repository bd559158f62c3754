#pragma once
// `femxdem report`'s figures and numbers come from the engine's report module
// (femxdem/report/figures.hpp); cmd_report.cpp draws them with the shared
// renderer and writes report.md. The names it uses, in its namespace.
#include "femxdem/report/figures.hpp"

namespace femxdem::cli {

using report::build_figures;
using report::compute_numbers;
using report::Figure;
using report::format_number;
using report::kSmoothedPeakHalfWidth;
using report::Panel;
using report::report_palette;
using report::RunNumbers;

}  // namespace femxdem::cli
