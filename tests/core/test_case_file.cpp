// Strict case files: unknown keys with suggestions, wrong types, ranges, missing keys, defaults,
// all reported with file and line before any work starts.
#include <gtest/gtest.h>

#include "core/case_file.hpp"
#include "core/errors.hpp"
#include "core/strings.hpp"

namespace {

mlf::CaseSchema make_schema() {
    mlf::CaseSchema schema;
    auto& lbm = schema.table("lbm", "drag on fixed arrays");
    lbm.key("phi", mlf::ValueType::Real, "solid fraction").required().min(0.0, false).max(1.0, false);
    lbm.key("re", mlf::ValueType::Real, "Reynolds number").default_value(0.0).min(0.0);
    lbm.key("resolution", mlf::ValueType::Integer, "cells per diameter").default_value(std::int64_t{16}).min(4);
    lbm.key("collision", mlf::ValueType::String, "collision operator").default_value(std::string("trt")).choices({"trt", "bgk", "mrt"});
    lbm.key("arrays", mlf::ValueType::StringList, "array kinds").default_value(std::vector<std::string>{"sc"});
    auto& sub = lbm.table("controller", "Re controller");
    sub.key("gain", mlf::ValueType::Real, "gain").default_value(0.5).min(0.0);
    auto& jets = lbm.table_list("jets", "jets");
    jets.key("x", mlf::ValueType::Real, "position").required();
    jets.key("velocity", mlf::ValueType::Real, "velocity").default_value(10.0);
    lbm.table("coefficients", "free model coefficients").open();
    return schema;
}

std::string error_of(const std::string& text) {
    try {
        mlf::parse_case(text, "case.toml", make_schema());
    } catch (const mlf::InputError& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(CaseFile, DefaultsAreFilledIn) {
    const auto c = mlf::parse_case("[lbm]\nphi = 0.3\n", "case.toml", make_schema());
    const auto& lbm = c.root.table("lbm");
    EXPECT_DOUBLE_EQ(lbm.real("phi"), 0.3);
    EXPECT_DOUBLE_EQ(lbm.real("re"), 0.0);
    EXPECT_EQ(lbm.integer("resolution"), 16);
    EXPECT_EQ(lbm.string("collision"), "trt");
    EXPECT_DOUBLE_EQ(lbm.table("controller").real("gain"), 0.5);
    EXPECT_EQ(lbm.line("phi"), 2);
    EXPECT_EQ(lbm.line("re"), 0);
    // The resolved case prints back as TOML with every default, and parses again to the same case.
    const std::string text = mlf::to_toml(c.root);
    EXPECT_TRUE(contains(text, "resolution = 16")) << text;
    const auto again = mlf::parse_case(text, "resolved.toml", make_schema());
    EXPECT_EQ(mlf::to_toml(again.root), text);
}

TEST(CaseFile, IntegerIsAcceptedWhereANumberIsExpected) {
    const auto c = mlf::parse_case("[lbm]\nphi = 0.3\nre = 10\n", "case.toml", make_schema());
    EXPECT_DOUBLE_EQ(c.root.table("lbm").real("re"), 10.0);
}

TEST(CaseFile, MisspeltKeyNamesFileLineAndSuggestion) {
    const auto e = error_of("[lbm]\nphi = 0.3\nresolutoin = 16\n");
    EXPECT_TRUE(contains(e, "case.toml:3")) << e;
    EXPECT_TRUE(contains(e, "lbm.resolutoin")) << e;
    EXPECT_TRUE(contains(e, "did you mean 'resolution'")) << e;
}

TEST(CaseFile, MisspeltTableIsReported) {
    const auto e = error_of("[lbn]\nphi = 0.3\n");
    EXPECT_TRUE(contains(e, "did you mean 'lbm'")) << e;
}

TEST(CaseFile, WrongTypeOutOfRangeMissingAndBadChoiceAreAllReported) {
    const auto e = error_of("[lbm]\nresolution = 2.5\nre = -1\ncollision = \"trtt\"\n[[lbm.jets]]\nvelocity = 3\n");
    EXPECT_TRUE(contains(e, "5 problems")) << e;
    EXPECT_TRUE(contains(e, "case.toml:2: 'lbm.resolution': must be an integer")) << e;
    EXPECT_TRUE(contains(e, "case.toml:3: 'lbm.re': value -1 is outside the allowed range")) << e;
    EXPECT_TRUE(contains(e, "'lbm.phi': required key is missing")) << e;
    EXPECT_TRUE(contains(e, "did you mean 'trt'")) << e;
    EXPECT_TRUE(contains(e, "'lbm.jets[0].x': required key is missing")) << e;
}

TEST(CaseFile, ExclusiveBoundsAndNonFiniteValues) {
    EXPECT_TRUE(contains(error_of("[lbm]\nphi = 1.0\n"), "outside the allowed range (0, 1)"));
    EXPECT_TRUE(contains(error_of("[lbm]\nphi = nan\n"), "not finite"));
}

TEST(CaseFile, InvalidTomlGivesLine) {
    const auto e = error_of("[lbm]\nphi = = 0.3\n");
    EXPECT_TRUE(contains(e, "case.toml:2")) << e;
    EXPECT_TRUE(contains(e, "not valid TOML")) << e;
}

TEST(CaseFile, OpenTablesAndTableListsKeepTheirContent) {
    const auto c = mlf::parse_case(
        "[lbm]\nphi = 0.3\n[lbm.coefficients]\na = 2\nb = 0.5\n[[lbm.jets]]\nx = 0.1\n[[lbm.jets]]\nx = 0.2\nvelocity = 4\n",
        "case.toml", make_schema());
    const auto& lbm = c.root.table("lbm");
    EXPECT_DOUBLE_EQ(lbm.table("coefficients").real("a"), 2.0);
    ASSERT_EQ(lbm.table_list("jets").size(), 2u);
    EXPECT_DOUBLE_EQ(lbm.table_list("jets")[0].real("velocity"), 10.0);
    EXPECT_DOUBLE_EQ(lbm.table_list("jets")[1].real("velocity"), 4.0);
}

TEST(CaseFile, MissingFileIsInputError) {
    EXPECT_THROW(mlf::read_case("/nonexistent/case.toml", make_schema()), mlf::InputError);
}

TEST(Strings, EditDistanceAndSuggestions) {
    EXPECT_EQ(mlf::edit_distance("kitten", "sitting"), 3u);
    EXPECT_EQ(mlf::edit_distance("resolutoin", "resolution"), 1u);  // one transposition
    const auto near = mlf::nearest_names("ergn", {"ergun", "wen_yu", "bvk"});
    ASSERT_FALSE(near.empty());
    EXPECT_EQ(near.front(), "ergun");
    EXPECT_TRUE(mlf::nearest_names("zzzzzz", {"ergun", "bvk"}).empty());
    EXPECT_EQ(mlf::split(" a, b ,,c", ','), (std::vector<std::string>{"a", "b", "c"}));
}

}  // namespace
