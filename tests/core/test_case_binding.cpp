// Keys declared once: one binding gives the schema (types, defaults from the struct's initialisers,
// ranges, choices from the enum's names) and the read into the struct, for nested tables, keys of
// member structs and arrays of tables; renamed keys are refused naming the new key.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "core/case_binding.hpp"
#include "core/errors.hpp"

namespace {

enum class Wall { NoSlip, FreeSlip };
const mlf::EnumNames<Wall>& wall_names() {
    static const mlf::EnumNames<Wall> names{{"no_slip", Wall::NoSlip}, {"free_slip", Wall::FreeSlip}};
    return names;
}

struct Gas {
    double density = 1.2;
    double viscosity = 1.8e-5;
};
struct Jet {
    double x = 0.0;
    double velocity = 10.0;
};
struct Scene {
    std::array<double, 3> box{0.1, 0.01, 0.3};
    std::array<int, 3> cells{10, 1, 30};
    long count = 100;
    std::uint64_t seed = 1;
    bool convection = true;
    std::string drag = "koch_hill";
    std::string closures;  // optional: empty when absent
    std::vector<double> ramp;
    std::vector<std::string> laws{"a", "b"};
    Wall wall = Wall::NoSlip;
    Gas gas;
    double background_velocity = 0.0;
    std::vector<Jet> jets;
};

const mlf::TableBinding<Scene>& scene_binding() {
    static const mlf::TableBinding<Scene> b = [] {
        mlf::TableBinding<Scene> b("scene", "a test scene");
        b.key("box", &Scene::box, "box").units("m").min(0.0, false);
        b.key("cells", &Scene::cells, "cells").min(1);
        b.key("count", &Scene::count, "particles").min(1).max(1000);
        b.key("seed", &Scene::seed, "seed").min(0);
        b.key("convection", &Scene::convection, "gas convection");
        b.key("drag", &Scene::drag, "drag law").choices({"koch_hill", "gidaspow"});
        b.key("closures", &Scene::closures, "closure file").optional();
        b.key("ramp", &Scene::ramp, "ramp velocities").units("m/s");
        b.key("laws", &Scene::laws, "laws").non_empty();
        b.renamed("n", "count");
        mlf::TableBinding<Scene>& gas = b.table("gas", "gas phase");
        auto& props = gas.within(&Scene::gas);
        props.key("gas_density", &Gas::density, "gas density").units("kg/m^3").min(0.0, false);
        props.key("gas_viscosity", [](Gas& g) -> double& { return g.viscosity; }, "gas viscosity").min(0.0, false);
        gas.key("background_velocity", &Scene::background_velocity, "inflow").min(0.0);
        gas.choice("wall", &Scene::wall, wall_names(), "side walls");
        gas.renamed("rho", "gas_density");
        auto& jet = b.table_list("jets", &Scene::jets, "jets");
        jet.key("x", &Jet::x, "centre").required();
        jet.key("velocity", &Jet::velocity, "velocity").min(0.0);
        return b;
    }();
    return b;
}

mlf::CaseSchema schema() {
    mlf::CaseSchema s;
    s.add(scene_binding().spec());
    return s;
}

Scene read(const std::string& text) {
    const auto c = mlf::parse_case(text, "case.toml", schema());
    return scene_binding().read(c.root.table("scene"));
}

std::string error_of(const std::string& text) {
    try {
        read(text);
    } catch (const mlf::InputError& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(CaseBinding, DefaultsAreTheStructsInitialisers) {
    const Scene s = read("[scene]\n");
    const Scene d;
    EXPECT_EQ(s.box, d.box);
    EXPECT_EQ(s.cells, d.cells);
    EXPECT_EQ(s.count, d.count);
    EXPECT_EQ(s.drag, d.drag);
    EXPECT_EQ(s.laws, d.laws);
    EXPECT_EQ(s.wall, Wall::NoSlip);
    EXPECT_DOUBLE_EQ(s.gas.density, 1.2);
    EXPECT_TRUE(s.closures.empty());
    EXPECT_TRUE(s.jets.empty());
    // The schema carries the defaults, so `mlf check` prints them.
    const auto c = mlf::parse_case("[scene]\n", "case.toml", schema());
    EXPECT_TRUE(contains(mlf::to_toml(c.root), "count = 100")) << mlf::to_toml(c.root);
    EXPECT_TRUE(contains(mlf::to_toml(c.root), "wall = \"no_slip\"")) << mlf::to_toml(c.root);
    EXPECT_FALSE(c.root.table("scene").has("closures"));
}

TEST(CaseBinding, ValuesReachTheirMembers) {
    const Scene s = read(
        "[scene]\nbox = [0.2, 0.02, 0.4]\ncells = [20, 2, 40]\ncount = 7\nseed = 3\nconvection = false\n"
        "drag = \"gidaspow\"\nclosures = \"c.toml\"\nramp = [0.1, 0.2]\nlaws = [\"x\"]\n"
        "[scene.gas]\ngas_density = 1.0\ngas_viscosity = 2e-5\nbackground_velocity = 0.5\nwall = \"free_slip\"\n"
        "[[scene.jets]]\nx = 0.05\n[[scene.jets]]\nx = 0.07\nvelocity = 3\n");
    EXPECT_EQ(s.box, (std::array<double, 3>{0.2, 0.02, 0.4}));
    EXPECT_EQ(s.cells, (std::array<int, 3>{20, 2, 40}));
    EXPECT_EQ(s.count, 7);
    EXPECT_EQ(s.seed, 3u);
    EXPECT_FALSE(s.convection);
    EXPECT_EQ(s.drag, "gidaspow");
    EXPECT_EQ(s.closures, "c.toml");
    EXPECT_EQ(s.ramp, (std::vector<double>{0.1, 0.2}));
    EXPECT_EQ(s.laws, (std::vector<std::string>{"x"}));
    EXPECT_DOUBLE_EQ(s.gas.density, 1.0);
    EXPECT_DOUBLE_EQ(s.gas.viscosity, 2e-5);
    EXPECT_DOUBLE_EQ(s.background_velocity, 0.5);
    EXPECT_EQ(s.wall, Wall::FreeSlip);
    ASSERT_EQ(s.jets.size(), 2u);
    EXPECT_DOUBLE_EQ(s.jets[0].x, 0.05);
    EXPECT_DOUBLE_EQ(s.jets[0].velocity, 10.0);
    EXPECT_DOUBLE_EQ(s.jets[1].velocity, 3.0);
}

TEST(CaseBinding, BadValuesNameFileLineAndKey) {
    const std::string e = error_of("[scene]\ncount = 5000\ncells = [1, 2]\n[scene.gas]\nwall = \"free_slp\"\n[[scene.jets]]\nvelocity = 1\n");
    EXPECT_TRUE(contains(e, "case.toml:2: 'scene.count': value 5000 is outside the allowed range [1, 1000]")) << e;
    EXPECT_TRUE(contains(e, "case.toml:3: 'scene.cells': needs 3 values, not 2")) << e;
    EXPECT_TRUE(contains(e, "case.toml:5: 'scene.gas.wall': 'free_slp' is not one of no_slip, free_slip (did you mean 'free_slip'?)")) << e;
    EXPECT_TRUE(contains(e, "'scene.jets[0].x': required key is missing")) << e;
    EXPECT_TRUE(contains(error_of("[scene]\ncont = 3\n"), "case.toml:2: 'scene.cont': unknown key (did you mean 'count'?)"));
}

TEST(CaseBinding, RenamedKeysNameTheNewKey) {
    const std::string e = error_of("[scene]\nn = 3\n[scene.gas]\nrho = 1.0\n");
    EXPECT_TRUE(contains(e, "case.toml:2: 'scene.n': [scene] n was renamed to [scene] count")) << e;
    EXPECT_TRUE(contains(e, "case.toml:4: 'scene.gas.rho': [scene.gas] rho was renamed to [scene.gas] gas_density")) << e;
}

TEST(CaseBinding, EnumNamesResolveBothWays) {
    EXPECT_EQ(mlf::value_of(wall_names(), "free_slip", "wall"), Wall::FreeSlip);
    EXPECT_EQ(mlf::name_of(wall_names(), Wall::NoSlip), "no_slip");
    EXPECT_THROW(mlf::value_of(wall_names(), "slip", "wall"), mlf::InputError);
}

}  // namespace
