#pragma once
// Frame data of the analysis figures (docs/analysis.md), shared by
// `femxdem report` and the explorer: polar contact-normal histograms,
// envelopes, principal-stress crosses and the shear-band outline.
#include <array>
#include <string>
#include <vector>

#include "femxdem/analysis/series.hpp"
#include "femxdem/frame/plot.hpp"
#include "femxdem/frame/types.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem::frame {

// A rose of a 36-bin histogram: bin k drawn as the arc at radius value[k]
// over [10k°, 10k + 10°], joined into one closed polygon (a step outline).
PlotSeries rose_series(const std::array<double, 36>& bins, std::string label, Rgba color);
// Polar plot of roses (equal aspect, grey rings at nice radii, the data in
// the plot's x/y units of "contacts per bin").
PlotFrame polar_plot(std::string title, std::vector<PlotSeries> roses);

// Mean with dashed min/max envelopes (three series of one colour).
std::vector<PlotSeries> envelope_series(const std::vector<double>& x, const analysis::Envelope& e,
                                        const std::string& label, Rgba color,
                                        bool with_envelope = true);

// Crosses of the principal stresses at points: a segment along the major
// compression (red) and one along the minor (blue) through each point, the
// longest major `max_length` long [m]; lengths ∝ |principal stress|.
std::vector<LineStrip> stress_crosses(const std::vector<Vec2>& at, const std::vector<Mat2>& sigma,
                                      double max_length);

// The outline of a set of elements (analysis::outline_sides) as world polylines.
std::vector<LineStrip> band_outline(const std::vector<Vec2>& nodes,
                                    const std::vector<std::array<std::int32_t, 8>>& elements,
                                    const std::vector<int>& band, Rgba color, float width_px = 3);

}  // namespace femxdem::frame
