#include "workflows/plotting.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace mlf {

std::filesystem::path plot_script_dir() {
    if (const char* env = std::getenv("MLF_PLOT_SCRIPTS")) return env;
    return MLF_PLOT_SCRIPT_DIR;
}

std::string plot_python() {
    if (const char* env = std::getenv("MLF_PYTHON")) return env;
    return "/usr/bin/python3";
}

namespace {
std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += "'\\''";
        else out += c;
    }
    return out + "'";
}
}  // namespace

std::vector<std::filesystem::path> run_plot_script(const std::string& script, const std::vector<std::string>& args) {
    std::string command = shell_quote(plot_python()) + " " + shell_quote((plot_script_dir() / script).string());
    for (const auto& a : args) command += " " + shell_quote(a);
    command += " 2>&1";
    spdlog::debug("plot: {}", command);
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
    if (!pipe) throw std::runtime_error("cannot start the plotting interpreter " + plot_python());
    std::string output;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe.get())) output += buffer.data();
    const int status = pclose(pipe.release());
    if (status != 0)
        throw std::runtime_error(fmt::format("plot script {} failed (status {}):\n{}", script, status, output));
    std::vector<std::filesystem::path> files;
    std::istringstream lines(output);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.rfind("chart layout:", 0) == 0) spdlog::warn("{}", line);  // mlfplot.check_layout
        else if (line.size() > 4 && line.substr(line.size() - 4) == ".png") files.emplace_back(line);
    }
    return files;
}

}  // namespace mlf
