#pragma once
// XDMF (.xmf) descriptions of HDF5 series so that ParaView 5.11 and VisIt open them directly
// (docs/file_formats.md). The layout that both readers agree on:
//   - fields: `3DRectMesh` topology with Dimensions="Nz+1 Ny+1 Nx+1" (node counts, slowest index
//     first) and `VXVYVZ` geometry from three 1-D node-coordinate arrays; cell data with
//     Center="Cell" and Dimensions="Nz Ny Nx" (vectors "Nz Ny Nx 3"). The topology counts nodes and
//     the attributes count cells; a mismatch shows as zeros in ParaView without any error.
//     (3DCoRectMesh + ORIGIN_DXDYDZ is avoided: ParaView and VisIt disagree on its ordering.)
//   - particles: one `Polyvertex` grid per step (NodesPerElement="1", GeometryType="XYZ") with
//     node attributes; N may change from step to step.
//   - time: a temporal Collection with <Time Value="t"/> per step. The .xmf is rewritten
//     atomically after every step, so the output of a crashed run still opens.
// The HDF5 files grow in place during a run and are flushed after every step.
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/hdf5_file.hpp"

namespace mlf {

// One XDMF DataItem referencing `h5_file:/dataset` (h5_file relative to the .xmf's folder).
// `number_type` is "Float" or "Int"; `precision` the bytes per value.
std::string xdmf_hdf_item(const Shape& dims, const std::string& number_type, int precision,
                          const std::string& h5_file, const std::string& dataset);

// A temporal collection of per-step <Grid> elements, saved as a whole .xmf document.
class XdmfTemporalCollection {
  public:
    explicit XdmfTemporalCollection(std::string name) : name_(std::move(name)) {}
    void add_step(std::string grid_xml) { grids_.push_back(std::move(grid_xml)); }
    std::size_t size() const { return grids_.size(); }
    std::string text() const;
    void save(const std::filesystem::path& xmf) const;  // atomic

  private:
    std::string name_;
    std::vector<std::string> grids_;
};

// Node coordinates (m) of a rectilinear grid, each strictly increasing with at least two nodes.
// A 2-D problem is one cell thick in z.
struct RectilinearGrid {
    std::vector<double> x_nodes, y_nodes, z_nodes;
    std::size_t nx() const { return x_nodes.size() - 1; }
    std::size_t ny() const { return y_nodes.size() - 1; }
    std::size_t nz() const { return z_nodes.size() - 1; }
    std::size_t cell_count() const { return nx() * ny() * nz(); }
    void validate() const;  // throws std::invalid_argument
};

// Cell data in C order [z][y][x][component]; components 1 (scalar), 3 (vector), 6 (symmetric
// tensor xx yy zz xy yz xz) or 9 (tensor).
struct CellField {
    std::span<const double> values;
    int components = 1;
    std::string units;
};
using CellFields = std::map<std::string, CellField>;

// fields.h5 + fields.xmf: /grid/{x,y,z} node coordinates and /step_NNNNNN/<name> per step.
class FieldSeriesWriter {
  public:
    // Creates (truncating) DIR/<stem>.h5 and writes the grid; <stem>.xmf appears with the first step.
    FieldSeriesWriter(const std::filesystem::path& dir, RectilinearGrid grid,
                      const std::string& stem = "fields");
    // Continues an earlier run (--resume from a checkpoint at `time`): reopens DIR/<stem>.h5,
    // drops the steps written after `time` and rebuilds the .xmf from what is left. InputError if
    // the file is missing or damaged or holds a different grid.
    static FieldSeriesWriter resume(const std::filesystem::path& dir, RectilinearGrid grid, double time,
                                    const std::string& stem = "fields");

    void write_step(double time, const CellFields& fields);
    std::size_t steps() const { return xmf_.size(); }
    const std::filesystem::path& h5_path() const { return h5_path_; }
    const std::filesystem::path& xmf_path() const { return xmf_path_; }
    const RectilinearGrid& grid() const { return grid_; }

  private:
    using Layout = std::vector<std::pair<std::string, int>>;  // field name, components
    FieldSeriesWriter(const std::filesystem::path& dir, RectilinearGrid grid, const std::string& stem,
                      Hdf5File h5);
    std::string step_grid_xml(const std::string& step, double time, const Layout& fields) const;

    RectilinearGrid grid_;
    std::filesystem::path h5_path_, xmf_path_;
    Hdf5File h5_;
    XdmfTemporalCollection xmf_;
};

// particles.h5 + particles.xmf: /step_NNNNNN/{x (N×3, m), v (N×3, m/s), r (N, m), id, species}.
class ParticleSeriesWriter {
  public:
    explicit ParticleSeriesWriter(const std::filesystem::path& dir, const std::string& stem = "particles");
    // As FieldSeriesWriter::resume: keeps the steps up to `time` and rebuilds the .xmf.
    static ParticleSeriesWriter resume(const std::filesystem::path& dir, double time,
                                       const std::string& stem = "particles");

    // positions and velocities are N×3 in row order (x0 y0 z0 x1 ...); N may change between steps.
    void write_step(double time, std::span<const double> positions, std::span<const double> velocities,
                    std::span<const double> radii, std::span<const std::int64_t> ids,
                    std::span<const std::int32_t> species);
    std::size_t steps() const { return xmf_.size(); }
    const std::filesystem::path& h5_path() const { return h5_path_; }
    const std::filesystem::path& xmf_path() const { return xmf_path_; }

  private:
    ParticleSeriesWriter(const std::filesystem::path& dir, const std::string& stem, Hdf5File h5);
    std::string step_grid_xml(const std::string& step, double time, std::size_t n) const;

    std::filesystem::path h5_path_, xmf_path_;
    Hdf5File h5_;
    XdmfTemporalCollection xmf_;
};

}  // namespace mlf
