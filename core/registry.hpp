#pragma once
// The named-model registry of docs/design.md §2: a map from a name to a factory plus the facts a user
// needs to choose (description, validity, reference). Filled by explicit register_builtin_*()
// calls; no macros, no static initialisation. A hot loop never sees it: the factory returns a
// concrete value (usually a std::variant alternative) resolved once at set-up.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf {

struct ModelInfo {
    std::string name;
    std::string description;  // one line
    std::string convention;   // native convention, where one applies
    std::string validity;     // validity range, in words
    std::string reference;    // authors, year, journal
};

template <class Product, class... Args>
class Registry {
public:
    using Factory = std::function<Product(Args...)>;

    explicit Registry(std::string family) : family_(std::move(family)) {}

    void add(ModelInfo info, Factory factory) {
        const std::string name = info.name;
        entries_.insert_or_assign(name, Entry{std::move(info), std::move(factory)});
    }

    bool contains(const std::string& name) const { return entries_.count(name) > 0; }

    const ModelInfo& info(const std::string& name) const { return find(name).info; }

    Product create(const std::string& name, Args... args) const { return find(name).factory(args...); }

    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& [name, entry] : entries_) out.push_back(name);
        return out;
    }

    std::vector<ModelInfo> infos() const {
        std::vector<ModelInfo> out;
        for (const auto& [name, entry] : entries_) out.push_back(entry.info);
        return out;
    }

    const std::string& family() const { return family_; }

private:
    struct Entry {
        ModelInfo info;
        Factory factory;
    };

    const Entry& find(const std::string& name) const {
        auto it = entries_.find(name);
        if (it == entries_.end())
            throw InputError(fmt::format("unknown {} '{}'{}; known: {}", family_, name,
                                         did_you_mean(name, names()), join(names(), ", ")));
        return it->second;
    }

    std::string family_;
    std::map<std::string, Entry> entries_;
};

}  // namespace mlf
