#include "core/interrupt.hpp"

#include <csignal>

#include <fmt/format.h>
#include <unistd.h>

#include "core/errors.hpp"

namespace mlf {

namespace {
volatile std::sig_atomic_t received = 0;

extern "C" void on_signal(int signal) {
    received = signal;
    std::signal(signal, SIG_DFL);  // a second signal ends the program at once
    static const char note[] = "\nmlf: stopping after the current step (a second Ctrl-C stops at once)\n";
    const ssize_t ignored = ::write(2, note, sizeof(note) - 1);  // write() is async-signal-safe
    (void)ignored;
}
}  // namespace

void install_interrupt_handlers() {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
}

int interrupt_signal() { return received; }

std::string signal_name(int signal) {
    if (signal == SIGINT) return "SIGINT";
    if (signal == SIGTERM) return "SIGTERM";
    return fmt::format("signal {}", signal);
}

void check_interrupt(const std::string& where) {
    const int signal = received;
    if (signal != 0) throw Interrupted(signal, fmt::format("interrupted ({}) at {}", signal_name(signal), where));
}

void simulate_interrupt(int signal) { received = signal; }

}  // namespace mlf
