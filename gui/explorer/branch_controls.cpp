#include "branch_controls.hpp"

#include <imgui.h>

#include <array>
#include <cstdio>
#include <cstdlib>

#include "flow_row.hpp"

namespace femxdem::explorer {

namespace {

// A combo's entries: the names of the settings table's choice list
// (fem/newton.hpp), in its order, so that the scene value is the entry.
template <class E>
const std::vector<const char*>& choice_labels() {
  static const std::vector<const char*> labels = [] {
    std::vector<const char*> l;
    for (const SettingChoice<E>& c : setting_choices(E{})) l.push_back(c.name);
    return l;
  }();
  return labels;
}

template <class E>
int choice_index(E v) {
  const auto choices = setting_choices(v);
  for (std::size_t i = 0; i < choices.size(); ++i)
    if (choices[i].value == v) return static_cast<int>(i);
  return 0;
}

bool same(const fem::NewtonSettings& a, const fem::NewtonSettings& b) {
  return a.tol_force == b.tol_force && a.tol_disp == b.tol_disp &&
         a.max_iterations == b.max_iterations && a.max_cuts == b.max_cuts &&
         a.predictor == b.predictor && a.disp_test == b.disp_test;
}

// A float field's value as the scene key takes it: the shortest decimal that
// reads back as the float shown, so that an untouched field is no change.
std::string decimal(float v) {
  char s[32];
  for (int digits = 1; digits <= 9; ++digits) {  // 9 digits always read back
    std::snprintf(s, sizeof s, "%.*g", digits, static_cast<double>(v));
    if (std::strtof(s, nullptr) == v) break;
  }
  return s;
}

}  // namespace

void BranchControls::take(const fem::NewtonSettings& s) {
  base_ = s;
  tol_force_ = static_cast<float>(s.tol_force);
  tol_disp_ = static_cast<float>(s.tol_disp);
  max_iterations_ = s.max_iterations;
  max_cuts_ = s.max_cuts;
  predictor_ = choice_index(s.predictor);
  disp_test_ = choice_index(s.disp_test);
  seen_ = true;
}

std::vector<std::string> BranchControls::changes(const fem::NewtonSettings& base) const {
  std::vector<std::string> out;
  // A field left as shown is no change (the float shown need not be the double).
  if (tol_force_ != static_cast<float>(base.tol_force))
    out.push_back("macro.newton.tol_force=" + decimal(tol_force_));
  if (tol_disp_ != static_cast<float>(base.tol_disp))
    out.push_back("macro.newton.tol_disp=" + decimal(tol_disp_));
  if (max_iterations_ != base.max_iterations)
    out.push_back("macro.newton.max_iterations=" + std::to_string(max_iterations_));
  if (max_cuts_ != base.max_cuts)
    out.push_back("macro.newton.max_cuts=" + std::to_string(max_cuts_));
  if (predictor_ != choice_index(base.predictor))
    out.push_back(std::string("macro.newton.predictor=") +
                  choice_labels<fem::Predictor>()[static_cast<std::size_t>(predictor_)]);
  if (disp_test_ != choice_index(base.disp_test))
    out.push_back(std::string("macro.newton.disp_test=") +
                  choice_labels<fem::DispTest>()[static_cast<std::size_t>(disp_test_)]);
  return out;
}

void BranchControls::draw(SimControl& sim, const SimSnapshot& live, int shown_step, EventLog& log) {
  if (live.history.empty()) return;  // nothing computed yet
  const bool b_key = !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed('B', false);
  if (!live.live) {
    // A folder's run is read, not computed: no controls (the Controls panel
    // says why); the key B says it again, in the log and on the panel.
    if (b_key) {
      log.write("branch refused at step %d: an opened run folder cannot continue", shown_step);
      refused_step_ = shown_step;
    }
    if (refused_step_ >= 0)
      ImGui::TextWrapped(
          "B: cannot continue from step %d: this run folder is read, not computed "
          "here; run its scene live (--scene) to continue from a step.",
          refused_step_);
    return;
  }
  refused_step_ = -1;
  // Follow the live run's settings until the user edits a field.
  if (!seen_ || (!same(live.newton, base_) && changes(base_).empty())) take(live.newton);
  bool go = false;
  // Where the header and the first field are (when they move: the lines
  // above them change), for scripted screenshots and tests.
  const auto where = [&](const char* what, std::array<int, 2>& logged) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const std::array<int, 2> at{static_cast<int>(0.5f * (a.x + b.x)),
                                static_cast<int>(0.5f * (a.y + b.y))};
    if (at != logged) log.write("%s at %d %d", what, at[0], at[1]);
    logged = at;
  };
  // The header's text begins after its arrow (a font size and three paddings).
  const bool open = ImGui::CollapsingHeader(
      flow::fitted_label("Continue from this step",
                         ImGui::GetFontSize() + 4 * ImGui::GetStyle().FramePadding.x)
          .c_str());
  where("branch header", header_at_);
  if (open) {
    // 110 px in ImGui's 13-px font, a combo wide enough for its longest
    // choice; the labels above the fields where the panel is too narrow for
    // them beside (flow_row.hpp).
    const float field_w = 110 * ImGui::GetFontSize() / 13;
    const auto& predictors = choice_labels<fem::Predictor>();
    const auto& tests = choice_labels<fem::DispTest>();
    const int n_predictors = static_cast<int>(predictors.size());
    const int n_tests = static_cast<int>(tests.size());
    const float predictor_w = flow::combo_width(field_w, predictors.data(), n_predictors);
    const float test_w = flow::combo_width(field_w, tests.data(), n_tests);
    const bool beside = flow::labels_beside(
        {flow::labelled_width(field_w, "tol force"), flow::labelled_width(field_w, "tol disp"),
         flow::labelled_width(field_w, "iterations"), flow::labelled_width(field_w, "cuts"),
         flow::labelled_width(predictor_w, "predictor"),
         flow::labelled_width(test_w, "disp test")});
    using flow::field_label;
    ImGui::InputFloat(field_label("tol force", field_w, beside).c_str(), &tol_force_, 0, 0, "%.4g");
    where("branch tol force", field_at_);
    ImGui::InputFloat(field_label("tol disp", field_w, beside).c_str(), &tol_disp_, 0, 0, "%.4g");
    ImGui::InputInt(field_label("iterations", field_w, beside).c_str(), &max_iterations_);
    ImGui::InputInt(field_label("cuts", field_w, beside).c_str(), &max_cuts_);
    ImGui::Combo(field_label("predictor", predictor_w, beside).c_str(), &predictor_,
                 predictors.data(), n_predictors);
    ImGui::Combo(field_label("disp test", test_w, beside).c_str(), &disp_test_, tests.data(),
                 n_tests);
    char label[64];
    std::snprintf(label, sizeof label, "Continue from load step %d", shown_step);
    go = ImGui::Button(flow::fitted_label(label, 2 * ImGui::GetStyle().FramePadding.x).c_str());
    flow::same_line_if_fits(flow::button_width("Undo edits"));
    if (ImGui::Button("Undo edits")) take(live.newton);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("(the run goes on from there; key B)");
    ImGui::PopStyleColor();
  }
  // ImGui 1.86 indexes keys by the back end's codes: GLFW's (desktop and
  // browser alike) are ASCII for letters.
  if (b_key) go = true;
  if (!go) return;
  Request r{Request::Kind::Branch};
  r.step = shown_step;
  r.set = changes(live.newton);
  std::string text;
  for (const std::string& s : r.set) text += " " + s;
  log.write("branch from step %d%s", shown_step,
            text.empty() ? " (settings unchanged)" : text.c_str());
  sim.post(r);
}

}  // namespace femxdem::explorer
