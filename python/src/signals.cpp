#include "signals.h"

namespace mpm::python {

namespace py = pybind11;

SignalWatch::SignalWatch() : next_(std::chrono::steady_clock::now() + kInterval) {
  const py::module_ threading = py::module_::import("threading");
  active_ = threading.attr("current_thread")().is(threading.attr("main_thread")());
}

SignalWatch::~SignalWatch() {
  if (!error_type_) return;
  // Never raised (the call failed otherwise first): drop the references with the GIL.
  py::gil_scoped_acquire gil;
  Py_XDECREF(error_type_);
  Py_XDECREF(error_value_);
  Py_XDECREF(error_traceback_);
}

bool SignalWatch::poll() {
  if (!active_) return false;
  if (error_type_) return true;
  if (++calls_ % kCallsPerClock != 0) return false;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return false;
  next_ = now + kInterval;
  return pollNow();
}

bool SignalWatch::pollNow() {
  if (!active_) return false;
  if (error_type_) return true;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    PyErr_Fetch(&error_type_, &error_value_, &error_traceback_);
    if (!error_type_) {  // a handler that failed without an exception: cannot happen
      error_type_ = PyExc_KeyboardInterrupt;
      Py_INCREF(error_type_);
    }
  }
  return error_type_ != nullptr;
}

void SignalWatch::raiseIfInterrupted() {
  if (!error_type_) return;
  PyErr_Restore(error_type_, error_value_, error_traceback_);
  error_type_ = error_value_ = error_traceback_ = nullptr;
  throw py::error_already_set();
}

}  // namespace mpm::python
