#include "core/log.hpp"

#include <algorithm>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

namespace mlf {

namespace {
std::shared_ptr<spdlog::sinks::sink> file_sink;
}  // namespace

void configure_logging(Verbosity verbosity) {
    auto logger = spdlog::stderr_color_mt("mlf");
    logger->set_pattern("[%H:%M:%S] %^%l%$: %v");
    auto& terminal = logger->sinks().front();
    switch (verbosity) {
        case Verbosity::Quiet: terminal->set_level(spdlog::level::warn); break;
        case Verbosity::Normal: terminal->set_level(spdlog::level::info); break;
        case Verbosity::Verbose: terminal->set_level(spdlog::level::debug); break;
    }
    logger->set_level(verbosity == Verbosity::Verbose ? spdlog::level::debug : spdlog::level::info);
    spdlog::set_default_logger(logger);
}

void log_to_file(const std::filesystem::path& file) {
    stop_log_file();
    auto logger = spdlog::default_logger();
    file_sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file.string(), false);
    file_sink->set_pattern("[%Y-%m-%d %H:%M:%S] %l: %v");
    file_sink->set_level(spdlog::level::info);
    logger->sinks().push_back(file_sink);
    if (logger->level() > spdlog::level::info) logger->set_level(spdlog::level::info);
}

void stop_log_file() {
    if (!file_sink) return;
    auto& sinks = spdlog::default_logger()->sinks();
    sinks.erase(std::remove(sinks.begin(), sinks.end(), file_sink), sinks.end());
    file_sink->flush();
    file_sink.reset();
}

}  // namespace mlf
