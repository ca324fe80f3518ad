#pragma once
// A settings dictionary: one YAML mapping read with yaml-cpp, which knows its file and the key
// path of every entry, so that every error names file:line:key.
//
//   const Dictionary controlDict = Dictionary::readFile(caseDir / "system/controlDict");
//   const double dt = controlDict.get<double>("deltaT");           // required
//   const int every = controlDict.getOr<int>("writeInterval", 100); // optional, with default
//   controlDict.checkAllRead();   // a key nobody read is an error: "did you mean ...?"
//
// Copies and sub-dictionaries share the record of which keys were read.
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/Error.hpp"
#include "core/Types.hpp"

namespace dfdrl {

class Dictionary {
public:
    /// Reads a YAML file whose top level is a mapping. Throws IOError / InputError.
    static Dictionary readFile(const std::filesystem::path& file);
    /// Parses YAML text; `fileName` is used in messages.
    static Dictionary fromString(const std::string& text, const std::string& fileName);

    bool has(const std::string& key) const;
    std::vector<std::string> keys() const;

    /// Required entry converted to T; a missing key or a wrong type is an InputError.
    /// T: bool, int, long, double (finite: .nan and .inf are errors), std::string, Vector (2 or 3 numbers; z
    /// = 0 if 2), std::vector<double|int|std::string|Vector>.
    template <class T> T get(const std::string& key) const;

    /// Optional entry: the default when absent (a present entry of the wrong type is still an error).
    template <class T> T getOr(const std::string& key, const T& fallback) const {
        return has(key) ? get<T>(key) : fallback;
    }

    /// Required number within [lo, hi]; out of range is an InputError saying the range.
    double getInRange(const std::string& key, double lo, double hi) const;
    double getInRangeOr(const std::string& key, double fallback, double lo, double hi) const;

    /// Optional whole number (int or long) of at least `minimum`; a smaller one is an InputError.
    template <class T> T getAtLeastOr(const std::string& key, T fallback, T minimum) const {
        const T value = getOr<T>(key, fallback);
        if (value < minimum)
            throw error(key, fmt::format("must be at least {}, not {}", minimum, value));
        return value;
    }
    /// Required word that must be one of `choices` (error lists them).
    std::string getChoice(const std::string& key, const std::vector<std::string>& choices) const;
    std::string getChoiceOr(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& choices) const;

    /// Required mapping entry.
    Dictionary subDict(const std::string& key) const;
    std::optional<Dictionary> optionalSubDict(const std::string& key) const;
    bool isSubDict(const std::string& key) const;
    /// Required sequence of mappings.
    std::vector<Dictionary> dictList(const std::string& key) const;

    /// Location of an entry (its line), or of this dictionary when key is empty.
    SourceLocation location(const std::string& key = "") const;
    /// An InputError at the entry `key` (for checks done by the caller).
    InputError error(const std::string& key, const std::string& message) const;

    /// Throws an InputError for the first key in this dictionary (recursively) that was never
    /// read, with the closest valid key as a suggestion.
    void checkAllRead() const;
    /// Marks a key (and everything under it) as read without reading it.
    void ignore(const std::string& key) const;

    const std::string& file() const { return state_->file; }
    const std::string& path() const { return path_; } // e.g. "solvers.p" ("" at top level)
    const YAML::Node& node() const { return node_; }

private:
    struct State {
        std::string file;
        std::set<std::string> read;  // full key paths that were accessed
        std::set<std::string> known; // full key paths that were asked for, present or not
    };
    Dictionary(std::shared_ptr<State> state, YAML::Node node, std::string path, int line);
    int keyLine(const std::string& key) const;
    std::string fullKey(const std::string& key) const;
    YAML::Node require(const std::string& key) const;
    void markRead(const std::string& key) const;
    void collectUnread(const YAML::Node& n, const std::string& prefix,
                       std::vector<std::pair<std::string, YAML::Mark>>& out) const;

    std::shared_ptr<State> state_;
    YAML::Node node_;
    std::string path_;
    int line_ = 0; // where this dictionary's key stands (0 at top level)
};

} // namespace dfdrl
