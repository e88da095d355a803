#pragma once
// The parametric drag forms a fit can start from, resolved by name once into a std::variant
// (docs/design.md §2). Each form evaluates F_d(φ, Re; p) for any scalar (double, ceres::Jet), with p
// every parameter of the form in its declared order.
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "closures/drag/forms/bvk_like.hpp"
#include "closures/drag/forms/koch_hill_like.hpp"
#include "closures/drag/forms/tenneti_like.hpp"

namespace mlf::drag {

using DragFormVariant = std::variant<KochHillLike, BvkLike, TennetiLike>;

inline std::vector<std::string> drag_form_names() {
    return {std::string(KochHillLike::name), std::string(BvkLike::name), std::string(TennetiLike::name)};
}

inline std::optional<DragFormVariant> drag_form_by_name(const std::string& name) {
    if (name == KochHillLike::name) return KochHillLike{};
    if (name == BvkLike::name) return BvkLike{};
    if (name == TennetiLike::name) return TennetiLike{};
    return std::nullopt;
}

inline std::span<const FormParameter> form_parameters(const DragFormVariant& form) {
    return std::visit([](const auto& f) { return std::span<const FormParameter>(f.parameters); }, form);
}

inline std::vector<std::string> form_default_free(const DragFormVariant& form) {
    return std::visit(
        [](const auto& f) {
            std::vector<std::string> out;
            for (auto n : f.default_free) out.emplace_back(n);
            return out;
        },
        form);
}

inline std::string form_name(const DragFormVariant& form) {
    return std::visit([](const auto& f) { return std::string(f.name); }, form);
}

inline std::string form_description(const DragFormVariant& form) {
    return std::visit([](const auto& f) { return std::string(f.description); }, form);
}

// The largest parameter count of any form (fixed-size scratch arrays in hot paths).
inline constexpr std::size_t kMaxFormParameters = 16;

}  // namespace mlf::drag
