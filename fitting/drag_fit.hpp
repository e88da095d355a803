#pragma once
// Weighted least-squares fits of a drag law F_d(φ, Re; p) to a drag table with Ceres
// (docs/physics/tfm.md §5, "Ceres 2.1"):
//   residual_i = (F_model,i − F_i)/σ_i    with the table's σ,
//   residual_i = (F_model,i − F_i)/F_i    without (relative errors),
// optionally through a robust loss (Huber or Cauchy, scale a on the residual), with bounds.
// Built-in forms (closures/drag/forms/) are differentiated automatically (ceres::Jet); expression
// forms (muparser, double only) by central differences.
//
// Uncertainty: ceres::Covariance with DENSE_SVD gives (JᵀJ)⁻¹, which assumes unit-variance
// residuals. With σ it is used as is; without σ it is scaled by 2·cost/(N−P) (the residual
// variance). A rank-deficient Jacobian (reciprocal condition number < 1e-14) makes the
// covariance unavailable: the standard errors are NaN and a warning says which change helps.
// Covariance ignores bounds, so a parameter ending on a bound is warned about.
//
// Quality figures: RMS and maximum relative error over the table; reduced χ² = Σr²/(N−P);
//   with σ:    AIC = χ² + 2P,  BIC = χ² + P ln N           (Gaussian likelihood, known σ)
//   without σ: AIC = N ln(RSS/N) + 2P,  BIC = N ln(RSS/N) + P ln N   (RSS of relative residuals)
// and a k-fold cross-validated RMS relative error: point i belongs to fold i mod k; each fold is
// predicted by a fit to the others, started from the full fit.
// A fit that does not end with termination type CONVERGENCE throws SolverError (exit 3).
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "closures/drag/fitted_drag.hpp"
#include "fitting/drag_table.hpp"

namespace mlf::fitting {

struct FitParameter {
    std::string name;
    double initial = 0;
    double lower = -std::numeric_limits<double>::infinity();
    double upper = std::numeric_limits<double>::infinity();
    bool free = true;
};

struct DragFitSetup {
    std::string form;        // built-in form name or "expression"
    std::string expression;  // form == "expression"
    std::string convention = "F_d";  // what an expression returns: F_d or F_t
    std::vector<FitParameter> parameters;  // every parameter of the form, in its order
    std::string loss = "none";             // none | huber | cauchy
    double loss_scale = 0;                 // 0: 1 with σ, 0.05 (5 %) for relative residuals
    int folds = 5;                         // k of the cross-validation; 0 switches it off
    int max_iterations = 200;
    std::string outside = "bvk";  // named law the fitted law joins outside the table's hull ("" = none)
};

// "a=1", "a=1:0:10", "a=1:0:" (lower bound only), "a=1::10"; throws InputError for a missing
// initial value, a non-number, or lower > upper.
FitParameter parse_parameter_option(const std::string& text);

// Resolves the command-line / case-file description into a setup:
//   built-in form: every parameter at its published value; `params` override initial values and
//   bounds (an unknown name is an error); free = `free` if given, else the form's default free
//   set plus every parameter named in `params`.
//   expression: the parameters are exactly `params`; all free unless `free` is given.
// Throws InputError (unknown form or name, a parameter the expression does not use, an unknown
// symbol in the expression).
DragFitSetup make_fit_setup(const std::string& form, const std::string& expression,
                            const std::vector<std::string>& params, const std::vector<std::string>& free,
                            const std::string& convention = "F_d");

struct DragFitResult {
    std::vector<std::string> names;  // every parameter
    std::vector<double> values;
    std::vector<std::string> free;  // fitted subset, in the order of names
    std::vector<double> free_values, standard_errors;  // NaN when the covariance is unavailable
    Eigen::MatrixXd covariance, correlation;            // free × free
    bool covariance_ok = false;
    bool weighted = false;
    int n_points = 0, n_free = 0, iterations = 0;
    double cost = 0;  // ½ Σ r² (plain residuals, no loss)
    double rms_rel_error = 0, max_rel_error = 0, reduced_chi2 = 0, aic = 0, bic = 0;
    double cv_rms_rel_error = std::numeric_limits<double>::quiet_NaN();
    int cv_folds = 0;
    std::vector<double> model;  // F_d of the fitted law at every data point
    std::vector<std::string> warnings;
};

DragFitResult fit_drag(const DragData& data, const DragFitSetup& setup);

// The law file of a fit: form, every parameter, covariance of the free ones, range of the data,
// the table's points (its hull is where the fitted form holds) and the outer law.
drag::FittedLawSpec law_spec(const DragData& data, const DragFitSetup& setup, const DragFitResult& result);

}  // namespace mlf::fitting
