// Ctrl-C during a render: the SIGINT handler only raises a flag; the renderer checks it between
// tiles, stops, and the command line writes the image of the samples finished so far and exits
// with status 130 (128 + SIGINT, the shell's convention).
#pragma once

namespace lumis {

// Installs the handler (idempotent). A second Ctrl-C restores the default and kills at once.
void install_interrupt_handler();
bool interrupt_requested();
// For tests and for a library user that wants to cancel a render from another thread.
void request_interrupt();
void clear_interrupt();

} // namespace lumis
