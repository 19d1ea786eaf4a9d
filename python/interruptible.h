// Long C++ calls from Python (a render, a study): run on a worker thread with the GIL released,
// while the calling thread wakes every 50 ms, takes the GIL for a moment and lets Python handle
// its signals (PyErr_CheckSignals). A KeyboardInterrupt (Ctrl-C) then asks the renderer to stop
// between tiles (render/interrupt.h); what the work finished so far is kept, as on the command
// line.
#pragma once

#include <functional>
#include <string>

namespace lumis::python {

// Runs `work` so; an exception it throws is rethrown here, with the GIL held again.
void run_interruptibly(const std::function<void()>& work);

// "cornell-box" names the built-in scene builtin:cornell-box; anything else is a path.
std::string scene_name(const std::string& scene);

} // namespace lumis::python
