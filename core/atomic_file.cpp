#include "core/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>
#include <unistd.h>

#include "core/errors.hpp"

namespace mlf {

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
    const auto name = fmt::format(".{}.tmp{}", target.filename().string(), static_cast<long>(getpid()));
    return target.parent_path() / name;
}

void write_atomic(const std::filesystem::path& target,
                  const std::function<void(const std::filesystem::path&)>& writer) {
    if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
    const auto tmp = temporary_path_for(target);
    try {
        writer(tmp);
        std::error_code ec;
        std::filesystem::rename(tmp, target, ec);
        if (ec) throw std::runtime_error(fmt::format("cannot write '{}': {}", target.string(), ec.message()));
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
    }
}

void write_file_atomic(const std::filesystem::path& target, const std::string& content) {
    write_atomic(target, [&](const std::filesystem::path& tmp) {
        errno = 0;
        std::ofstream out(tmp, std::ios::binary);
        out << content;
        out.close();
        if (!out)
            throw std::runtime_error(fmt::format("cannot write '{}': {}", target.string(),
                                                 errno != 0 ? std::strerror(errno) : "the write failed"));
    });
}

}  // namespace mlf
