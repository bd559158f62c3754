#pragma once
// The explorer's text size (--ui-scale, the UI-scale buttons): the widgets
// in a proportional font, DejaVu Sans from Debian's fonts-dejavu-core
// (scripts/setup.sh installs it; the browser build embeds the file at the
// same path), at 15 px × scale, and every size of the style scaled with it.
// The views' own text (plot titles and ticks, the colour bar, drawn by the
// renderer with the current ImGui font) is ImGui's default font at
// 13 px × scale: at scale 1 a view is the pixels `femxdem run --frames`
// draws headless (tests/render/gui_pixels.sh compares them).
#include <string>

struct ImFont;

namespace femxdem::explorer {

constexpr float kUiScaleMin = 0.5f, kUiScaleMax = 4.0f;
constexpr const char* kUiFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Rebuilds the current ImGui context's fonts and style for `scale` (within
// [kUiScaleMin, kUiScaleMax], clamped). Between two frames only; the GL back
// end's font texture then needs render::imgui_gl3_fonts_changed() (none yet
// before the first frame). Returns "" or, when `font_file` cannot be read,
// a note saying that ImGui's default font is used instead.
std::string set_ui_scale(float scale, const std::string& font_file = kUiFontFile);
// The scale set last (1 before any call).
float ui_scale();
// The views' font (null before set_ui_scale: the context's default).
ImFont* view_font();

}  // namespace femxdem::explorer
