#pragma once
// Case keys declared once (docs/design.md §4, "Adding a case key"). A TableBinding<S> declares the
// keys of one case table, each bound to the member of the settings struct S that it fills:
//
//   TableBinding<ContactSettings> b("contact", "soft-sphere contacts");
//   b.key("k_n", &ContactSettings::k_n, "normal spring stiffness").units("N/m").min(0.0, false);
//   b.choice("contact_end", &ContactSettings::end, contact_end_names(), "contact end definition");
//   ...
//   schema.add(b.spec());          // the schema entry: `mlf check`, the strict reader, the docs
//   ContactSettings s = b.read(t); // the read into the struct
//
// One declaration gives the key's type (from the member's type), its default (the member's value
// in the prototype, S{} unless given: the struct's initialiser is the only place a default is
// written), units, range, description and choices, and the assignment. A choice key takes its
// allowed names from the enum's EnumNames (core/enum_names.hpp) or from the registry it selects
// (`.choices(registry.names())`), never from a second list. A member is named by a pointer to
// member or, when it lies deeper in S, by an accessor `[](S& s) -> T& { return s.gas.density; }`.
// Sub-tables of the same struct (`table`), keys of a member struct in the same table (`within`),
// and arrays of tables ([[dpm.jets]]: `table_list` onto a std::vector member) nest the same way.
// `renamed(old, new)` rejects an old key name naming the new one. Values derived from several keys
// and cross-key checks stay with the code that reads the struct, after `read`.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/case_file.hpp"
#include "core/enum_names.hpp"

namespace mlf {

namespace binding_detail {

template <class T>
inline constexpr bool is_vector = false;
template <class U, class A>
inline constexpr bool is_vector<std::vector<U, A>> = true;
template <class T>
inline constexpr bool is_array = false;
template <class U, std::size_t N>
inline constexpr bool is_array<std::array<U, N>> = true;
template <class T>
inline constexpr bool always_false = false;

template <class T>
constexpr ValueType element_list_type() {
    using E = typename T::value_type;
    if constexpr (std::is_same_v<E, std::string>) return ValueType::StringList;
    else if constexpr (std::is_integral_v<E>) return ValueType::IntegerList;
    else return ValueType::RealList;
}

// The case value type of a member type.
template <class T>
constexpr ValueType value_type() {
    if constexpr (std::is_same_v<T, bool>) return ValueType::Boolean;
    else if constexpr (std::is_integral_v<T>) return ValueType::Integer;
    else if constexpr (std::is_floating_point_v<T>) return ValueType::Real;
    else if constexpr (std::is_same_v<T, std::string>) return ValueType::String;
    else if constexpr (is_vector<T> || is_array<T>) return element_list_type<T>();
    else static_assert(always_false<T>, "no case value type for this member type");
}

template <class T>
CaseValue to_value(const T& v) {
    if constexpr (std::is_same_v<T, bool>) return CaseValue{v};
    else if constexpr (std::is_integral_v<T>) return CaseValue{static_cast<std::int64_t>(v)};
    else if constexpr (std::is_floating_point_v<T>) return CaseValue{static_cast<double>(v)};
    else if constexpr (std::is_same_v<T, std::string>) return CaseValue{v};
    else {
        constexpr ValueType list = element_list_type<T>();
        if constexpr (list == ValueType::StringList) return CaseValue{std::vector<std::string>(v.begin(), v.end())};
        else if constexpr (list == ValueType::IntegerList) return CaseValue{std::vector<std::int64_t>(v.begin(), v.end())};
        else return CaseValue{std::vector<double>(v.begin(), v.end())};
    }
}

template <class T>
T from_table(const CaseTable& t, const std::string& key) {
    if constexpr (std::is_same_v<T, bool>) return t.boolean(key);
    else if constexpr (std::is_integral_v<T>) return static_cast<T>(t.integer(key));
    else if constexpr (std::is_floating_point_v<T>) return static_cast<T>(t.real(key));
    else if constexpr (std::is_same_v<T, std::string>) return t.string(key);
    else {
        constexpr ValueType list = element_list_type<T>();
        T out{};
        auto fill = [&](const auto& values) {
            if constexpr (is_array<T>) {
                for (std::size_t i = 0; i < out.size() && i < values.size(); ++i)
                    out[i] = static_cast<typename T::value_type>(values[i]);
            } else {
                for (const auto& x : values) out.push_back(static_cast<typename T::value_type>(x));
            }
        };
        if constexpr (list == ValueType::StringList) fill(t.strings(key));
        else if constexpr (list == ValueType::IntegerList) fill(t.integers(key));
        else fill(t.reals(key));
        return out;
    }
}

// The member a binding names: a pointer to member, or an accessor returning a reference.
template <class S, class M>
decltype(auto) access(const M& member, S& s) {
    if constexpr (std::is_member_object_pointer_v<M>) return (s.*member);
    else return member(s);
}
template <class S, class M>
using member_type = std::remove_cv_t<std::remove_reference_t<decltype(access(std::declval<M>(), std::declval<S&>()))>>;

}  // namespace binding_detail

template <class S>
class TableBinding {
public:
    // A top-level table (or one added to a schema table with TableSpec::add_table).
    TableBinding(std::string name, std::string description, S prototype = S{})
        : owned_(std::make_unique<TableSpec>(std::move(name), std::move(description))),
          spec_(owned_.get()),
          prototype_(std::move(prototype)) {}

    const TableSpec& spec() const { return *spec_; }
    TableSpec& spec() { return *spec_; }

    // A key bound to `member`; its default is the member's value in the prototype.
    template <class M>
    KeySpec& key(std::string name, M member, std::string description) {
        using T = binding_detail::member_type<S, M>;
        KeySpec& k = spec_->key(name, binding_detail::value_type<T>(), std::move(description));
        k.default_value(binding_detail::to_value<T>(binding_detail::access(member, prototype_)));
        if constexpr (binding_detail::is_array<T>) {
            k.check([](const CaseValue& v) -> std::string {
                constexpr std::size_t n = std::tuple_size_v<T>;
                const std::size_t size = std::visit(
                    [](const auto& x) -> std::size_t {
                        if constexpr (binding_detail::is_vector<std::decay_t<decltype(x)>>) return x.size();
                        else return 1;
                    },
                    v);
                return size == n ? std::string() : fmt::format("needs {} values, not {}", n, size);
            });
        }
        readers_.push_back([name, member](const CaseTable& t, S& s) {
            if (t.has(name)) binding_detail::access(member, s) = binding_detail::from_table<T>(t, name);
        });
        return k;
    }

    // A string key selecting an enum value; the allowed names are the enum's names.
    template <class M, class E>
    KeySpec& choice(std::string name, M member, const EnumNames<E>& names, std::string description) {
        static_assert(std::is_same_v<binding_detail::member_type<S, M>, E>, "the member's type is not the enum named");
        KeySpec& k = spec_->key(name, ValueType::String, std::move(description));
        k.default_value(name_of(names, static_cast<E>(binding_detail::access(member, prototype_)))).choices(names_of(names));
        readers_.push_back([name, member, names](const CaseTable& t, S& s) {
            if (t.has(name)) binding_detail::access(member, s) = value_of(names, t.string(name), name);
        });
        return k;
    }

    // A sub-table ([dpm.gas]) whose keys fill members of the same struct.
    TableBinding& table(std::string name, std::string description) {
        auto child = std::shared_ptr<TableBinding>(new TableBinding(&spec_->table(name, std::move(description)), prototype_));
        readers_.push_back([name, child](const CaseTable& t, S& s) {
            if (t.has_table(name)) child->read(t.table(name), s);
        });
        return *child;
    }

    // Keys of this table that fill the member struct `member` (its own binding, e.g. shared by
    // two tables that both describe a contact model).
    template <class M>
    TableBinding<binding_detail::member_type<S, M>>& within(M member) {
        using T = binding_detail::member_type<S, M>;
        S copy = prototype_;
        auto child = std::shared_ptr<TableBinding<T>>(new TableBinding<T>(spec_, binding_detail::access(member, copy)));
        readers_.push_back([member, child](const CaseTable& t, S& s) { child->read(t, binding_detail::access(member, s)); });
        return *child;
    }

    // An array of tables ([[dpm.jets]]) read into the std::vector member `member`, one element per table.
    template <class M>
    TableBinding<typename binding_detail::member_type<S, M>::value_type>& table_list(std::string name, M member,
                                                                                     std::string description) {
        using E = typename binding_detail::member_type<S, M>::value_type;
        auto child = std::shared_ptr<TableBinding<E>>(new TableBinding<E>(&spec_->table_list(name, std::move(description)), E{}));
        readers_.push_back([name, member, child](const CaseTable& t, S& s) {
            auto& list = binding_detail::access(member, s);
            list.clear();
            for (const CaseTable& e : t.table_list(name)) list.push_back(child->read(e));
        });
        return *child;
    }

    // A key that no longer exists: exit 2 naming the new key ("[lbm] d was renamed to ...").
    TableBinding& renamed(std::string old_name, std::string new_name) {
        spec_->renamed(std::move(old_name), std::move(new_name));
        return *this;
    }

    // Fills the bound members of `s` from a resolved table (values or defaults; absent optional
    // keys leave their member as it is).
    void read(const CaseTable& t, S& s) const {
        for (const auto& r : readers_) r(t, s);
    }
    S read(const CaseTable& t) const {
        S s = prototype_;
        read(t, s);
        return s;
    }

private:
    template <class>
    friend class TableBinding;
    TableBinding(TableSpec* spec, S prototype) : spec_(spec), prototype_(std::move(prototype)) {}

    std::unique_ptr<TableSpec> owned_;  // the root's spec; children point into it
    TableSpec* spec_;
    S prototype_;
    std::vector<std::function<void(const CaseTable&, S&)>> readers_;
};

}  // namespace mlf
