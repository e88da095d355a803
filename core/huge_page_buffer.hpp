#pragma once
// An uninitialised array of doubles for large solver fields, aligned to 2 MiB and marked for
// transparent huge pages (madvise, the Debian default mode). A field of 19 populations over 128^3
// cells spans 300 MiB; with 4 KiB pages its 38 read and write streams miss the TLB every 512
// doubles each, with 2 MiB pages every 262144. The caller first-touches the memory (in parallel,
// with the schedule of the later sweeps) so pages land where they are used.
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>

#include <sys/mman.h>

namespace mlf {

class HugePageBuffer {
public:
    HugePageBuffer() = default;
    explicit HugePageBuffer(std::size_t count) : size_(count) {
        constexpr std::size_t kHuge = std::size_t(2) << 20;
        const std::size_t bytes = (count * sizeof(double) + kHuge - 1) / kHuge * kHuge;
        void* p = bytes ? std::aligned_alloc(kHuge, bytes) : nullptr;
        if (bytes && !p) throw std::bad_alloc();
        if (p) madvise(p, bytes, MADV_HUGEPAGE);  // advice only: a refusal leaves 4 KiB pages
        data_.reset(static_cast<double*>(p));
    }
    double* data() { return data_.get(); }
    const double* data() const { return data_.get(); }
    double& operator[](std::size_t i) { return data_[i]; }
    double operator[](std::size_t i) const { return data_[i]; }
    std::size_t size() const { return size_; }

private:
    struct Free {
        void operator()(double* p) const { std::free(p); }
    };
    std::unique_ptr<double[], Free> data_;
    std::size_t size_ = 0;
};

}  // namespace mlf
