#pragma once
// Logging through spdlog: one logger for the whole program, to stderr, so stdout stays free for
// --json output. Verbosity is set once from the command line. A run also logs into a file of its
// run folder (run.log, every message from info up, whatever the verbosity).
#include <filesystem>

#include <spdlog/spdlog.h>

namespace mlf {

enum class Verbosity { Quiet, Normal, Verbose };

void configure_logging(Verbosity verbosity);

// Also log into `file` (appended to) until stop_log_file().
void log_to_file(const std::filesystem::path& file);
void stop_log_file();

}  // namespace mlf
