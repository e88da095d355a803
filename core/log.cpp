#include "core/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace mlf {

void configure_logging(Verbosity verbosity) {
    auto logger = spdlog::stderr_color_mt("mlf");
    logger->set_pattern("[%H:%M:%S] %^%l%$: %v");
    switch (verbosity) {
        case Verbosity::Quiet: logger->set_level(spdlog::level::warn); break;
        case Verbosity::Normal: logger->set_level(spdlog::level::info); break;
        case Verbosity::Verbose: logger->set_level(spdlog::level::debug); break;
    }
    spdlog::set_default_logger(logger);
}

}  // namespace mlf
