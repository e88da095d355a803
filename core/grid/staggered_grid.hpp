#pragma once
// A uniform Cartesian staggered (MAC) grid, shared by the dpm gas phase and the two-fluid model.
//
// Layout (Harlow & Welch 1965): scalars (pressure, porosity, density) live at cell centres;
// the velocity component along axis a lives at the faces normal to a. Cell (i, j, k) spans
// [x0 + i dx, x0 + (i+1) dx] × ... ; the a-face with index (i, j, k) sits at the low side of
// cell (i, j, k) along a, so there are n_a + 1 faces along a and n_b, n_c along the others.
// Axis 0 = x (width), 1 = y (depth), 2 = z (height, gravity along −z in the scenes).
//
// Pseudo-2D beds (Deen et al.'s (2006) x–z gas grid): ny = 1, one cell through the whole depth; the
// y velocity is then not solved (is_2d() is true), and every loop over axes skips axis 1. The same
// code with ny > 1 is the 3D solver.
//
// Storage is C order with x fastest: index(i, j, k) = i + n0 (j + n1 k); HDF5/XDMF writers can
// dump a field as [z][y][x] directly (docs/file_formats.md).
#include <array>
#include <cstddef>
#include <vector>

namespace mlf::grid {

class StaggeredGrid {
public:
    StaggeredGrid() = default;
    // Throws InputError for non-positive counts or spacings.
    StaggeredGrid(std::array<int, 3> cells, std::array<double, 3> spacing, std::array<double, 3> origin = {0, 0, 0});

    int n(int axis) const { return n_[axis]; }
    double h(int axis) const { return h_[axis]; }
    double origin(int axis) const { return origin_[axis]; }
    double length(int axis) const { return n_[axis] * h_[axis]; }
    bool is_2d() const { return n_[1] == 1; }
    // The axes whose velocity component is solved: {0, 2} in pseudo-2D, {0, 1, 2} in 3D.
    const std::vector<int>& active_axes() const { return active_; }

    std::size_t cell_count() const { return static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]; }
    double cell_volume() const { return h_[0] * h_[1] * h_[2]; }
    // Area of a face normal to `axis`.
    double face_area(int axis) const { return cell_volume() / h_[axis]; }
    std::size_t cell(int i, int j, int k) const {
        return static_cast<std::size_t>(i) + static_cast<std::size_t>(n_[0]) * (j + static_cast<std::size_t>(n_[1]) * k);
    }
    double cell_centre(int axis, int index) const { return origin_[axis] + (index + 0.5) * h_[axis]; }

    // Faces normal to `axis`: counts per direction are n + 1 along `axis`, n elsewhere.
    std::array<int, 3> face_dims(int axis) const {
        std::array<int, 3> d = n_;
        d[axis] += 1;
        return d;
    }
    std::size_t face_count(int axis) const {
        const auto d = face_dims(axis);
        return static_cast<std::size_t>(d[0]) * d[1] * d[2];
    }
    std::size_t face(int axis, int i, int j, int k) const {
        const auto d = face_dims(axis);
        return static_cast<std::size_t>(i) + static_cast<std::size_t>(d[0]) * (j + static_cast<std::size_t>(d[1]) * k);
    }
    // Position of a face along its own axis (the cell's low side).
    double face_position(int axis, int index) const { return origin_[axis] + index * h_[axis]; }

private:
    std::array<int, 3> n_{1, 1, 1};
    std::array<double, 3> h_{1, 1, 1};
    std::array<double, 3> origin_{0, 0, 0};
    std::vector<int> active_;
};

// A scalar at cell centres.
struct CellField {
    std::vector<double> data;
    CellField() = default;
    CellField(const StaggeredGrid& g, double value) : data(g.cell_count(), value) {}
    double& operator[](std::size_t c) { return data[c]; }
    double operator[](std::size_t c) const { return data[c]; }
};

// One velocity-like vector on the faces: component a at the faces normal to a. In pseudo-2D
// the y component holds zeros (it keeps its storage so 2D and 3D share the code).
struct FaceField {
    std::array<std::vector<double>, 3> comp;
    FaceField() = default;
    FaceField(const StaggeredGrid& g, double value) {
        for (int a = 0; a < 3; ++a) comp[a].assign(g.face_count(a), value);
    }
    std::vector<double>& operator[](int axis) { return comp[axis]; }
    const std::vector<double>& operator[](int axis) const { return comp[axis]; }
};

// Cell-centred value of face component `axis` (mean of the two faces of cell (i, j, k)).
double cell_average(const StaggeredGrid& g, const FaceField& f, int axis, int i, int j, int k);

// Face value of a cell field: mean of the two neighbouring cells, the adjacent cell on a boundary face.
double face_average(const StaggeredGrid& g, const CellField& c, int axis, int i, int j, int k);

}  // namespace mlf::grid
