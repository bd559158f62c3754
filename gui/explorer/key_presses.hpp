#pragma once
// The keys the timeline acts on (←/→, Home, End), counted from the window
// system's key press events, not from ImGui's key state. ImGui 1.86 samples
// which keys are down once a frame and repeats a key held longer than
// 0.275 s of frame time: when frames are slow (the engine and the GUI share
// the cores), one press spanning slow frames moved the timeline two steps
// or more, and a press and release within one frame moved it none. Here
// one press is one step, whatever the frame time and however long the key
// is held (the system's auto-repeat events are not counted either: a
// lecture steps through a run one press at a time; the slider moves fast).
// The shells (gui/explorer/main.cpp, gui/web/main_web.cpp) feed it from
// their GLFW key callback; codes are GLFW's (ASCII for letters), which
// ImGui's GLFW back end also uses as key indices.
#include <array>

namespace femxdem::explorer {

class KeyPresses {
 public:
  // A key event as GLFW gives it: `action` 1 a press (GLFW_PRESS) counts;
  // a release (0) and the system's auto-repeat (2, GLFW_REPEAT) do not.
  void on_key(int key, int action);
  // Presses of `key` since the last take() of it.
  int take(int key);

 private:
  std::array<int, 512> count_{};  // GLFW key codes are below 349
};

// The one the shells feed and the panels read (both on the GUI thread).
KeyPresses& key_presses();

}  // namespace femxdem::explorer
