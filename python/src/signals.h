#pragma once
// Ctrl-C during a long call that runs without the GIL. Python's C-level SIGINT handler only
// sets a flag; the Python-level handler (KeyboardInterrupt) runs when someone calls
// PyErr_CheckSignals with the GIL, on the main thread. A SignalWatch is that someone: the
// search's stop callback calls poll(), which now and then takes the GIL for that call and,
// once a handler has raised, keeps its exception and answers true from then on; the caller,
// with the GIL again, raises it (raiseIfInterrupted).

#include <pybind11/pybind11.h>

#include <chrono>

namespace mpm::python {

class SignalWatch {
 public:
  /// Between two looks at the flag: Ctrl-C answered within about this, and a search that
  /// shares the process with busy Python threads waits for the GIL at most this often.
  static constexpr std::chrono::milliseconds kInterval{20};
  /// Calls between two clock readings (a reading costs 25-50 ns, an expansion 1-20 us).
  static constexpr unsigned kCallsPerClock = 32;

  /// Call with the GIL. Off the main thread signals are never handled: poll() is then false
  /// without taking the GIL (threads planning at once do not contend for it).
  SignalWatch();
  ~SignalWatch();
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;

  /// Without the GIL: true once a signal handler raised.
  bool poll();
  /// Without the GIL: looks now, for callers that call it only every so much work.
  bool pollNow();
  bool interrupted() const { return error_type_ != nullptr; }
  /// With the GIL: rethrows the handler's exception (KeyboardInterrupt for Ctrl-C), if any.
  void raiseIfInterrupted();

 private:
  bool active_ = false;
  unsigned calls_ = 0;
  std::chrono::steady_clock::time_point next_;
  PyObject* error_type_ = nullptr;
  PyObject* error_value_ = nullptr;
  PyObject* error_traceback_ = nullptr;
};

}  // namespace mpm::python
