#pragma once
// The exit-status convention of DESIGN.md §4, one exception type per kind of failure:
//   InputError  -> 2  (bad input: a case key, a value out of range, a corrupt file)
//   SolverError -> 3  (a solver detected its own failure and says what to change)
//   anything else -> 1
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

}  // namespace mlf
