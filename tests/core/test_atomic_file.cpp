#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "tests/core/scratch_dir.hpp"

namespace mlf {
namespace {

using AtomicFileTest = test::ScratchDir;

std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::size_t entries(const std::filesystem::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
}

TEST_F(AtomicFileTest, WritesContentAndCreatesFolders) {
    const auto target = dir() / "a" / "b" / "out.txt";
    write_file_atomic(target, "hello\n");
    EXPECT_EQ(read_text(target), "hello\n");
    EXPECT_EQ(entries(target.parent_path()), 1u);
    write_file_atomic(target, "replaced\n");
    EXPECT_EQ(read_text(target), "replaced\n");
    EXPECT_EQ(entries(target.parent_path()), 1u);
}

TEST_F(AtomicFileTest, ExceptionInWriterLeavesNoTargetAndNoTemporary) {
    const auto target = dir() / "result.csv";
    std::filesystem::path seen_tmp;
    EXPECT_THROW(write_atomic(target,
                              [&](const std::filesystem::path& tmp) {
                                  seen_tmp = tmp;
                                  std::ofstream(tmp) << "half a table";
                                  throw std::runtime_error("interrupted");
                              }),
                 std::runtime_error);
    EXPECT_EQ(seen_tmp, temporary_path_for(target));
    EXPECT_EQ(seen_tmp.parent_path(), target.parent_path());  // same folder: rename stays atomic
    EXPECT_FALSE(std::filesystem::exists(target));
    EXPECT_FALSE(std::filesystem::exists(seen_tmp));
    EXPECT_EQ(entries(dir()), 0u);
}

TEST_F(AtomicFileTest, FailedRewriteKeepsThePreviousVersion) {
    const auto target = dir() / "manifest.json";
    write_file_atomic(target, "{\"v\": 1}\n");
    EXPECT_THROW(write_atomic(target,
                              [](const std::filesystem::path& tmp) {
                                  std::ofstream(tmp) << "{\"v\": ";
                                  throw std::runtime_error("crash");
                              }),
                 std::runtime_error);
    EXPECT_EQ(read_text(target), "{\"v\": 1}\n");
    EXPECT_EQ(entries(dir()), 1u);
}

}  // namespace
}  // namespace mlf
