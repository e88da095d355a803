// A test hook for write failures: loaded with LD_PRELOAD into a program, it makes every write to a
// regular file fail with ENOSPC ("No space left on device") once MLF_TEST_FAIL_WRITES_AFTER bytes
// have been written in total, as a full disk does. Without the variable it does nothing. It sits
// below every writer of the program (C++ streams, HDF5's file driver, the log), so a test sees
// what a full disk does to the real code paths.
#include <dlfcn.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace {

long long budget = -2;  // -2: not read yet; -1: no limit

// True when a write of `bytes` to `fd` must fail.
bool refuse(int fd, std::size_t bytes) {
    if (budget == -2) {
        const char* limit = std::getenv("MLF_TEST_FAIL_WRITES_AFTER");
        budget = limit ? std::atoll(limit) : -1;
    }
    if (budget < 0) return false;
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return false;
    if (static_cast<long long>(bytes) > budget) {
        budget = 0;
        errno = ENOSPC;
        return true;
    }
    budget -= static_cast<long long>(bytes);
    return false;
}

template <class F>
F real(const char* name) {
    return reinterpret_cast<F>(::dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

ssize_t write(int fd, const void* buffer, size_t bytes) {
    static auto next = real<ssize_t (*)(int, const void*, size_t)>("write");
    return refuse(fd, bytes) ? -1 : next(fd, buffer, bytes);
}

ssize_t pwrite(int fd, const void* buffer, size_t bytes, off_t offset) {
    static auto next = real<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
    return refuse(fd, bytes) ? -1 : next(fd, buffer, bytes, offset);
}

ssize_t pwrite64(int fd, const void* buffer, size_t bytes, off64_t offset) {
    static auto next = real<ssize_t (*)(int, const void*, size_t, off64_t)>("pwrite64");
    return refuse(fd, bytes) ? -1 : next(fd, buffer, bytes, offset);
}

ssize_t writev(int fd, const struct iovec* parts, int count) {
    static auto next = real<ssize_t (*)(int, const struct iovec*, int)>("writev");
    std::size_t bytes = 0;
    for (int i = 0; i < count; ++i) bytes += parts[i].iov_len;
    return refuse(fd, bytes) ? -1 : next(fd, parts, count);
}

}  // extern "C"
