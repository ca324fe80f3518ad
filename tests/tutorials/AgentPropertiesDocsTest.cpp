// The one complete list of constant/agentProperties keys, the table of docs/training.md (to which
// docs/case-format.md points), checked against the parser both ways: every documented key is one
// the parser reads, and every key the tutorials use (every tutorials/**/constant/agentProperties) is
// documented.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <vector>

#include "io/Dictionary.hpp"
#include "rl/AgentProperties.hpp"

namespace fs = std::filesystem;
using namespace dfdrl;

namespace {

/// The `key`s in the first column of the "## constant/agentProperties" table of docs/training.md.
std::set<std::string> documentedKeys() {
    std::ifstream in(fs::path(DFDRL_SOURCE_DIR) / "docs/training.md");
    std::set<std::string> keys;
    bool inSection = false;
    const std::regex code("`([A-Za-z.]+)`");
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("## ", 0) == 0)
            inSection = line == "## constant/agentProperties";
        else if (inSection && line.rfind("| `", 0) == 0) {
            const std::string firstCell = line.substr(1, line.find('|', 1) - 1);
            for (std::sregex_iterator m(firstCell.begin(), firstCell.end(), code), end; m != end; ++m)
                keys.insert((*m)[1]);
        }
    }
    return keys;
}

/// agentProperties text with `key` (a.b: b in the mapping a) set to a mapping, which no key takes.
std::string withMappingAt(const std::string& key) {
    std::string text, indent;
    std::size_t start = 0;
    for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
        text += indent + key.substr(start, dot - start) + ":\n";
        indent += "  ";
    }
    return text + indent + key.substr(start) + ": {notAValue: 1}\n";
}

/// The leaf keys of a dictionary, dotted (state.history, ...).
void collectKeys(const Dictionary& d, const std::string& prefix, std::set<std::string>& keys) {
    for (const std::string& k : d.keys()) {
        if (d.isSubDict(k))
            collectKeys(d.subDict(k), prefix + k + ".", keys);
        else
            keys.insert(prefix + k);
    }
}

} // namespace

TEST(AgentPropertiesDocs, EveryDocumentedKeyIsOneTheParserReads) {
    const std::set<std::string> keys = documentedKeys();
    ASSERT_GE(keys.size(), 20u) << "the table of docs/training.md was not found";
    for (const std::string& key : keys) {
        // a key the parser reads fails on the value's type; any other fails as an unknown key
        try {
            rl::AgentProperties::read(Dictionary::fromString(withMappingAt(key), "agentProperties"));
            ADD_FAILURE() << key << ": a mapping was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).find("unknown key"), std::string::npos)
                << key << ": " << e.what();
        }
    }
}

TEST(AgentPropertiesDocs, EveryKeyOfTheTutorialsIsDocumented) {
    const std::set<std::string> documented = documentedKeys();
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(DFDRL_SOURCE_DIR) / "tutorials"))
        if (e.path().filename() == "agentProperties" && e.path().parent_path().filename() == "constant")
            files.push_back(e.path());
    EXPECT_GE(files.size(), 5u) << "the tutorials' agentProperties were not found";
    for (const fs::path& file : files) {
        std::set<std::string> used;
        collectKeys(Dictionary::readFile(file), "", used);
        EXPECT_GE(used.size(), 10u) << file;
        for (const std::string& key : used)
            EXPECT_TRUE(documented.count(key)) << file << ": " << key << " is not in docs/training.md";
    }
}
