// mlf piv RUN_DIR: virtual PIV and DIA of a DPM run folder (piv/piv_run.hpp), with the charts of
// workflows/plots/piv.py.
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "piv/piv_run.hpp"
#include "workflows/cli.hpp"
#include "workflows/plotting.hpp"

namespace mlf::cli {

void add_piv_commands(CLI::App& app) {
    struct Args {
        std::string run, out;
        piv::PivOptions o;
        double chart_time = -1.0;
        bool no_plot = false, json = false;
    };
    auto a = std::make_shared<Args>();
    auto* c = app.add_subcommand("piv", "Virtual PIV and DIA of a DPM run: camera images of the front wall, "
                                        "velocity by cross-correlation, solids fraction and bubbles by intensity");
    c->add_option("run", a->run, "DPM run folder (holds particles.h5 and fields.h5)")->required();
    c->add_option("--out", a->out, "Output folder (default RUN/piv)");
    c->add_option("--ia", a->o.ia, "Interrogation area [px]");
    c->add_option("--overlap", a->o.overlap, "Overlap of neighbouring areas, 0..1");
    c->add_option("--pixel", a->o.camera.pixel, "Pixel size [m/px]");
    c->add_option("--depth", a->o.camera.depth, "Front layer: particle centres within this distance of y = 0 [m] (0: one diameter)");
    c->add_option("--shade", a->o.camera.shade, "Brightness of the particles behind the front layer, 0..1");
    c->add_option("--edge", a->o.camera.edge, "Edge width of a particle image [px]");
    c->add_option("--min-peak", a->o.min_peak, "Smallest normalised correlation peak of a valid vector");
    c->add_option("--min-fill", a->o.min_fill, "Smallest non-dark pixel fraction of a valid vector");
    c->add_option("--median", a->o.median_threshold, "Normalised median test threshold (0: off)");
    c->add_option("--bright", a->o.classes.bright, "DIA bright-pixel threshold, 0..1");
    c->add_option("--shaded", a->o.classes.shaded, "DIA shaded-pixel threshold, 0..1");
    c->add_option("--bubble-threshold", a->o.bubble_threshold, "Void fraction above which an area is bubble");
    c->add_option("--from", a->o.from, "First frame time [s]");
    c->add_option("--to", a->o.to, "Last frame time [s]");
    c->add_option("--every", a->o.every, "Analyse every n-th frame pair");
    c->add_option("--image-every", a->o.image_every, "Keep the image of every n-th analysed pair (0: none)");
    c->add_option("--chart-time", a->chart_time, "Time of the snapshot chart [s] (default: the middle pair)");
    c->add_flag("--no-plot", a->no_plot, "Skip the charts");
    c->add_flag("--json", a->json, "Print one JSON object (the content of piv.json)");
    c->callback([a] {
        const std::filesystem::path out = a->out.empty() ? std::filesystem::path(a->run) / "piv" : std::filesystem::path(a->out);
        const piv::PivTotals t = piv::run_piv(a->run, out, a->o);
        if (!a->no_plot) run_plot_script("piv.py", a->chart_time >= 0.0 ? std::vector<std::string>{out.string(), fmt::format("{}", a->chart_time)}
                                                                        : std::vector<std::string>{out.string()});
        if (a->json) {
            std::ifstream in(out / "piv.json");
            std::cout << nlohmann::json::parse(in).dump() << "\n";
            return;
        }
        std::cout << fmt::format("piv: {} pairs, {} valid vectors; against the DPM's front-layer velocity: RMS error "
                                 "{:.4g} m/s over {} areas (RMS DPM speed {:.4g} m/s)\n"
                                 "piv: DIA calibration eps_Br = {:.3f}, eps_Sh = {:.3f}, RMS eps_s {:.3f}; "
                                 "bubble diameter RMS {:.3g} relative to the DPM over {} pairs\n",
                                 t.pairs, t.vectors, t.rms_error, t.compared, t.rms_reference,
                                 t.calibration.eps_bright, t.calibration.eps_shaded, t.calibration.rms,
                                 t.bubble_rms_relative, t.bubble_pairs);
        if (!a->no_plot)
            for (const char* png : {"piv_fig5.png", "piv_fig6.png", "piv_series.png"})
                if (std::filesystem::exists(out / png)) std::cout << "piv: chart " << (out / png).string() << "\n";
    });
}

}  // namespace mlf::cli
