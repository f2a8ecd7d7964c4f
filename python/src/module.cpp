// posetween._core: the compiled module under the posetween package.

#include "module.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include <posetween/scene/errors.hpp>
#include <posetween/version.hpp>

namespace ptpy {

void run_interruptibly(const std::function<void(const std::atomic<bool>& cancel)>& work,
                       const std::function<void()>& poll) {
  std::atomic<bool> cancel{false};
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      work(cancel);
    } catch (...) {
      failure = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(m);
    done = true;
    cv.notify_all();
  });
  std::exception_ptr python;  // a Python error raised while polling
  for (;;) {
    {
      py::gil_scoped_release unlocked;
      std::unique_lock<std::mutex> lock(m);
      if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
    }
    if (python) continue;
    try {
      if (poll) poll();
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    } catch (...) {
      python = std::current_exception();
      cancel = true;
    }
  }
  {
    py::gil_scoped_release unlocked;
    worker.join();
  }
  if (poll && !python) poll();  // the last messages
  if (python) std::rethrow_exception(python);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace ptpy

namespace py = pybind11;

namespace {

PyObject* new_error(py::module_& m, const char* name, PyObject* bases, const char* doc) {
  const std::string full = std::string("posetween.") + name;
  PyObject* e = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases, nullptr);
  if (!e) throw py::error_already_set();
  m.add_object(name, py::handle(e));
  return e;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  namespace ps = posetween::scene;
  m.doc() = "posetween's compiled core; use the posetween package.";
  m.attr("__version__") = posetween::version_string();
  static PyObject* base = new_error(m, "Error", PyExc_Exception, "Every error of posetween's own.");
  static PyObject* usage = new_error(m, "UsageError", py::make_tuple(py::handle(base), py::handle(PyExc_ValueError)).release().ptr(),
                                     "Options that cannot work (what tween_cli exits 2 for).");
  static PyObject* input = new_error(m, "InputError", py::make_tuple(py::handle(base), py::handle(PyExc_ValueError)).release().ptr(),
                                     "A bad or unreadable file, poses that are not one rigid motion, a symmetric shape.");
  static PyObject* output = new_error(m, "OutputError", py::make_tuple(py::handle(base), py::handle(PyExc_OSError)).release().ptr(),
                                      "An output that cannot be written (nothing is left behind).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ps::usage_error& e) {
      PyErr_SetString(usage, e.what());
    } catch (const ps::interrupted_error&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const ps::output_error& e) {
      PyErr_SetString(output, e.what());
    } catch (const ps::error& e) {
      PyErr_SetString(input, e.what());
    }
  });
  ptpy::bind_maths(m);
  ptpy::bind_pipeline(m);
}
