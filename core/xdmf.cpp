#include "core/xdmf.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace mlf {

namespace {

// Names go unescaped into XML attributes and HDF5 paths, so keep them to a safe alphabet.
void check_name(const std::string& name, const std::string& what) {
    bool ok = !name.empty();
    for (char c : name)
        ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
    if (!ok)
        throw std::invalid_argument(
            fmt::format("{} '{}' must be non-empty letters, digits, '_', '-', '.'", what, name));
}

// Validates before any file is created, so a bad call leaves nothing behind.
const std::string& checked_stem(const std::string& stem) {
    check_name(stem, "series name");
    return stem;
}

RectilinearGrid validated(RectilinearGrid grid) {
    grid.validate();
    return grid;
}

std::string dims_text(const Shape& dims) {
    return fmt::format("{}", fmt::join(dims, " "));
}

// Shortest text that reads back to the same double.
std::string exact(double value) {
    return fmt::format("{}", value);
}

std::string step_name(std::size_t index) {
    return fmt::format("step_{:06d}", index);
}

const char* attribute_type(int components) {
    switch (components) {
        case 1:
            return "Scalar";
        case 3:
            return "Vector";
        case 6:
            return "Tensor6";
        case 9:
            return "Tensor";
        default:
            return nullptr;
    }
}

void check_axis(const std::vector<double>& nodes, char axis) {
    if (nodes.size() < 2)
        throw std::invalid_argument(fmt::format("grid: {} needs at least two nodes (one cell)", axis));
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (!std::isfinite(nodes[i]) || (i > 0 && !(nodes[i] > nodes[i - 1])))
            throw std::invalid_argument(
                fmt::format("grid: {} nodes must be finite and strictly increasing "
                            "(node {} is {})",
                            axis, i, nodes[i]));
    }
}

// The step groups of a reopened series, in order; those after `time` are removed (a checkpoint
// at `time` is where the resumed run continues, so later output would be written again).
std::vector<std::pair<std::string, double>> kept_steps(Hdf5File& h5, double time) {
    std::vector<std::pair<std::string, double>> kept;
    for (std::size_t i = 0; h5.exists("/" + step_name(i)); ++i) {
        const std::string step = step_name(i);
        const double t = h5.real_attribute("/" + step, "time");
        if (t > time) {
            // Later steps go too, even if their times are out of order.
            for (std::size_t j = i; h5.exists("/" + step_name(j)); ++j) h5.remove("/" + step_name(j));
            break;
        }
        kept.emplace_back(step, t);
    }
    h5.flush();
    return kept;
}

}  // namespace

std::string xdmf_hdf_item(const Shape& dims, const std::string& number_type, int precision,
                          const std::string& h5_file, const std::string& dataset) {
    return fmt::format(
        R"(<DataItem Dimensions="{}" NumberType="{}" Precision="{}" Format="HDF">{}:{}</DataItem>)",
        dims_text(dims), number_type, precision, h5_file, dataset);
}

std::string XdmfTemporalCollection::text() const {
    std::string out =
        "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
        "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
        "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
        "  <Domain>\n";
    out += fmt::format("    <Grid Name=\"{}\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", name_);
    for (const auto& g : grids_) out += g;
    out += "    </Grid>\n  </Domain>\n</Xdmf>\n";
    return out;
}

void XdmfTemporalCollection::save(const std::filesystem::path& xmf) const {
    write_file_atomic(xmf, text());
}

void RectilinearGrid::validate() const {
    check_axis(x_nodes, 'x');
    check_axis(y_nodes, 'y');
    check_axis(z_nodes, 'z');
}

// --- fields ---------------------------------------------------------------------------------

FieldSeriesWriter::FieldSeriesWriter(const std::filesystem::path& dir, RectilinearGrid grid,
                                     const std::string& stem)
    : grid_(validated(std::move(grid))),
      h5_path_(dir / (checked_stem(stem) + ".h5")),
      xmf_path_(dir / (stem + ".xmf")),
      h5_(Hdf5File::create(dir / (stem + ".h5"))),
      xmf_(stem) {
    h5_.set_attribute("/", "content", "cell fields on a rectilinear grid, C order [z][y][x][component]");
    h5_.write("/grid/x", std::span<const double>(grid_.x_nodes), {grid_.x_nodes.size()}, "m");
    h5_.write("/grid/y", std::span<const double>(grid_.y_nodes), {grid_.y_nodes.size()}, "m");
    h5_.write("/grid/z", std::span<const double>(grid_.z_nodes), {grid_.z_nodes.size()}, "m");
    h5_.flush();
}

FieldSeriesWriter::FieldSeriesWriter(const std::filesystem::path& dir, RectilinearGrid grid,
                                     const std::string& stem, Hdf5File h5)
    : grid_(std::move(grid)),
      h5_path_(dir / (stem + ".h5")),
      xmf_path_(dir / (stem + ".xmf")),
      h5_(std::move(h5)),
      xmf_(stem) {}

FieldSeriesWriter FieldSeriesWriter::resume(const std::filesystem::path& dir, RectilinearGrid grid,
                                            double time, const std::string& stem) {
    grid = validated(std::move(grid));
    FieldSeriesWriter w(dir, std::move(grid), checked_stem(stem),
                        Hdf5File::open_read_write(dir / (stem + ".h5")));
    const auto& g = w.grid_;
    if (w.h5_.read_reals("/grid/x").values != g.x_nodes || w.h5_.read_reals("/grid/y").values != g.y_nodes ||
        w.h5_.read_reals("/grid/z").values != g.z_nodes)
        throw InputError(
            fmt::format("cannot resume '{}': it holds a different grid than this run", w.h5_path_.string()));
    for (const auto& [step, t] : kept_steps(w.h5_, time)) {
        Layout layout;
        for (const auto& name : w.h5_.list("/" + step)) {
            const Shape shape = w.h5_.shape("/" + step + "/" + name);
            layout.emplace_back(name, shape.size() == 4 ? static_cast<int>(shape[3]) : 1);
        }
        w.xmf_.add_step(w.step_grid_xml(step, t, layout));
    }
    w.xmf_.save(w.xmf_path_);
    return w;
}

void FieldSeriesWriter::write_step(double time, const CellFields& fields) {
    if (!std::isfinite(time)) throw std::invalid_argument("field series: time must be finite");
    // Check everything before writing anything, so a bad call leaves no half-written step.
    for (const auto& [name, f] : fields) {
        check_name(name, "field name");
        if (!attribute_type(f.components))
            throw std::invalid_argument(
                fmt::format("field '{}': {} components (1, 3, 6 or 9 allowed)", name, f.components));
        const std::size_t expected = grid_.cell_count() * static_cast<std::size_t>(f.components);
        if (f.values.size() != expected)
            throw std::invalid_argument(fmt::format(
                "field '{}': {} values, the grid {}x{}x{} with {} components "
                "needs {}",
                name, f.values.size(), grid_.nx(), grid_.ny(), grid_.nz(), f.components, expected));
        if (f.units.empty()) throw std::invalid_argument(fmt::format("field '{}': units are required", name));
    }
    const std::string step = step_name(xmf_.size());
    h5_.create_group("/" + step);
    h5_.set_attribute("/" + step, "time", time);
    h5_.set_attribute("/" + step, "time_units", "s");
    for (const auto& [name, f] : fields) {
        Shape shape{grid_.nz(), grid_.ny(), grid_.nx()};
        if (f.components > 1) shape.push_back(static_cast<std::size_t>(f.components));
        h5_.write("/" + step + "/" + name, f.values, shape, f.units);
    }
    h5_.flush();
    Layout layout;
    for (const auto& [name, f] : fields) layout.emplace_back(name, f.components);
    xmf_.add_step(step_grid_xml(step, time, layout));
    xmf_.save(xmf_path_);
}

std::string FieldSeriesWriter::step_grid_xml(const std::string& step, double time,
                                             const Layout& fields) const {
    const std::string h5 = h5_path_.filename().string();
    const Shape nodes{grid_.z_nodes.size(), grid_.y_nodes.size(), grid_.x_nodes.size()};
    std::string out = fmt::format("      <Grid Name=\"{}\" GridType=\"Uniform\">\n", step);
    out += fmt::format("        <Time Value=\"{}\"/>\n", exact(time));
    out +=
        fmt::format("        <Topology TopologyType=\"3DRectMesh\" Dimensions=\"{}\"/>\n", dims_text(nodes));
    out += "        <Geometry GeometryType=\"VXVYVZ\">\n";
    out += "          " + xdmf_hdf_item({nodes[2]}, "Float", 8, h5, "/grid/x") + "\n";
    out += "          " + xdmf_hdf_item({nodes[1]}, "Float", 8, h5, "/grid/y") + "\n";
    out += "          " + xdmf_hdf_item({nodes[0]}, "Float", 8, h5, "/grid/z") + "\n";
    out += "        </Geometry>\n";
    for (const auto& [name, components] : fields) {
        Shape cells{grid_.nz(), grid_.ny(), grid_.nx()};
        if (components > 1) cells.push_back(static_cast<std::size_t>(components));
        out += fmt::format("        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Cell\">\n", name,
                           attribute_type(components));
        out += "          " + xdmf_hdf_item(cells, "Float", 8, h5, "/" + step + "/" + name) + "\n";
        out += "        </Attribute>\n";
    }
    out += "      </Grid>\n";
    return out;
}

// --- particles ------------------------------------------------------------------------------

ParticleSeriesWriter::ParticleSeriesWriter(const std::filesystem::path& dir, const std::string& stem)
    : h5_path_(dir / (checked_stem(stem) + ".h5")),
      xmf_path_(dir / (stem + ".xmf")),
      h5_(Hdf5File::create(dir / (stem + ".h5"))),
      xmf_(stem) {
    h5_.set_attribute("/", "content", "particle sets: x (N x 3), v (N x 3), r, id, species per step");
    h5_.flush();
}

ParticleSeriesWriter::ParticleSeriesWriter(const std::filesystem::path& dir, const std::string& stem,
                                           Hdf5File h5)
    : h5_path_(dir / (stem + ".h5")), xmf_path_(dir / (stem + ".xmf")), h5_(std::move(h5)), xmf_(stem) {}

ParticleSeriesWriter ParticleSeriesWriter::resume(const std::filesystem::path& dir, double time,
                                                  const std::string& stem) {
    ParticleSeriesWriter w(dir, checked_stem(stem), Hdf5File::open_read_write(dir / (stem + ".h5")));
    for (const auto& [step, t] : kept_steps(w.h5_, time))
        w.xmf_.add_step(w.step_grid_xml(step, t, w.h5_.shape("/" + step + "/r").at(0)));
    w.xmf_.save(w.xmf_path_);
    return w;
}

void ParticleSeriesWriter::write_step(double time, std::span<const double> positions,
                                      std::span<const double> velocities, std::span<const double> radii,
                                      std::span<const std::int64_t> ids,
                                      std::span<const std::int32_t> species) {
    if (!std::isfinite(time)) throw std::invalid_argument("particle series: time must be finite");
    const std::size_t n = radii.size();
    if (positions.size() != 3 * n || velocities.size() != 3 * n || ids.size() != n || species.size() != n)
        throw std::invalid_argument(
            fmt::format("particle series: {} radii but {} position, {} velocity values, {} ids "
                        "and {} species (3N, 3N, N, N expected)",
                        n, positions.size(), velocities.size(), ids.size(), species.size()));
    const std::string step = step_name(xmf_.size());
    const std::string g = "/" + step;
    h5_.create_group(g);
    h5_.set_attribute(g, "time", time);
    h5_.set_attribute(g, "time_units", "s");
    h5_.set_attribute(g, "count", static_cast<std::int64_t>(n));
    h5_.write(g + "/x", positions, {n, 3}, "m");
    h5_.write(g + "/v", velocities, {n, 3}, "m/s");
    h5_.write(g + "/r", radii, {n}, "m");
    h5_.write(g + "/id", ids, {n}, "1");
    h5_.write(g + "/species", species, {n}, "1");
    h5_.flush();
    xmf_.add_step(step_grid_xml(step, time, n));
    xmf_.save(xmf_path_);
}

std::string ParticleSeriesWriter::step_grid_xml(const std::string& step, double time, std::size_t n) const {
    const std::string h5 = h5_path_.filename().string();
    const std::string g = "/" + step;
    std::string out = fmt::format("      <Grid Name=\"{}\" GridType=\"Uniform\">\n", step);
    out += fmt::format("        <Time Value=\"{}\"/>\n", exact(time));
    out += fmt::format(
        "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n", n);
    out += "        <Geometry GeometryType=\"XYZ\">\n";
    out += "          " + xdmf_hdf_item({n, 3}, "Float", 8, h5, g + "/x") + "\n";
    out += "        </Geometry>\n";
    const auto attribute = [&](const char* name, const char* type, const Shape& dims, const char* number,
                               int bytes, const std::string& dataset) {
        out +=
            fmt::format("        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n", name, type);
        out += "          " + xdmf_hdf_item(dims, number, bytes, h5, dataset) + "\n";
        out += "        </Attribute>\n";
    };
    attribute("radius", "Scalar", {n}, "Float", 8, g + "/r");
    attribute("velocity", "Vector", {n, 3}, "Float", 8, g + "/v");
    attribute("id", "Scalar", {n}, "Int", 8, g + "/id");
    attribute("species", "Scalar", {n}, "Int", 4, g + "/species");
    out += "      </Grid>\n";
    return out;
}

}  // namespace mlf
