#include "closures/ktgf/closure_file.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf::ktgf {

namespace {
constexpr std::int64_t kFormatVersion = 1;

std::string quoted(const std::string& s) {
    std::ostringstream out;
    out << toml::value<std::string>(s);
    return out.str();
}

struct Reader {
    std::string source;

    [[noreturn]] void fail(const toml::node& node, const std::string& what) const {
        throw InputError(fmt::format("{}:{}: {}", source, node.source().begin.line, what));
    }
    void unknown(const toml::node& node, const std::string& key, const std::vector<std::string>& known,
                 const std::string& table) const {
        fail(node, fmt::format("unknown key '{}' in [{}]{}; known: {}", key, table, did_you_mean(key, known),
                               join(known, ", ")));
    }
    std::string string(const toml::node& node, const std::string& key) const {
        if (!node.is_string()) fail(node, fmt::format("key '{}' must be a string", key));
        return *node.value<std::string>();
    }
    double real(const toml::node& node, const std::string& key) const {
        if (!node.is_number()) fail(node, fmt::format("key '{}' must be a number", key));
        return *node.value<double>();
    }
    bool boolean(const toml::node& node, const std::string& key) const {
        if (!node.is_boolean()) fail(node, fmt::format("key '{}' must be true or false", key));
        return *node.value<bool>();
    }
    template <class Reg>
    std::string model(const toml::node& node, const std::string& key, const Reg& registry) const {
        std::string name = string(node, key);
        if (!registry.contains(name))
            fail(node, fmt::format("unknown {} '{}'{}; known: {}", registry.family(), name,
                                   did_you_mean(name, registry.names()), join(registry.names(), ", ")));
        return name;
    }

    // Every key of `required` must be in table t (named [table] in the message).
    void require(const toml::table& t, const std::vector<std::string>& required, const std::string& table,
                 const std::string& why) const {
        std::vector<std::string> missing;
        for (const auto& k : required)
            if (!t.contains(k)) missing.push_back(k);
        if (!missing.empty())
            throw InputError(fmt::format("{}:{}: [{}] lacks {} ({})", source, t.source().begin.line, table,
                                         join(missing, ", "), why));
    }

    void fitted_for(const toml::table& t, KtgfFitRange& f) const {
        const std::vector<std::string> known{"phi_min", "phi_max", "diameter", "density", "e", "friction"};
        for (const auto& [k, node] : t) {
            const std::string key(k.str());
            double* target = key == "phi_min"    ? &f.phi_min
                             : key == "phi_max"  ? &f.phi_max
                             : key == "diameter" ? &f.diameter
                             : key == "density"  ? &f.density
                             : key == "e"        ? &f.e
                             : key == "friction" ? &f.friction
                                                 : nullptr;
            if (!target) unknown(node, key, known, "ktgf.fitted_for");
            *target = real(node, key);
        }
        require(t, known, "ktgf.fitted_for", "a fit range names the solids fractions and the particles it was fitted for");
        if (!(f.phi_min > 0.0) || !(f.phi_max >= f.phi_min) || f.phi_max >= 1.0)
            fail(t, fmt::format("[ktgf.fitted_for] phi_min = {}, phi_max = {}: need 0 < phi_min <= phi_max < 1", f.phi_min,
                                f.phi_max));
        if (!(f.diameter > 0.0) || !(f.density > 0.0) || !(f.e > 0.0) || f.e > 1.0 || f.friction < 0.0)
            fail(t, "[ktgf.fitted_for] needs diameter > 0, density > 0, e in (0, 1] and friction >= 0");
    }

    void coefficients(const toml::table& t, KtgfCoefficients& c) const {
        const std::vector<std::string> known{"e", "c_p", "c_mu", "c_lambda", "c_kappa", "c_gamma", "phi_c"};
        for (const auto& [k, node] : t) {
            const std::string key(k.str());
            double* target = key == "e"          ? &c.e
                             : key == "phi_c"    ? &c.phi_c
                             : key == "c_p"      ? &c.c_p
                             : key == "c_mu"     ? &c.c_mu
                             : key == "c_lambda" ? &c.c_lambda
                             : key == "c_kappa"  ? &c.c_kappa
                             : key == "c_gamma"  ? &c.c_gamma
                                                 : nullptr;
            if (!target) unknown(node, key, known, "ktgf.coefficients");
            *target = real(node, key);
        }
        check_ktgf_coefficients(c, source + ": [ktgf.coefficients]");
        require(t, {"e", "c_p", "c_mu", "c_lambda", "c_kappa", "c_gamma"}, "ktgf.coefficients",
                "a closure file names every coefficient; 1 is the theory's prefactor");
    }

    void meta(const toml::table& t, std::map<std::string, std::string>& out) const {
        for (const auto& [k, node] : t) {
            const std::string key(k.str());
            if (node.is_string()) out[key] = *node.value<std::string>();
            else if (node.is_integer()) out[key] = std::to_string(*node.value<std::int64_t>());
            else if (node.is_floating_point()) out[key] = fmt::format("{:.17g}", *node.value<double>());
            else if (node.is_boolean()) out[key] = *node.value<bool>() ? "true" : "false";
            else fail(node, fmt::format("[ktgf.meta] key '{}' must be a string, number or boolean", key));
        }
    }

    KtgfClosureFile read(const toml::table& root) const {
        const std::vector<std::string> top{"ktgf"};
        for (const auto& [k, node] : root)
            if (k.str() != "ktgf") unknown(node, std::string(k.str()), top, "");
        const toml::table* t = root["ktgf"].as_table();
        if (!t) throw InputError(fmt::format("{}: missing table [ktgf]", source));
        const KtgfRegistries& r = ktgf_registries();
        KtgfClosureFile out;
        const std::vector<std::string> known{"format_version", "rdf",         "viscosity",    "conductivity",
                                             "dissipation",    "friction",    "slip_production", "coefficients",
                                             "fitted_for",     "meta"};
        for (const auto& [k, node] : *t) {
            const std::string key(k.str());
            if (key == "format_version") {
                if (!node.is_integer() || *node.value<std::int64_t>() != kFormatVersion)
                    fail(node, fmt::format("format_version must be the integer {}", kFormatVersion));
            } else if (key == "rdf") out.names.rdf = model(node, key, r.rdf);
            else if (key == "viscosity") out.names.viscosity = model(node, key, r.viscosity);
            else if (key == "conductivity") out.names.conductivity = model(node, key, r.conductivity);
            else if (key == "dissipation") out.names.dissipation = model(node, key, r.dissipation);
            else if (key == "friction") out.names.friction = model(node, key, r.friction);
            else if (key == "slip_production") out.slip_production = boolean(node, key);
            else if (key == "coefficients") {
                if (!node.is_table()) fail(node, "[ktgf.coefficients] must be a table");
                coefficients(*node.as_table(), out.coefficients);
            } else if (key == "fitted_for") {
                if (!node.is_table()) fail(node, "[ktgf.fitted_for] must be a table");
                out.fitted_for.emplace();
                fitted_for(*node.as_table(), *out.fitted_for);
            } else if (key == "meta") {
                if (!node.is_table()) fail(node, "[ktgf.meta] must be a table");
                meta(*node.as_table(), out.meta);
            } else unknown(node, key, known, "ktgf");
        }
        require(*t, {"rdf", "viscosity", "conductivity", "dissipation", "friction", "coefficients"}, "ktgf",
                "a closure file names the model of every quantity and its [ktgf.coefficients]");
        if (out.names.viscosity == "chialvo_sundaresan")
            require(*(*t)["coefficients"].as_table(), {"phi_c"}, "ktgf.coefficients",
                    "the chialvo_sundaresan viscosity needs its jamming fraction");
        return out;
    }
};
}  // namespace

std::string to_toml(const KtgfClosureFile& f) {
    std::string s = "# KTGF closure set for the mlf two-fluid model (closures/ktgf/closure_file.hpp)\n[ktgf]\n";
    s += fmt::format("format_version = {}\n", kFormatVersion);
    s += fmt::format("rdf = {}\nviscosity = {}\nconductivity = {}\ndissipation = {}\nfriction = {}\n",
                     quoted(f.names.rdf), quoted(f.names.viscosity), quoted(f.names.conductivity),
                     quoted(f.names.dissipation), quoted(f.names.friction));
    s += fmt::format("slip_production = {}\n\n[ktgf.coefficients]\n", f.slip_production ? "true" : "false");
    const KtgfCoefficients& c = f.coefficients;
    // 17 significant digits: a written file reads back to the same doubles.
    s += fmt::format("e = {:.17g}\nc_p = {:.17g}\nc_mu = {:.17g}\nc_lambda = {:.17g}\nc_kappa = {:.17g}\n"
                     "c_gamma = {:.17g}\n",
                     c.e, c.c_p, c.c_mu, c.c_lambda, c.c_kappa, c.c_gamma);
    if (f.names.viscosity == "chialvo_sundaresan") s += fmt::format("phi_c = {:.17g}\n", c.phi_c);
    if (f.fitted_for) {
        const KtgfFitRange& r = *f.fitted_for;
        s += fmt::format("\n[ktgf.fitted_for]\nphi_min = {:.17g}\nphi_max = {:.17g}\ndiameter = {:.17g}\n"
                         "density = {:.17g}\ne = {:.17g}\nfriction = {:.17g}\n",
                         r.phi_min, r.phi_max, r.diameter, r.density, r.e, r.friction);
    }
    if (!f.meta.empty()) {
        s += "\n[ktgf.meta]\n";
        for (const auto& [k, v] : f.meta) s += fmt::format("{} = {}\n", quoted(k), quoted(v));
    }
    return s;
}

void write_ktgf_closure_file(const std::filesystem::path& path, const KtgfClosureFile& file) {
    check_ktgf_coefficients(file.coefficients, "KTGF closure file " + path.string());
    write_file_atomic(path, to_toml(file));
}

KtgfClosureFile parse_ktgf_closure_file(const std::string& text, const std::string& source_name) {
    toml::table root;
    try {
        root = toml::parse(text, source_name);
    } catch (const toml::parse_error& err) {
        throw InputError(fmt::format("{}:{}: {}", source_name, err.source().begin.line, err.description()));
    }
    return Reader{source_name}.read(root);
}

KtgfClosureFile read_ktgf_closure_file(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("cannot open KTGF closure file '{}'", path.string()));
    std::ostringstream text;
    text << in.rdbuf();
    return parse_ktgf_closure_file(text.str(), path.string());
}

KtgfSet make_ktgf_set(const KtgfClosureFile& file) {
    KtgfSet set = make_ktgf_set(file.names, file.coefficients);
    set.use_slip_production = file.slip_production;
    return set;
}

}  // namespace mlf::ktgf
