#include "core/run_folder.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/log.hpp"

namespace mlf {

namespace fs = std::filesystem;

namespace {

std::string read_pid(int fd) {
    char buffer[32] = {};
    const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
    if (n <= 0) return {};
    std::string text(buffer, static_cast<std::size_t>(n));
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
}

bool process_alive(const std::string& pid) {
    try {
        const long p = std::stol(pid);
        return p > 0 && (::kill(static_cast<pid_t>(p), 0) == 0 || errno == EPERM);
    } catch (const std::exception&) {
        return false;
    }
}

// Names the run folder itself uses; never a run's output.
bool reserved(const std::string& name) {
    return name == ".mlf.lock" || name == ".staging" || name == "failed" || name == ".replaced" ||
           name == ".mlf-outputs";
}

const char* kOutputsRecord = ".mlf-outputs";

// A manifest written during the run names files by their staging path here and there (a law "to
// use as fitted:PATH"); once moved into place they are in the run folder itself.
void point_into_run_folder(const fs::path& manifest, const fs::path& staging, const fs::path& root) {
    std::ifstream in(manifest);
    if (!in) return;
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const std::string from = (staging / "").string(), to = (root / "").string();
    bool changed = false;
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
        changed = true;
    }
    if (changed) write_file_atomic(manifest, text);
}

}  // namespace

// ---------------------------------------------------------------- OutputLock

OutputLock::OutputLock(const fs::path& folder) : file_(folder / ".mlf.lock") {
    fs::create_directories(folder);
    for (int attempt = 0; attempt < 10; ++attempt) {
        const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0)
            throw std::runtime_error(fmt::format("cannot create the lock file '{}': {}", file_.string(), std::strerror(errno)));
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            const int error = errno;
            const std::string holder = read_pid(fd);
            ::close(fd);
            if (error == EWOULDBLOCK)
                throw InputError(fmt::format("the run folder '{}' is in use by another mlf run (pid {}); wait for it to "
                                             "end, stop it, or give another --out",
                                             folder.string(), holder.empty() ? "unknown" : holder));
            throw std::runtime_error(fmt::format("cannot lock '{}': {}", file_.string(), std::strerror(error)));
        }
        // The holder removes the file when it ends: the file we locked may be that removed one.
        struct stat opened {}, named {};
        if (::fstat(fd, &opened) != 0 || ::stat(file_.c_str(), &named) != 0 || opened.st_ino != named.st_ino ||
            opened.st_dev != named.st_dev) {
            ::close(fd);
            continue;
        }
        const std::string previous = read_pid(fd);
        if (!previous.empty())
            spdlog::warn("run folder '{}': taking over the lock left by process {}, which {}", folder.string(), previous,
                         process_alive(previous) ? "no longer holds it" : "is no longer running");
        const std::string pid = fmt::format("{}\n", static_cast<long>(::getpid()));
        if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
            const int error = errno;
            ::close(fd);
            throw std::runtime_error(fmt::format("cannot write '{}': {}", file_.string(), std::strerror(error)));
        }
        fd_ = fd;
        return;
    }
    throw std::runtime_error(fmt::format("cannot lock '{}': it keeps being replaced", file_.string()));
}

OutputLock::~OutputLock() {
    if (fd_ < 0) return;
    ::unlink(file_.c_str());  // while still locked, so nobody takes a lock on a file about to vanish
    ::close(fd_);
}

// ---------------------------------------------------------------- RunFolder

RunFolder::RunFolder(fs::path root, bool resume) : root_(std::move(root)), lock_(root_) {
    if (fs::exists(staging())) {
        // Left by a run that was killed (its lock was taken over above).
        if (resume && !fs::exists(failed())) {
            spdlog::info("resuming the run that was killed in {}", staging().string());
            resuming_failed_ = true;
        } else {
            fs::remove_all(staging());
        }
    }
    if (resume && !resuming_failed_ && fs::exists(failed())) {
        fs::rename(failed(), staging());
        fs::remove(staging() / "failure.json");
        resuming_failed_ = true;
        spdlog::info("resuming the failed run kept in {}", failed().string());
    }
    fs::create_directories(staging());
    log_to_file(staging() / "run.log");
}

RunFolder::~RunFolder() {
    if (!finished_) stop_log_file();
}

std::set<std::string> RunFolder::previous_outputs() const {
    std::set<std::string> names;
    auto add = [&](const std::string& name) {
        if (!name.empty() && !reserved(name)) names.insert(name);
    };
    std::ifstream record(root_ / kOutputsRecord);
    if (record) {
        const auto j = nlohmann::json::parse(record, nullptr, false);
        if (j.is_array())
            for (const auto& n : j)
                if (n.is_string()) add(n.get<std::string>());
        return names;
    }
    // A folder written before the record existed: what its manifest lists (an XDMF file's
    // heavy data has the same name with .h5).
    std::ifstream in(root_ / "manifest.json");
    if (!in) return names;
    const auto m = nlohmann::json::parse(in, nullptr, false);
    if (!m.is_object() || m.value("program", "") != "mlf") return names;
    add("manifest.json");
    for (const auto& f : m.value("files", nlohmann::json::array())) {
        const fs::path p = f.value("path", "");
        if (p.empty() || p.is_absolute()) continue;
        add(p.begin()->string());
        if (p.extension() == ".xmf") add(fs::path(p).replace_extension(".h5").begin()->string());
    }
    return names;
}

void RunFolder::copy_previous_outputs_to_staging() const {
    for (const auto& name : previous_outputs())
        if (fs::exists(root_ / name))
            fs::copy(root_ / name, staging() / name, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

void RunFolder::commit() {
    stop_log_file();
    finished_ = true;
    point_into_run_folder(staging() / "manifest.json", staging(), root_);
    std::set<std::string> staged;
    for (const auto& e : fs::directory_iterator(staging())) staged.insert(e.path().filename().string());
    std::set<std::string> replaced = previous_outputs();
    replaced.insert(staged.begin(), staged.end());
    const fs::path trash = root_ / ".replaced";
    fs::remove_all(trash);
    fs::create_directories(trash);
    std::vector<std::string> set_aside, moved_in;
    try {
        for (const auto& name : replaced)
            if (!reserved(name) && fs::symlink_status(root_ / name).type() != fs::file_type::not_found) {
                fs::rename(root_ / name, trash / name);
                set_aside.push_back(name);
            }
        for (const auto& name : staged) {
            fs::rename(staging() / name, root_ / name);
            moved_in.push_back(name);
        }
        write_file_atomic(root_ / kOutputsRecord, nlohmann::json(staged).dump() + "\n");
    } catch (...) {
        // Put everything back: the staged outputs into the staging folder (which fail() then
        // keeps as failed/), the previous outputs into place.
        std::error_code ignored;
        for (const auto& name : moved_in) fs::rename(root_ / name, staging() / name, ignored);
        for (const auto& name : set_aside) fs::rename(trash / name, root_ / name, ignored);
        throw;
    }
    fs::remove_all(trash);
    fs::remove_all(staging());
    fs::remove_all(failed());
}

void RunFolder::commit_entry(const std::string& name) const {
    point_into_run_folder(staging() / name / "manifest.json", staging(), root_);
    const fs::path trash = root_ / ".replaced";
    fs::remove_all(trash);
    if (fs::exists(root_ / name)) {
        fs::create_directories(trash);
        fs::rename(root_ / name, trash / name);
    }
    fs::rename(staging() / name, root_ / name);
    fs::remove_all(trash);
}

void RunFolder::commit_files() {
    stop_log_file();
    finished_ = true;
    point_into_run_folder(root_ / "manifest.json", staging(), root_);
    // The folder held a single-stage run before: its outputs that this pipeline did not write go.
    if (fs::exists(root_ / kOutputsRecord)) {
        std::set<std::string> current{"manifest.json", "run.log"};
        std::ifstream in(root_ / "manifest.json");
        const auto m = nlohmann::json::parse(in, nullptr, false);
        if (m.is_object())
            for (const auto& f : m.value("files", nlohmann::json::array()))
                if (const fs::path p = f.value("path", ""); !p.empty()) current.insert(p.begin()->string());
        for (const auto& name : previous_outputs())
            if (!current.count(name)) fs::remove_all(root_ / name);
        fs::remove(root_ / kOutputsRecord);
    }
    for (const auto& e : fs::directory_iterator(staging()))
        if (e.is_regular_file()) fs::rename(e.path(), root_ / e.path().filename());
    fs::remove_all(staging());
    fs::remove_all(failed());
}

void RunFolder::fail(const nlohmann::json& record) noexcept {
    stop_log_file();
    finished_ = true;
    try {
        write_file_atomic(staging() / "failure.json", record.dump(2) + "\n");
    } catch (const std::exception& e) {
        spdlog::warn("cannot write the failure record: {}", e.what());
    }
    std::error_code ec;
    fs::remove_all(failed(), ec);
    fs::rename(staging(), failed(), ec);
    if (ec) spdlog::warn("cannot move {} to {}: {}", staging().string(), failed().string(), ec.message());
}

}  // namespace mlf
