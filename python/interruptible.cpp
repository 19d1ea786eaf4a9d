#include "interruptible.h"

#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "lumis/render/interrupt.h"
#include "lumis/scene/builtin_scenes.h"

namespace py = pybind11;

namespace lumis::python {

void run_interruptibly(const std::function<void()>& work) {
    clear_interrupt();
    std::exception_ptr error;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    py::gil_scoped_release release;
    std::thread worker([&] {
        try {
            work();
        } catch (...) {
            error = std::current_exception();
        }
        const std::lock_guard lock(mutex);
        done = true;
        finished.notify_one();
    });
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
        lock.unlock();
        {
            py::gil_scoped_acquire acquire;
            if (PyErr_CheckSignals() != 0) { // KeyboardInterrupt (or another handler raised)
                PyErr_Clear();
                request_interrupt();
            }
        }
        lock.lock();
    }
    lock.unlock();
    worker.join();
    if (error) std::rethrow_exception(error);
}

std::string scene_name(const std::string& scene) {
    for (const BuiltinScene& b : builtin_scenes())
        if (scene == b.name) return "builtin:" + scene;
    return scene;
}

} // namespace lumis::python
