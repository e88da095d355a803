// Cost of one F_d(φ, Re) evaluation of every drag law, as a hot loop sees it: the law resolved
// once, then called on its concrete type through DragLaw::visit (closures/drag_law.hpp). Each
// iteration evaluates one (φ, Re) pair from a cycle of 256 over φ 0.05–0.6, Re 0.5–500, so the
// time per iteration is the cost of one evaluation. Fitted laws are timed too: fitted_bvk_like
// (a built-in form at its published coefficients, LAW.toml written to a temporary folder) and
// fitted_expression (the same law as a muparser expression), and fitted_bvk_like_joined (the
// built-in form on a 6 x 6 table φ 0.1–0.6 × Re 1–300, joined to BVK outside its hull: the cost
// of the distance to the hull and, in the band and beyond, of the outer law).
//
//   build/bench/closures/bench_drag_laws --benchmark_out=cases/data/drag_law_bench.json --benchmark_out_format=json
// `mlf drag compare --bench FILE` reads that JSON for the chart of cost against deviation from data.
#include <cmath>
#include <filesystem>
#include <vector>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "closures/drag_law.hpp"

namespace {

struct Points {
    std::vector<double> phi, re;
    Points() {
        for (int i = 0; i < 256; ++i) {
            phi.push_back(0.05 + 0.55 * ((i * 37) % 256) / 255.0);
            re.push_back(0.5 * std::pow(1000.0, ((i * 101) % 256) / 255.0));
        }
    }
};

void bench_law(benchmark::State& state, const mlf::DragLaw& law) {
    static const Points pts;
    law.visit([&](const auto& l) {
        std::size_t i = 0;
        for (auto _ : state) {
            benchmark::DoNotOptimize(l.F_d(pts.phi[i], pts.re[i]));
            i = (i + 1) & 255;
        }
    });
    state.SetItemsProcessed(state.iterations());
}

std::filesystem::path write_fitted(const std::string& form, bool joined = false) {
    mlf::drag::FittedLawSpec s;
    const mlf::drag::DragFormVariant bvk = mlf::drag::BvkLike{};
    for (const auto& p : mlf::drag::form_parameters(bvk)) {
        s.names.emplace_back(p.name);
        s.values.push_back(p.published);
    }
    if (form == "expression") {
        s.form = "expression";
        s.expression = "a_carman*phi/(1-phi)^2 + (1-phi)^2*(1+b_sqrt*sqrt(phi)) + c_inertia*re/(24*(1-phi)^2)*"
                       "(1/(1-phi) + d_phi*phi*(1-phi) + e_re*re^(-p_re))/(1 + 10^(h_phi*phi)*re^(-(1+k_phi*phi)/2))";
    } else {
        s.form = form;
    }
    s.phi_min = 0.1, s.phi_max = 0.6, s.re_min = 0, s.re_max = 1000;
    if (joined) {
        for (double phi : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6})
            for (double re : {1.0, 3.0, 10.0, 30.0, 100.0, 300.0}) s.span_phi.push_back(phi), s.span_re.push_back(re);
        s.outside = "bvk";
    }
    const auto dir = std::filesystem::temp_directory_path() / ("mlf_bench_drag_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto file = dir / (form + (joined ? "_joined" : "") + ".toml");
    mlf::drag::write_fitted_law(file, s, "bench_drag_laws: BVK at its published coefficients");
    return file;
}

}  // namespace

int main(int argc, char** argv) {
    static std::vector<mlf::DragLaw> laws;
    std::vector<std::string> names;
    for (const auto& name : mlf::drag_registry().names()) {
        laws.push_back(mlf::make_drag_law(name));
        names.push_back(name);
    }
    const auto f1 = write_fitted("bvk_like"), f2 = write_fitted("expression");
    laws.push_back(mlf::make_drag_law("fitted:" + f1.string()));
    names.push_back("fitted_bvk_like");
    laws.push_back(mlf::make_drag_law("fitted:" + f2.string()));
    names.push_back("fitted_expression");
    laws.push_back(mlf::make_drag_law("fitted:" + write_fitted("bvk_like", true).string()));
    names.push_back("fitted_bvk_like_joined");
    std::filesystem::remove_all(f1.parent_path());
    for (std::size_t i = 0; i < laws.size(); ++i)
        benchmark::RegisterBenchmark(("BM_drag_law/" + names[i]).c_str(),
                                     [i](benchmark::State& st) { bench_law(st, laws[i]); });
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
