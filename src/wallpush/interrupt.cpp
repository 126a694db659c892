// wallpush/interrupt.cpp: storage of the interrupt request.
#include "wallpush/interrupt.hpp"

namespace wallpush {

std::atomic<bool>& interrupt_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

std::atomic<int>& interrupt_signal() {
  static std::atomic<int> sig{0};
  return sig;
}

}  // namespace wallpush
