#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "tests/core/scratch_dir.hpp"

namespace mlf {
namespace {

using Hdf5Test = test::ScratchDir;

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Values that a lossy path (text, float, rounding) would change.
std::vector<double> awkward_values(std::size_t n) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = std::sin(1.0 + static_cast<double>(i)) / 3.0 * std::pow(10.0, i % 7);
    v[0] = -0.0;
    v[1] = std::numeric_limits<double>::denorm_min();
    v[2] = std::numeric_limits<double>::max();
    v[3] = 1.0 / 3.0;
    return v;
}

std::string message_of(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

TEST_F(Hdf5Test, Rank4RealsRoundTripBitIdenticalWithUnits) {
    const auto file = dir() / "a.h5";
    const Shape shape{2, 3, 4, 3};  // [z][y][x][comp]
    const auto values = awkward_values(2 * 3 * 4 * 3);
    {
        auto h5 = Hdf5File::create(file);
        h5.write("/step_000000/u", values, shape, "m/s");
        h5.close();
    }
    const auto h5 = Hdf5File::open_read(file);
    const auto back = h5.read_reals("/step_000000/u");
    EXPECT_EQ(back.shape, shape);
    EXPECT_TRUE(bit_identical(back.values, values));
    EXPECT_EQ(back.units, "m/s");
    EXPECT_EQ(h5.units("step_000000/u"), "m/s");  // leading slash optional
    EXPECT_EQ(h5.shape("/step_000000/u"), shape);
    EXPECT_TRUE(std::signbit(back.values[0]));
}

TEST_F(Hdf5Test, IntegersAndScalarsRoundTrip) {
    const auto file = dir() / "i.h5";
    const std::vector<std::int64_t> big{std::numeric_limits<std::int64_t>::min(), -1, 0, 1,
                                        std::numeric_limits<std::int64_t>::max(), 42};
    const std::vector<std::int32_t> small{7, -7, std::numeric_limits<std::int32_t>::max()};
    const double scalar = 0.1;
    {
        auto h5 = Hdf5File::create(file);
        h5.write("ids", big, {2, 3}, "1");
        h5.write("/deep/nested/group/species", small, {3}, "1");
        h5.write("g", std::span<const double>(&scalar, 1), {}, "m/s^2");
    }
    const auto h5 = Hdf5File::open_read(file);
    const auto ids = h5.read_integers("/ids");
    EXPECT_EQ(ids.values, big);
    EXPECT_EQ(ids.shape, (Shape{2, 3}));
    const auto species = h5.read_integers("/deep/nested/group/species");
    EXPECT_EQ(species.values, std::vector<std::int64_t>(small.begin(), small.end()));
    const auto g = h5.read_reals("/g");
    EXPECT_TRUE(g.shape.empty());
    ASSERT_EQ(g.values.size(), 1u);
    EXPECT_EQ(g.values[0], scalar);
    EXPECT_EQ(g.units, "m/s^2");
    EXPECT_THROW(h5.read_integers("/g"), InputError);  // reals are not silently truncated
}

TEST_F(Hdf5Test, AttributesOnFileGroupAndDataset) {
    const auto file = dir() / "attr.h5";
    const std::vector<double> origin{0.5, -1.25, 1e-300};
    {
        auto h5 = Hdf5File::create(file);
        h5.create_group("/runs/first");
        h5.write("/runs/first/p", std::vector<double>{1, 2}, {2}, "Pa");
        h5.set_attribute("/", "case", "quickstart");
        h5.set_attribute("/runs/first", "dt", 1.0 / 3.0);
        h5.set_attribute("/runs/first", "steps", std::int64_t{123456789012});
        h5.set_attribute("/runs/first/p", "origin", std::span<const double>(origin));
        h5.set_attribute("/runs/first/p", "note", "first");
        h5.set_attribute("/runs/first/p", "note", "replaced");
    }
    const auto h5 = Hdf5File::open_read(file);
    EXPECT_EQ(h5.integer_attribute("/", "format_version"), kHdf5FormatVersion);
    EXPECT_EQ(h5.string_attribute("/", "producer").rfind("mlf ", 0), 0u);
    EXPECT_EQ(h5.string_attribute("/", "case"), "quickstart");
    EXPECT_EQ(h5.real_attribute("/runs/first", "dt"), 1.0 / 3.0);
    EXPECT_EQ(h5.integer_attribute("/runs/first", "steps"), 123456789012);
    EXPECT_EQ(h5.reals_attribute("/runs/first/p", "origin"), origin);
    EXPECT_EQ(h5.string_attribute("/runs/first/p", "note"), "replaced");
    EXPECT_TRUE(h5.has_attribute("/runs/first/p", "units"));
    EXPECT_FALSE(h5.has_attribute("/runs/first/p", "colour"));
    EXPECT_THROW(h5.string_attribute("/runs/first", "dt"), InputError);
    EXPECT_THROW(h5.real_attribute("/runs/first/p", "origin"), InputError);  // three values, not one
    const std::string msg = message_of([&] { h5.real_attribute("/runs/first", "dx"); });
    EXPECT_NE(msg.find("attr.h5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("dx"), std::string::npos) << msg;
}

TEST_F(Hdf5Test, GroupsByPathExistAndList) {
    auto h5 = Hdf5File::create(dir() / "g.h5");
    h5.create_group("a/b/c");
    h5.create_group("/a/b/c");  // existing: no error
    h5.write("/a/x", std::vector<double>{1}, {1}, "m");
    EXPECT_TRUE(h5.exists("/a/b/c"));
    EXPECT_TRUE(h5.exists("/a/x"));
    EXPECT_FALSE(h5.exists("/nope/deeper/still"));
    EXPECT_TRUE(h5.is_dataset("/a/x"));
    EXPECT_FALSE(h5.is_dataset("/a/b"));
    EXPECT_EQ(h5.list("/a"), (std::vector<std::string>{"b", "x"}));
    EXPECT_THROW(h5.create_group("/a/x"), std::runtime_error);
    EXPECT_THROW(h5.write("/a/x", std::vector<double>{2}, {1}, "m"),
                 std::runtime_error);  // no silent overwrite
}

TEST_F(Hdf5Test, WritesNeedUnitsAndMatchingShape) {
    auto h5 = Hdf5File::create(dir() / "w.h5");
    const std::vector<double> v{1, 2, 3, 4, 5, 6};
    EXPECT_THROW(h5.write("/v", v, {2, 3}, ""), std::invalid_argument);
    EXPECT_THROW(h5.write("/v", v, {2, 2}, "m"), std::invalid_argument);
    EXPECT_FALSE(h5.exists("/v"));
}

TEST_F(Hdf5Test, MissingDatasetNamesFileAndDatasetAndSuggests) {
    const auto file = dir() / "m.h5";
    {
        auto h5 = Hdf5File::create(file);
        h5.write("/step_000001/phi_s", std::vector<double>{0.1}, {1}, "1");
    }
    const auto h5 = Hdf5File::open_read(file);
    const std::string msg = message_of([&] { h5.read_reals("/step_000001/phi_z"); });
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("/step_000001/phi_z"), std::string::npos) << msg;
    EXPECT_NE(msg.find("phi_s"), std::string::npos) << msg;  // the suggestion
    const std::string deep = message_of([&] { h5.read_reals("/step_000009/rho"); });
    EXPECT_NE(deep.find("/step_000009/rho"), std::string::npos) << deep;
}

TEST_F(Hdf5Test, GarbageFileIsInputErrorNamingFileWithoutHdf5Noise) {
    const auto file = dir() / "garbage.h5";
    {
        std::ofstream out(file, std::ios::binary);
        for (int i = 0; i < 4096; ++i) out.put(static_cast<char>((i * 7919) % 251));
    }
    ::testing::internal::CaptureStderr();
    const std::string msg = message_of([&] { Hdf5File::open_read(file); });
    const std::string noise = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("not an HDF5 file"), std::string::npos) << msg;
    EXPECT_EQ(noise, "");  // H5::Exception::dontPrint() is in effect
    EXPECT_NE(message_of([&] { Hdf5File::open_read(dir() / "absent.h5"); }).find("absent.h5"),
              std::string::npos);
}

TEST_F(Hdf5Test, TruncatedFileIsInputErrorNamingFile) {
    const auto file = dir() / "truncated.h5";
    {
        auto h5 = Hdf5File::create(file);
        h5.write("/big", awkward_values(20000), {20000}, "m");
    }
    std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
    const std::string msg = message_of([&] {
        const auto h5 = Hdf5File::open_read(file);
        h5.read_reals("/big");
    });
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("damaged"), std::string::npos) << msg;
}

TEST_F(Hdf5Test, SeriesAppendScalarAndVectorRowsAndReopen) {
    const auto file = dir() / "series.h5";
    {
        auto h5 = Hdf5File::create(file);
        auto t = h5.create_series("/monitor/time", {}, "s", 2);
        auto f = h5.create_series("/monitor/force", {3}, "N", 2);
        for (int i = 0; i < 5; ++i) {
            t.append(0.1 * i);
            const std::vector<double> row{1.0 * i, -2.0 * i, 1.0 / (i + 1)};
            f.append(row);
        }
        EXPECT_EQ(t.size(), 5u);
        EXPECT_THROW(f.append(1.0), std::invalid_argument);
        EXPECT_THROW(f.append(std::vector<double>{1, 2}), std::invalid_argument);
    }
    {
        auto h5 = Hdf5File::open_read_write(file);
        auto t = h5.open_series("/monitor/time");
        EXPECT_EQ(t.size(), 5u);
        t.append(0.5);
        EXPECT_THROW(h5.open_series("/format_version_is_an_attribute"), InputError);
    }
    const auto h5 = Hdf5File::open_read(file);
    const auto t = h5.read_reals("/monitor/time");
    EXPECT_EQ(t.shape, (Shape{6}));
    for (int i = 0; i < 6; ++i) EXPECT_EQ(t.values[i], 0.1 * i);
    EXPECT_EQ(t.units, "s");
    const auto f = h5.read_reals("/monitor/force");
    EXPECT_EQ(f.shape, (Shape{5, 3}));
    EXPECT_EQ(f.units, "N");
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(f.values[3 * i + 0], 1.0 * i);
        EXPECT_EQ(f.values[3 * i + 1], -2.0 * i);
        EXPECT_EQ(f.values[3 * i + 2], 1.0 / (i + 1));
    }
}

TEST_F(Hdf5Test, AppendedRowsAreReadableWhileTheWriterIsStillOpen) {
    const auto file = dir() / "live.h5";
    auto h5 = Hdf5File::create(file);
    auto s = h5.create_series("/e", {}, "J");
    s.append(1.5);
    s.append(2.5);
    // A copy of the file as it is on disk now, as a crash would leave it.
    std::filesystem::copy_file(file, dir() / "snapshot.h5");
    EXPECT_EQ(Hdf5File::open_read(file).read_reals("/e").values,
              (std::vector<double>{1.5, 2.5}));  // in place
    const auto snap = Hdf5File::open_read(dir() / "snapshot.h5");
    EXPECT_EQ(snap.read_reals("/e").values, (std::vector<double>{1.5, 2.5}));
}

TEST_F(Hdf5Test, AtomicWholeFileWrite) {
    const auto target = dir() / "table.h5";
    write_hdf5_atomic(target, [](Hdf5File& h5) { h5.write("/x", std::vector<double>{3.0}, {1}, "m"); });
    EXPECT_EQ(Hdf5File::open_read(target).read_reals("/x").values, std::vector<double>{3.0});
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir())) ++entries;
    EXPECT_EQ(entries, 1u);  // no temporary left

    const auto failed = dir() / "failed.h5";
    EXPECT_THROW(write_hdf5_atomic(failed,
                                   [](Hdf5File& h5) {
                                       h5.write("/x", std::vector<double>{3.0}, {1}, "m");
                                       throw std::runtime_error("solver blew up");
                                   }),
                 std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(failed));
    entries = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir())) ++entries;
    EXPECT_EQ(entries, 1u);
}

}  // namespace
}  // namespace mlf
