#pragma once
// SIGINT and SIGTERM ask the program to stop; they do not stop it in the middle of a write. The
// handler only records the signal; long loops (solver steps, campaign points, pipeline stages)
// call check_interrupt() between steps, which throws Interrupted, so every file being written is
// finished or removed, the last checkpoint stays intact and the run folder records the
// interruption (core/run_folder.hpp). A second signal ends the program at once.
#include <string>

namespace mlf {

// Installs the handlers (once, at program start).
void install_interrupt_handlers();

// The signal received since the start (0 if none).
int interrupt_signal();

// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int signal);

// Throws Interrupted naming `where` ("dpm: gas step 120 of 500, t = 0.012 s") if a signal arrived.
void check_interrupt(const std::string& where);

// Cheap form for inner loops: `where` is only built when a signal arrived.
template <class Where>
void check_interrupt_with(Where&& where) {
    if (interrupt_signal() != 0) check_interrupt(where());
}

// For tests: behaves as if `signal` had arrived (0 clears it).
void simulate_interrupt(int signal);

}  // namespace mlf
