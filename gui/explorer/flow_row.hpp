#pragma once
// Rows of widgets laid out as a flow, like words in a paragraph: a widget
// goes beside the previous one while it fits the panel's content width, and
// at the start of the next line where it does not; a label too long for a
// line is wrapped at its spaces. ImGui itself clips what passes a window's
// right edge, so a row built for a wide panel is cut in a narrow one (the
// Controls panel at 1024x768 or with --ui-scale 2: "Open... Play Step Res").
// The widths are ImGui 1.86's own layout of each widget (imgui_widgets.cpp),
// known before the widget is drawn, in the current font; the desktop and the
// browser shells share them (public ImGui API only).
#include <initializer_list>
#include <string>

namespace femxdem::explorer::flow {

// The width ImGui gives the widget (its visible label: up to any "##").
float text_width(const char* text);
float button_width(const char* label);
float check_width(const char* label);  // a Checkbox or RadioButton with its label
// A field or a combo of width item_w with its label beside it.
float labelled_width(float item_w, const char* label);

// What one line of the window's content holds, px (a scroll bar taken off).
float line_width();

// Before a widget of width w that follows another one in its row: beside it
// (ImGui::SameLine) where it fits whole, else at the start of the next line.
// True when it went beside it.
bool same_line_if_fits(float w);

// A label for a widget that draws `before` px ahead of its text (a check
// box's square and its spacing): as it is where it fits on the line, else
// wrapped at its spaces into lines that do ("\n"; ImGui draws a multi-line
// label whole, and the widget's whole box stays its click area), the ID
// kept whether wrapped or not ("###" and the label as given).
std::string fitted_label(const char* label, float before);
std::string fitted_check_label(const char* label);  // for a Checkbox or RadioButton

// An item width of at most `want` for a field whose label goes beside it,
// so that the two fit one line (at least a few characters wide).
float fitted_item_width(float want, const char* label);

// A combo at least `want` wide and wide enough to show the longest of its
// n choices whole (ImGui clips the choice shown at the arrow).
float combo_width(float want, const char* const* choices, int n);

// A form's fields or combos: where every one of them fits a line with its
// label on its right (ImGui's way; labelled_width), true; else each label
// goes on a line of its own above its field, as a form on a narrow screen,
// the same for all of them so that they line up.
bool labels_beside(std::initializer_list<float> labelled_widths);
// Before a field or combo of width w (at most a line): its item width set,
// and, where its label is not beside it, the label drawn above it. The
// label to give the widget (hidden then), its ID the same either way.
std::string field_label(const char* label, float w, bool beside);

}  // namespace femxdem::explorer::flow
