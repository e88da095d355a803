#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "tests/core/scratch_dir.hpp"

namespace mlf {
namespace {

using CsvTest = test::ScratchDir;

std::string input_error(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

// Spreadsheet exports start with a UTF-8 byte-order mark, invisible in an editor; it must not
// become part of the first column's name (a column 'phi' that is not found).
TEST_F(CsvTest, ByteOrderMarkIsNotPartOfTheFirstColumnName) {
    const CsvTable t = parse_csv("\xEF\xBB\xBFphi,re,F_d\n0.1,1,3\n", "bom.csv");
    ASSERT_EQ(t.columns.size(), 3u);
    EXPECT_EQ(t.columns[0], "phi");
    EXPECT_EQ(t.rows.at(0).at(0), "0.1");
}

TEST_F(CsvTest, RoundTripThroughFile) {
    CsvTable t;
    t.columns = {"phi", "re", "F_d"};
    t.add_row({0.1, 1.0, 1.0 / 3.0});
    t.add_row({0.4, 250.0, 12345.678901234});
    t.add_row({0.55, 1e-3, -2.5e-7});
    const auto file = dir() / "sub" / "table.csv";
    write_csv(file, t);
    const auto back = read_csv(file);
    EXPECT_EQ(back.columns, t.columns);
    ASSERT_EQ(back.rows.size(), 3u);
    const std::vector<double> fd{1.0 / 3.0, 12345.678901234, -2.5e-7};
    const auto got = back.numbers("F_d", file.string());
    for (std::size_t i = 0; i < fd.size(); ++i)
        EXPECT_NEAR(got[i], fd[i], 1e-9 * std::abs(fd[i])) << i;  // written with 10 significant digits
    EXPECT_EQ(back.numbers("re"), (std::vector<double>{1.0, 250.0, 1e-3}));
    EXPECT_TRUE(back.has_column("phi"));
    EXPECT_FALSE(back.has_column("Phi"));
}

TEST_F(CsvTest, BadCellNamesSourceRowAndColumn) {
    const std::string text = "# comment line\nphi,re,F_d\n0.1,1,10.5\n0.2,1,oops\n";
    const auto t = parse_csv(text, "drag.csv");
    const std::string msg = input_error([&] { t.numbers("F_d", "drag.csv"); });
    EXPECT_NE(msg.find("drag.csv"), std::string::npos) << msg;
    EXPECT_NE(msg.find("row 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'F_d'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("oops"), std::string::npos) << msg;
    EXPECT_EQ(t.numbers("phi"), (std::vector<double>{0.1, 0.2}));
    EXPECT_NE(
        input_error([&] { parse_csv("a,b\n1,2\ninf,3\n", "x.csv").numbers("a", "x.csv"); }).find("row 2"),
        std::string::npos);  // not finite
}

TEST_F(CsvTest, ShapeErrorsAndMissingColumns) {
    const std::string ragged = input_error([] { parse_csv("a,b\n1,2\n3\n", "r.csv"); });
    EXPECT_NE(ragged.find("r.csv"), std::string::npos) << ragged;
    EXPECT_NE(ragged.find("line 3"), std::string::npos) << ragged;
    EXPECT_THROW(parse_csv("\n# only a comment\n", "e.csv"), InputError);
    const auto t = parse_csv("phi,re\n0.1,2\n", "t.csv");
    const std::string missing = input_error([&] { t.numbers("ree"); });
    EXPECT_NE(missing.find("did you mean 're'"), std::string::npos) << missing;
    EXPECT_NE(input_error([&] { read_csv(dir() / "absent.csv"); }).find("absent.csv"), std::string::npos);
}

}  // namespace
}  // namespace mlf
