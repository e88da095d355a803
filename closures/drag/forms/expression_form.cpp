#include "closures/drag/forms/expression_form.hpp"

#include <algorithm>
#include <cctype>
#include <mutex>

#include <fmt/format.h>
#include <muParser.h>

#include "core/errors.hpp"

namespace mlf::drag {

namespace {
// One parser with its bound variables; its address must not change after DefineVar.
struct Slot {
    mu::Parser parser;
    double phi = 0, re = 0;
    std::vector<double> params;
};
}  // namespace

struct ExpressionForm::Pool {
    std::string text;
    std::vector<std::string> names;
    std::mutex mutex;
    std::vector<std::unique_ptr<Slot>> idle;

    std::unique_ptr<Slot> make() const {
        auto s = std::make_unique<Slot>();
        s->params.assign(names.size(), 0.0);
        s->parser.DefineVar("phi", &s->phi);
        s->parser.DefineVar("re", &s->re);
        for (std::size_t i = 0; i < names.size(); ++i) s->parser.DefineVar(names[i], &s->params[i]);
        s->parser.SetExpr(text);
        return s;
    }
    std::unique_ptr<Slot> take() {
        {
            std::lock_guard lock(mutex);
            if (!idle.empty()) {
                auto s = std::move(idle.back());
                idle.pop_back();
                return s;
            }
        }
        return make();
    }
    void give_back(std::unique_ptr<Slot> s) {
        std::lock_guard lock(mutex);
        idle.push_back(std::move(s));
    }
};

bool valid_parameter_name(const std::string& name) {
    if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
    for (char c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return name != "phi" && name != "re";
}

ExpressionForm::ExpressionForm(std::string text, std::vector<std::string> parameter_names)
    : text_(std::move(text)), names_(std::move(parameter_names)) {
    if (text_.find_first_not_of(" \t") == std::string::npos) throw InputError("drag expression is empty");
    for (std::size_t i = 0; i < names_.size(); ++i) {
        if (!valid_parameter_name(names_[i]))
            throw InputError(fmt::format("drag expression parameter '{}': a name is a letter followed by letters, "
                                         "digits or '_', and may not be phi or re",
                                         names_[i]));
        if (std::find(names_.begin(), names_.begin() + i, names_[i]) != names_.begin() + i)
            throw InputError(fmt::format("drag expression parameter '{}' is given twice", names_[i]));
    }
    pool_ = std::make_shared<Pool>();
    pool_->text = text_;
    pool_->names = names_;
    try {
        auto slot = pool_->make();
        slot->phi = 0.3;
        slot->re = 10.0;
        slot->parser.Eval();  // parses: unknown symbols and syntax errors surface here
        for (const auto& [name, ptr] : slot->parser.GetUsedVar())
            if (name != "phi" && name != "re") used_.push_back(name);
        pool_->give_back(std::move(slot));
    } catch (const mu::Parser::exception_type& e) {
        std::string known = "phi, re";
        for (const auto& n : names_) known += ", " + n;
        const bool unknown = e.GetCode() == mu::ecUNASSIGNABLE_TOKEN;
        throw InputError(fmt::format("drag expression '{}': {} '{}' at position {} ({}); known symbols: {} "
                                     "(declare parameters with --param NAME=VALUE or in [fit].params)",
                                     text_, unknown ? "unknown symbol" : "syntax error at", e.GetToken(), e.GetPos(),
                                     e.GetMsg(), known));
    }
}

double ExpressionForm::eval(double phi, double re, const double* parameters) const {
    auto slot = pool_->take();
    slot->phi = phi;
    slot->re = re;
    std::copy(parameters, parameters + names_.size(), slot->params.begin());
    double value = 0;
    try {
        value = slot->parser.Eval();
    } catch (const mu::Parser::exception_type& e) {
        pool_->give_back(std::move(slot));
        throw InputError(fmt::format("drag expression '{}' at phi = {}, re = {}: {}", text_, phi, re, e.GetMsg()));
    }
    pool_->give_back(std::move(slot));
    return value;
}

}  // namespace mlf::drag
