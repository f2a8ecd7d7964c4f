#pragma once
// The posetween extension module's parts, and what they share: running
// work off the GIL so that Ctrl-C reaches Python.

#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>

namespace ptpy {

namespace py = pybind11;

void bind_maths(py::module_& m);
void bind_pipeline(py::module_& m);

/// Runs `work` on a thread of its own with the GIL released, while this
/// thread, every 50 ms, calls `poll` (with the GIL: messages, progress) and
/// checks for signals. On Ctrl-C (or an exception from `poll`), `cancel`
/// is raised, the work is waited for (it stops at its next check and
/// rolls back), and the Python exception propagates. Exceptions of the
/// work are rethrown here.
void run_interruptibly(const std::function<void(const std::atomic<bool>& cancel)>& work,
                       const std::function<void()>& poll = {});

}  // namespace ptpy
