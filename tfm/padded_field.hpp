#pragma once
// A 2D (x–z) array with two ghost layers on every side, the working copy of a cell or face field
// inside the tfm kernels: ghost values carry the boundary conditions so every stencil (TVD needs
// two upwind values) is the same in the interior and at the walls.
#include <cstddef>
#include <vector>

namespace mlf::tfm {

class Padded {
public:
    static constexpr int kGhost = 2;
    Padded() = default;
    Padded(int ni, int nk, double value = 0.0)
        : ni_(ni), nk_(nk), stride_(ni + 2 * kGhost), v_(static_cast<std::size_t>(stride_) * (nk + 2 * kGhost), value) {}

    double& operator()(int i, int k) { return v_[index(i, k)]; }
    double operator()(int i, int k) const { return v_[index(i, k)]; }
    int ni() const { return ni_; }
    int nk() const { return nk_; }

private:
    std::size_t index(int i, int k) const {
        return static_cast<std::size_t>(i + kGhost) + static_cast<std::size_t>(stride_) * static_cast<std::size_t>(k + kGhost);
    }
    int ni_ = 0, nk_ = 0, stride_ = 0;
    std::vector<double> v_;
};

}  // namespace mlf::tfm
