#include "key_presses.hpp"

namespace femxdem::explorer {

void KeyPresses::on_key(int key, int action) {
  if (key < 0 || key >= static_cast<int>(count_.size())) return;
  if (action == 1) ++count_[static_cast<std::size_t>(key)];
}

int KeyPresses::take(int key) {
  if (key < 0 || key >= static_cast<int>(count_.size())) return 0;
  const int n = count_[static_cast<std::size_t>(key)];
  count_[static_cast<std::size_t>(key)] = 0;
  return n;
}

KeyPresses& key_presses() {
  static KeyPresses k;
  return k;
}

}  // namespace femxdem::explorer
