#pragma once
// The explorer's plot labels made to fit their cell before the renderer cuts
// them with ".." (at 1280x800 three plots a row leave ~200 px each): a
// title's " at element E, gp G" becomes " E:G" (the Controls panel names the
// selected point in full), "Newton iterations, step K" becomes "Newton, step
// K", an axis label loses its parenthesis ("stress / s3 (tension +)" →
// "stress / s3"). Only the GUI's copies change: the headless
// frames keep their labels. Measured in the current ImGui font: call it with
// the views' font pushed (ui_font.hpp), as the renderer draws them.
#include "femxdem/frame/plot.hpp"

namespace femxdem::explorer {

// Shortens what does not fit a width × height plot; true if the title, both
// axis labels and every legend entry fit then, uncut.
bool fit_plot_labels(frame::PlotFrame& p, int width, int height);

}  // namespace femxdem::explorer
