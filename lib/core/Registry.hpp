#pragma once
// Run-time selection by name.  Each module registers its types with an explicit function
// (e.g. registerStandardBoundaryConditions()), never through static initialisers, so that the
// linker cannot drop them and a search finds where a name comes from.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/Error.hpp"

namespace dfdrl {

template <class Base, class... Args> class Registry {
public:
    using Factory = std::function<std::unique_ptr<Base>(Args...)>;

    explicit Registry(std::string what) : what_(std::move(what)) {}

    void add(const std::string& name, Factory factory) { factories_[name] = std::move(factory); }

    bool has(const std::string& name) const { return factories_.count(name) > 0; }

    std::vector<std::string> names() const {
        std::vector<std::string> n;
        for (const auto& [k, v] : factories_)
            n.push_back(k);
        return n;
    }

    /// Builds the type called `name`; an unknown name is an InputError at `where` listing the valid ones.
    std::unique_ptr<Base> create(const std::string& name, const SourceLocation& where, Args... args) const {
        auto it = factories_.find(name);
        if (it == factories_.end())
            throw InputError(where, fmt::format("unknown {} '{}'; valid choices are: {}", what_, name,
                                                fmt::join(names(), ", ")));
        return it->second(std::forward<Args>(args)...);
    }

private:
    std::string what_;
    std::map<std::string, Factory> factories_;
};

} // namespace dfdrl
