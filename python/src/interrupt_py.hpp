// python/src/interrupt_py.hpp: Ctrl-C during the library's calls: SIGINT sets the core's
// interrupt request while a run, fit or sweep is in C++ (SigintGuard), and the call's end by
// the request becomes Python's KeyboardInterrupt.
#pragma once

#include <pybind11/pybind11.h>

#include <csignal>
#include <mutex>
#include <string>

#include "wallpush/interrupt.hpp"

namespace wallpush::python {

namespace py = pybind11;

/// SIGINT during runs: while at least one run is in the C++ loop, SIGINT sets the core's
/// interrupt request (the loop polls it, as the program's handler makes it do) and is passed on
/// to the handler it replaced (Python's, which raises KeyboardInterrupt in the main thread).
class SigintGuard {
 public:
  SigintGuard() {
    std::lock_guard lock(mutex());
    if (active()++ == 0) {
      struct sigaction sa {};
      sa.sa_handler = &SigintGuard::on_sigint;
      sigemptyset(&sa.sa_mask);
      sigaction(SIGINT, &sa, &previous());
      if (previous().sa_handler == SIG_IGN) sigaction(SIGINT, &previous(), nullptr);  // ignored: stays so
    }
  }
  ~SigintGuard() {
    std::lock_guard lock(mutex());
    if (--active() == 0) {
      if (previous().sa_handler != SIG_IGN) sigaction(SIGINT, &previous(), nullptr);
      interrupt_requested() = false;  // every run has seen it
      interrupt_signal() = 0;
    }
  }
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& active() {
    static int n = 0;
    return n;
  }
  static struct sigaction& previous() {
    static struct sigaction p {};
    return p;
  }
  static void on_sigint(int sig) {
    interrupt_requested() = true;
    interrupt_signal() = sig;
    const struct sigaction& p = previous();
    if (!(p.sa_flags & SA_SIGINFO) && p.sa_handler != SIG_DFL && p.sa_handler != SIG_IGN) p.sa_handler(sig);
  }
};

/// Raises KeyboardInterrupt for a call the interrupt request stopped: Python's own (its SIGINT
/// handler, run now, in the main thread), else (another thread, no Python handler) a new one.
[[noreturn]] inline void raise_keyboard_interrupt() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

/// Runs `work` (a study call) with the GIL released and SIGINT setting the interrupt request;
/// its Interrupted becomes KeyboardInterrupt, with the engine's word on what was kept as a note.
template <class Work>
auto interruptible(Work&& work) -> decltype(work()) {
  std::string kept;
  try {
    SigintGuard guard;
    py::gil_scoped_release release;
    return work();
  } catch (const Interrupted& e) {
    kept = e.what();
  }
  try {
    raise_keyboard_interrupt();
  } catch (py::error_already_set& e) {
    try {
      e.value().attr("add_note")("wallpush: interrupted: " + kept);
    } catch (py::error_already_set&) {  // a KeyboardInterrupt subclass without notes: as it is
    }
    throw;
  }
}

}  // namespace wallpush::python
