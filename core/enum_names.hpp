#pragma once
// The names of an enum's values, written once beside the enum: the case reader takes a choice
// key's allowed names from it (core/case_binding.hpp), and *_from_string / to_string use it.
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf {

template <class E>
using EnumNames = std::vector<std::pair<std::string, E>>;

template <class E>
std::vector<std::string> names_of(const EnumNames<E>& names) {
    std::vector<std::string> out;
    for (const auto& [name, value] : names) out.push_back(name);
    return out;
}

// InputError naming the family, the unknown name, the nearest known one and all of them.
template <class E>
E value_of(const EnumNames<E>& names, const std::string& name, std::string_view family) {
    for (const auto& [n, value] : names)
        if (n == name) return value;
    const auto known = names_of(names);
    throw InputError(fmt::format("unknown {} '{}'{}; known: {}", family, name, did_you_mean(name, known), join(known, ", ")));
}

template <class E>
const std::string& name_of(const EnumNames<E>& names, E value) {
    for (const auto& [n, v] : names)
        if (v == value) return n;
    static const std::string unnamed = "?";
    return unnamed;
}

// The entries of `names` for `values` only (a key that allows part of an enum), in that order.
template <class E>
EnumNames<E> only(const EnumNames<E>& names, std::initializer_list<E> values) {
    EnumNames<E> out;
    for (E v : values) out.emplace_back(name_of(names, v), v);
    return out;
}

}  // namespace mlf
