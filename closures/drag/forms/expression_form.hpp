#pragma once
// A drag law written by the user as an expression in `phi`, `re` and named parameters, evaluated
// with muparser (https://beltoforion.de/en/muparser/). muparser is double-only, so fits of an
// expression use numeric differentiation (fitting/), and the fitted law evaluates in double.
//
// Why this lives in closures although docs/design.md lists muparser for fitting only: a fitted law
// `drag = "fitted:LAW.toml"` must evaluate in dpm and tfm, which may not link the fitting module,
// so the evaluator of a fitted expression belongs with the other closures (closures links
// muparser::muparser for this alone).
//
// muparser's parser holds its own evaluation stack and variable bindings, so one parser must not
// be used by two threads at once: each evaluation borrows a parser from a small pool shared by the
// copies of this object (no leak, no per-thread state left behind).
#include <memory>
#include <string>
#include <vector>

namespace mlf::drag {

class ExpressionForm {
public:
    // Parses `text` with the variables phi, re and `parameter_names`. Throws InputError naming the
    // expression, the offending token and its position (unknown symbol, syntax error), or a
    // parameter name that is not an identifier or clashes with phi/re.
    ExpressionForm(std::string text, std::vector<std::string> parameter_names);

    // The expression's value; `parameters` in the order of parameter_names().
    double eval(double phi, double re, const double* parameters) const;

    const std::string& text() const { return text_; }
    const std::vector<std::string>& parameter_names() const { return names_; }
    // Names the expression actually uses (a declared but unused parameter cannot be fitted).
    const std::vector<std::string>& used_parameters() const { return used_; }

private:
    struct Pool;
    std::string text_;
    std::vector<std::string> names_;
    std::vector<std::string> used_;
    std::shared_ptr<Pool> pool_;
};

// True when `name` can be a parameter: a letter, then letters, digits or '_'; not phi or re.
bool valid_parameter_name(const std::string& name);

}  // namespace mlf::drag
