#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/errors.hpp"
#include "core/strings.hpp"
#include "core/xdmf.hpp"
#include "tests/core/scratch_dir.hpp"

namespace mlf {
namespace {

using XdmfTest = test::ScratchDir;

std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

Shape parse_dims(const std::string& text) {
    Shape out;
    for (const auto& part : split(text, ' '))
        if (!part.empty()) out.push_back(std::stoul(part));
    return out;
}

std::vector<std::smatch> all_matches(const std::string& text, const std::regex& re) {
    return {std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()};
}

// Every DataItem of the .xmf must name an existing dataset of the declared shape and type; returns
// the number of items checked.
std::size_t check_hdf_references(const std::filesystem::path& xmf) {
    const std::string text = read_text(xmf);
    static const std::regex item(
        R"re(<DataItem Dimensions="([^"]*)" NumberType="(\w+)" Precision="(\d)" Format="HDF">([^:<]+):([^<]+)</DataItem>)re");
    std::size_t checked = 0;
    for (const auto& m : all_matches(text, item)) {
        const auto h5 = Hdf5File::open_read(xmf.parent_path() / m[4].str());
        const std::string dataset = m[5].str();
        EXPECT_TRUE(h5.is_dataset(dataset)) << dataset;
        if (!h5.is_dataset(dataset)) continue;
        EXPECT_EQ(h5.shape(dataset), parse_dims(m[1].str())) << dataset;
        EXPECT_FALSE(h5.units(dataset).empty()) << dataset;
        if (m[2].str() == "Int") {
            EXPECT_NO_THROW(h5.read_integers(dataset)) << dataset;
        }
        ++checked;
    }
    return checked;
}

RectilinearGrid small_grid() {
    // Nx = 4, Ny = 3, Nz = 2, non-uniform spacing in x.
    return {{0.0, 0.1, 0.3, 0.6, 1.0}, {0.0, 0.2, 0.4, 0.6}, {-0.05, 0.0, 0.05}};
}

TEST_F(XdmfTest, FieldSeriesTopologyCountsNodesAttributesCountCells) {
    const auto grid = small_grid();
    const std::size_t cells = grid.cell_count();
    std::vector<double> phi(cells), u(3 * cells);
    for (std::size_t i = 0; i < cells; ++i) phi[i] = 0.01 * static_cast<double>(i);
    for (std::size_t i = 0; i < 3 * cells; ++i) u[i] = -1.0 + 0.5 * static_cast<double>(i);
    FieldSeriesWriter writer(dir(), grid);
    for (int step = 0; step < 3; ++step)
        writer.write_step(0.25 * step, {{"phi_s", {phi, 1, "1"}}, {"u", {u, 3, "m/s"}}});
    EXPECT_EQ(writer.steps(), 3u);

    const std::string text = read_text(dir() / "fields.xmf");
    EXPECT_NE(text.find(R"(GridType="Collection" CollectionType="Temporal")"), std::string::npos);
    static const std::regex topology(R"re(<Topology TopologyType="3DRectMesh" Dimensions="([^"]*)"/>)re");
    const auto topologies = all_matches(text, topology);
    ASSERT_EQ(topologies.size(), 3u);
    for (const auto& m : topologies) EXPECT_EQ(parse_dims(m[1].str()), (Shape{3, 4, 5}));  // Nz+1 Ny+1 Nx+1
    EXPECT_EQ(all_matches(text, std::regex(R"(GeometryType="VXVYVZ")")).size(), 3u);

    static const std::regex attribute(
        R"re(<Attribute Name="(\w+)" AttributeType="(\w+)" Center="Cell">\s*<DataItem Dimensions="([^"]*)")re");
    const auto attributes = all_matches(text, attribute);
    ASSERT_EQ(attributes.size(), 6u);
    for (const auto& m : attributes) {
        if (m[1].str() == "u") {
            EXPECT_EQ(m[2].str(), "Vector");
            EXPECT_EQ(parse_dims(m[3].str()), (Shape{2, 3, 4, 3}));
        } else {
            EXPECT_EQ(m[2].str(), "Scalar");
            EXPECT_EQ(parse_dims(m[3].str()), (Shape{2, 3, 4}));  // Nz Ny Nx
        }
    }
    static const std::regex time(R"re(<Time Value="([^"]*)"/>)re");
    const auto times = all_matches(text, time);
    ASSERT_EQ(times.size(), 3u);
    EXPECT_EQ(std::stod(times[2][1].str()), 0.5);
    EXPECT_NE(text.find("fields.h5:/step_000002/u"), std::string::npos);
    EXPECT_EQ(check_hdf_references(dir() / "fields.xmf"), 3u * 5u);  // 3 coordinates + 2 fields per step

    const auto h5 = Hdf5File::open_read(dir() / "fields.h5");
    EXPECT_EQ(h5.read_reals("/step_000001/u").values, u);
    EXPECT_EQ(h5.read_reals("/grid/x").values, grid.x_nodes);
    EXPECT_EQ(h5.units("/grid/z"), "m");
    EXPECT_EQ(h5.real_attribute("/step_000002", "time"), 0.5);
    EXPECT_EQ(h5.integer_attribute("/", "format_version"), kHdf5FormatVersion);
}

TEST_F(XdmfTest, XmfIsCompleteAfterEveryStep) {
    FieldSeriesWriter writer(dir(), small_grid());
    const std::vector<double> rho(writer.grid().cell_count(), 1.2);
    writer.write_step(0.0, {{"rho", {rho, 1, "kg/m^3"}}});
    const std::string after_one = read_text(writer.xmf_path());
    EXPECT_NE(after_one.find("</Xdmf>"), std::string::npos);
    EXPECT_EQ(check_hdf_references(writer.xmf_path()), 4u);
    {
        // A viewer opening the file while the run goes on sees the steps written so far.
        const auto live = Hdf5File::open_read(writer.h5_path());
        EXPECT_EQ(live.read_reals("/step_000000/rho").values, rho);
    }
    writer.write_step(1e-3, {{"rho", {rho, 1, "kg/m^3"}}});
    EXPECT_EQ(check_hdf_references(writer.xmf_path()), 8u);
    for (const auto& e : std::filesystem::directory_iterator(dir()))
        EXPECT_TRUE(e.path().filename() == "fields.h5" || e.path().filename() == "fields.xmf") << e.path();
}

TEST_F(XdmfTest, BadFieldCallsWriteNothing) {
    FieldSeriesWriter writer(dir(), small_grid());
    const std::vector<double> wrong(7, 0.0);
    EXPECT_THROW(writer.write_step(0.0, {{"p", {wrong, 1, "Pa"}}}), std::invalid_argument);
    const std::vector<double> ok(writer.grid().cell_count(), 0.0);
    EXPECT_THROW(writer.write_step(0.0, {{"p", {ok, 2, "Pa"}}}), std::invalid_argument);
    EXPECT_THROW(writer.write_step(0.0, {{"p", {ok, 1, ""}}}), std::invalid_argument);
    EXPECT_THROW(writer.write_step(0.0, {{"a b", {ok, 1, "Pa"}}}), std::invalid_argument);
    EXPECT_EQ(writer.steps(), 0u);
    EXPECT_FALSE(std::filesystem::exists(writer.xmf_path()));
    EXPECT_FALSE(Hdf5File::open_read(writer.h5_path()).exists("/step_000000"));
    RectilinearGrid decreasing{{0.0, 1.0}, {0.0, 1.0}, {1.0, 0.0}};
    EXPECT_THROW(FieldSeriesWriter(dir() / "other", decreasing), std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(dir() / "other" / "fields.h5"));
}

TEST_F(XdmfTest, ParticleSeriesWithChangingCount) {
    ParticleSeriesWriter writer(dir());
    const std::vector<std::size_t> counts{3, 5, 1};
    for (std::size_t s = 0; s < counts.size(); ++s) {
        const std::size_t n = counts[s];
        std::vector<double> x(3 * n), v(3 * n), r(n);
        std::vector<std::int64_t> id(n);
        std::vector<std::int32_t> species(n);
        for (std::size_t i = 0; i < n; ++i) {
            for (int k = 0; k < 3; ++k) {
                x[3 * i + k] = 0.001 * static_cast<double>(i + k + s);
                v[3 * i + k] = -0.1 * static_cast<double>(k);
            }
            r[i] = 1e-4 * static_cast<double>(i + 1);
            id[i] = static_cast<std::int64_t>(100 + i);
            species[i] = static_cast<std::int32_t>(i % 2);
        }
        writer.write_step(0.01 * static_cast<double>(s), x, v, r, id, species);
    }
    const std::string text = read_text(dir() / "particles.xmf");
    static const std::regex topology(
        R"re(<Topology TopologyType="Polyvertex" NumberOfElements="(\d+)" NodesPerElement="1"/>)re");
    const auto topologies = all_matches(text, topology);
    ASSERT_EQ(topologies.size(), 3u);
    for (std::size_t s = 0; s < counts.size(); ++s) EXPECT_EQ(std::stoul(topologies[s][1].str()), counts[s]);
    EXPECT_EQ(all_matches(text, std::regex(R"(GeometryType="XYZ")")).size(), 3u);
    for (const char* name : {"radius", "velocity", "id", "species"})
        EXPECT_EQ(all_matches(text, std::regex(fmt::format(R"(Attribute Name="{}"[^>]*Center="Node")", name)))
                      .size(),
                  3u)
            << name;
    EXPECT_EQ(check_hdf_references(dir() / "particles.xmf"), 3u * 5u);

    const auto h5 = Hdf5File::open_read(dir() / "particles.h5");
    EXPECT_EQ(h5.shape("/step_000001/x"), (Shape{5, 3}));
    EXPECT_EQ(h5.read_integers("/step_000001/id").values,
              (std::vector<std::int64_t>{100, 101, 102, 103, 104}));
    EXPECT_EQ(h5.units("/step_000001/v"), "m/s");
    EXPECT_EQ(h5.integer_attribute("/step_000002", "count"), 1);

    const std::vector<double> three(3), one(1);
    const std::vector<std::int64_t> ids(1);
    const std::vector<std::int32_t> sp(2);  // wrong length
    EXPECT_THROW(writer.write_step(1.0, three, three, one, ids, sp), std::invalid_argument);
    EXPECT_EQ(writer.steps(), 3u);
}

TEST_F(XdmfTest, ResumeDropsLaterStepsAndContinues) {
    const auto grid = small_grid();
    std::vector<double> phi(grid.cell_count()), u(3 * grid.cell_count());
    {
        FieldSeriesWriter w(dir(), grid);
        ParticleSeriesWriter p(dir());
        for (int s = 0; s < 4; ++s) {
            std::fill(phi.begin(), phi.end(), 0.1 * s);
            w.write_step(1.0 * s, {{"phi_s", {phi, 1, "1"}}, {"u", {u, 3, "m/s"}}});
            const std::size_t n = static_cast<std::size_t>(s + 1);
            const std::vector<double> x(3 * n), r(n, 1e-3);
            const std::vector<std::int64_t> id(n);
            const std::vector<std::int32_t> sp(n);
            p.write_step(1.0 * s, x, x, r, id, sp);
        }
    }
    // The checkpoint was at t = 1.5: steps 0 and 1 stay, 2 and 3 are written again.
    auto w = FieldSeriesWriter::resume(dir(), grid, 1.5);
    auto p = ParticleSeriesWriter::resume(dir(), 1.5);
    EXPECT_EQ(w.steps(), 2u);
    EXPECT_EQ(p.steps(), 2u);
    EXPECT_EQ(check_hdf_references(w.xmf_path()), 2u * 5u);
    EXPECT_EQ(check_hdf_references(p.xmf_path()), 2u * 5u);
    const std::string text = read_text(w.xmf_path());
    EXPECT_NE(text.find(R"(AttributeType="Vector")"), std::string::npos);
    EXPECT_EQ(text.find("step_000002"), std::string::npos);
    std::fill(phi.begin(), phi.end(), 9.0);
    w.write_step(2.0, {{"phi_s", {phi, 1, "1"}}, {"u", {u, 3, "m/s"}}});
    EXPECT_EQ(w.steps(), 3u);
    EXPECT_EQ(check_hdf_references(w.xmf_path()), 3u * 5u);
    {
        const auto h5 = Hdf5File::open_read(w.h5_path());
        EXPECT_EQ(h5.read_reals("/step_000002/phi_s").values, phi);
        EXPECT_EQ(h5.real_attribute("/step_000001", "time"), 1.0);
        EXPECT_FALSE(h5.exists("/step_000003"));
        EXPECT_FALSE(Hdf5File::open_read(p.h5_path()).exists("/step_000002"));
    }
    RectilinearGrid other = grid;
    other.x_nodes.back() = 2.0;
    EXPECT_THROW(FieldSeriesWriter::resume(dir(), other, 1.5), InputError);
    EXPECT_THROW(ParticleSeriesWriter::resume(dir() / "nowhere", 1.5), InputError);
}

// A small deterministic sample for tests/core/paraview_open_check.py, which runs this test with
// MLF_XDMF_SAMPLE_DIR set and opens the files with ParaView; without the variable it writes to
// the scratch folder and checks the references like the tests above.
TEST_F(XdmfTest, ParaViewSample) {
    const char* env = std::getenv("MLF_XDMF_SAMPLE_DIR");
    const std::filesystem::path out = env ? std::filesystem::path(env) : dir();
    const auto grid = small_grid();
    const std::size_t cells = grid.cell_count();
    FieldSeriesWriter fields(out, grid);
    ParticleSeriesWriter particles(out);
    const std::vector<std::size_t> counts{3, 5, 0, 2};
    for (std::size_t s = 0; s < counts.size(); ++s) {
        // phi_s = 0.125 + (cell index in C order) / 64 + s, exact in binary (so FMA contraction
        // cannot change it); u = (cell, -cell, s).
        std::vector<double> phi(cells), u(3 * cells);
        for (std::size_t c = 0; c < cells; ++c) {
            phi[c] = 0.125 + static_cast<double>(c) / 64.0 + static_cast<double>(s);
            u[3 * c] = static_cast<double>(c);
            u[3 * c + 1] = -static_cast<double>(c);
            u[3 * c + 2] = static_cast<double>(s);
        }
        fields.write_step(0.25 * static_cast<double>(s), {{"phi_s", {phi, 1, "1"}}, {"u", {u, 3, "m/s"}}});
        // particle i of step s: x = (0.1 i, 0.2, 0.01 s), v = (i, 0, -s), r = 1e-3 (i + 1), id = 10 s + i.
        const std::size_t n = counts[s];
        std::vector<double> x(3 * n), v(3 * n), r(n);
        std::vector<std::int64_t> id(n);
        std::vector<std::int32_t> species(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double di = static_cast<double>(i);
            x[3 * i] = 0.1 * di;
            x[3 * i + 1] = 0.2;
            x[3 * i + 2] = 0.01 * static_cast<double>(s);
            v[3 * i] = di;
            v[3 * i + 2] = -static_cast<double>(s);
            r[i] = 1e-3 * (di + 1);
            id[i] = static_cast<std::int64_t>(10 * s + i);
            species[i] = static_cast<std::int32_t>(i % 2);
        }
        particles.write_step(0.25 * static_cast<double>(s), x, v, r, id, species);
    }
    EXPECT_EQ(check_hdf_references(fields.xmf_path()), counts.size() * 5);
    EXPECT_EQ(check_hdf_references(particles.xmf_path()), counts.size() * 5);
}

}  // namespace
}  // namespace mlf
