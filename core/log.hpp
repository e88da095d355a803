#pragma once
// Logging through spdlog: one logger for the whole program, to stderr, so stdout stays free for
// --json output. Verbosity is set once from the command line.
#include <spdlog/spdlog.h>

namespace mlf {

enum class Verbosity { Quiet, Normal, Verbose };

void configure_logging(Verbosity verbosity);

}  // namespace mlf
