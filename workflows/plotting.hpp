#pragma once
// Charts are drawn by matplotlib scripts in workflows/plots/, run with Debian's own python3
// (/usr/bin/python3, which sees python3-matplotlib; the pyenv python3 first on PATH does not).
#include <filesystem>
#include <string>
#include <vector>

namespace mlf {

std::filesystem::path plot_script_dir();
std::string plot_python();

// Runs `script` (a file name in plot_script_dir()) with `args`; returns the PNG files it printed
// (one path per line on stdout). Throws std::runtime_error if the script fails.
std::vector<std::filesystem::path> run_plot_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace mlf
