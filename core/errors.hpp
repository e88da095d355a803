#pragma once
// The exit-status convention (README, "Exit status"), one exception type per kind of failure:
//   InputError  -> 2  (bad input: a case key, a value out of range, a corrupt file, a busy run folder)
//   SolverError -> 3  (a solver detected its own failure and says what to change)
//   Interrupted -> 128 + signal number (130 for SIGINT, 143 for SIGTERM), as shells report it
//   anything else -> 1 (e.g. a write that failed: disk full, no permission)
#include <stdexcept>
#include <string>

namespace mlf {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitOther = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitSolverFailed = 3;

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class SolverError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The user asked the program to stop (SIGINT, SIGTERM): thrown between steps (core/interrupt.hpp).
class Interrupted : public std::runtime_error {
public:
    Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
    int signal() const { return signal_; }

private:
    int signal_;
};

// The exit status a failure ends the program with.
inline int exit_status_for(const std::exception& e) {
    if (dynamic_cast<const InputError*>(&e)) return kExitBadInput;
    if (dynamic_cast<const SolverError*>(&e)) return kExitSolverFailed;
    if (const auto* i = dynamic_cast<const Interrupted*>(&e)) return 128 + i->signal();
    return kExitOther;
}

}  // namespace mlf
