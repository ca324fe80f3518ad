#include "io/Dictionary.hpp"

#include "core/TextMatch.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

namespace dfdrl {

namespace {

std::string typeName(const YAML::Node& n) {
    switch (n.Type()) {
    case YAML::NodeType::Null:
        return "null";
    case YAML::NodeType::Scalar:
        return "a scalar";
    case YAML::NodeType::Sequence:
        return "a list";
    case YAML::NodeType::Map:
        return "a mapping";
    default:
        return "undefined";
    }
}

int lineOf(const YAML::Node& n) {
    return n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
}

template <class T> T scalarAs(const YAML::Node& n, const SourceLocation& where, const char* expected) {
    if (!n.IsScalar())
        throw InputError(where, fmt::format("expected {}, found {}", expected, typeName(n)));
    T value;
    try {
        value = n.as<T>();
    } catch (const YAML::Exception&) {
        throw InputError(where, fmt::format("expected {}, found '{}'", expected, n.Scalar()));
    }
    // no setting means "not a number" or "no limit": .nan and .inf are typos or sabotage
    if constexpr (std::is_floating_point_v<T>)
        if (!std::isfinite(value))
            throw InputError(where, fmt::format("expected a finite number, found '{}'", n.Scalar()));
    return value;
}

/// What yaml-cpp accepts silently and a settings file must not contain, found from the parser's
/// events before the text is loaded: a key written twice (yaml-cpp keeps the first), a list or
/// mapping as a key, a second document, nesting deeper than maxDepth, and aliases that expand to
/// more than maxNodes nodes (the "billion laughs": a few lines that stand for 10^9 nodes).
class StructureCheck : public YAML::EventHandler {
public:
    static constexpr std::size_t maxDepth = 64;
    static constexpr long maxNodes = 1'000'000;

    explicit StructureCheck(std::string file) : file_(std::move(file)) {}

    void OnDocumentStart(const YAML::Mark& mark) override {
        if (++documents_ > 1)
            throw InputError(SourceLocation{file_, mark.line + 1, ""},
                             "a second YAML document ('---') starts here; a settings file holds one");
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, nullptr); }
    void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  const std::string& value) override {
        leaf(mark, anchor, &value);
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        const std::string path = childPath();
        enter(mark, "an alias (*name)");
        for (const Frame& f : stack_)
            if (f.anchor == anchor) // the node would contain itself: every reader would recurse forever
                throw InputError(SourceLocation{file_, mark.line + 1, path},
                                 "an alias inside the node it names");
        const auto it = anchorNodes_.find(anchor);
        count(mark, it == anchorNodes_.end() ? 1 : it->second);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        open(mark, anchor, false);
    }
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        open(mark, anchor, true);
    }
    void OnSequenceEnd() override { close(); }
    void OnMapEnd() override { close(); }

private:
    struct Frame {
        bool isMap = false;
        std::string path;
        YAML::anchor_t anchor = 0;
        long nodes = 1;        // in this collection, aliases expanded
        bool atKey = true;     // a mapping's next node is a key
        std::string key;       // a mapping's current key
        std::size_t index = 0; // a list's next index
        std::map<std::string, int> keyLines;
    };

    std::string childPath() const {
        if (stack_.empty())
            return "";
        const Frame& f = stack_.back();
        if (!f.isMap)
            return f.path + fmt::format("[{}]", f.index);
        return f.path.empty() ? f.key : f.path + "." + f.key;
    }

    /// Records a node at its parent's position; anything but a scalar (`what`) as a key is an error,
    /// and so is a key seen before in the same mapping.
    void enter(const YAML::Mark& mark, const std::string& what, const std::string* scalar = nullptr) {
        if (stack_.empty())
            return;
        Frame& f = stack_.back();
        if (!f.isMap) {
            ++f.index;
            return;
        }
        if (f.atKey) {
            if (!scalar)
                throw InputError(SourceLocation{file_, mark.line + 1, f.path},
                                 what + " used as a key; keys must be words");
            const auto [it, isNew] = f.keyLines.emplace(*scalar, mark.line + 1);
            if (!isNew)
                throw InputError(
                    SourceLocation{file_, mark.line + 1, f.path.empty() ? *scalar : f.path + "." + *scalar},
                    fmt::format("key '{}' is given twice: at line {} and here", *scalar, it->second));
            f.key = *scalar;
        }
        f.atKey = !f.atKey;
    }

    void count(const YAML::Mark& mark, long nodes) {
        total_ += nodes;
        if (total_ > maxNodes)
            throw InputError(SourceLocation{file_, mark.line + 1, ""},
                             fmt::format("the file's aliases expand to more than {} nodes", maxNodes));
        if (!stack_.empty())
            stack_.back().nodes += nodes;
    }

    void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* value) {
        enter(mark, "null", value);
        if (anchor)
            anchorNodes_[anchor] = 1;
        count(mark, 1);
    }

    void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool isMap) {
        const std::string path = childPath();
        enter(mark, isMap ? "a mapping" : "a list");
        if (stack_.size() >= maxDepth)
            throw InputError(SourceLocation{file_, mark.line + 1, path},
                             fmt::format("lists and mappings nested more than {} deep", maxDepth));
        count(mark, 1);
        Frame f;
        f.isMap = isMap;
        f.path = path;
        f.anchor = anchor;
        stack_.push_back(std::move(f));
    }

    void close() {
        const Frame f = std::move(stack_.back());
        stack_.pop_back();
        if (f.anchor)
            anchorNodes_[f.anchor] = f.nodes;
        if (!stack_.empty())
            stack_.back().nodes += f.nodes - 1; // the collection itself was counted when it opened
    }

    std::string file_;
    int documents_ = 0;
    long total_ = 0;
    std::vector<Frame> stack_;
    std::map<YAML::anchor_t, long> anchorNodes_;
};

} // namespace

Dictionary::Dictionary(std::shared_ptr<State> state, YAML::Node node, std::string path, int line)
    : state_(std::move(state)), node_(std::move(node)), path_(std::move(path)), line_(line) {}

int Dictionary::keyLine(const std::string& key) const {
    for (const auto& kv : node_)
        if (kv.first.Scalar() == key)
            return kv.first.Mark().line + 1;
    return line_;
}

Dictionary Dictionary::fromString(const std::string& text, const std::string& fileName) {
    YAML::Node root;
    try {
        std::istringstream in(text);
        YAML::Parser parser(in);
        StructureCheck check(fileName);
        while (parser.HandleNextDocument(check)) {
        }
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw InputError(SourceLocation{fileName, e.mark.line + 1, ""}, "YAML syntax error: " + e.msg);
    }
    if (root.IsNull())
        root = YAML::Node(YAML::NodeType::Map); // an empty file is an empty dictionary
    if (!root.IsMap())
        throw InputError(SourceLocation{fileName, lineOf(root), ""},
                         "the file must be a YAML mapping of 'key: value' entries, found " + typeName(root));
    auto state = std::make_shared<State>();
    state->file = fileName;
    return Dictionary(state, root, "", 1);
}

Dictionary Dictionary::readFile(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in)
        throw IOError(fmt::format("cannot open dictionary '{}'", file.string()));
    std::stringstream ss;
    ss << in.rdbuf();
    return fromString(ss.str(), file.string());
}

std::string Dictionary::fullKey(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
}

bool Dictionary::has(const std::string& key) const {
    state_->known.insert(fullKey(key));
    return static_cast<bool>(node_[key]);
}

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> k;
    for (const auto& kv : node_)
        k.push_back(kv.first.as<std::string>());
    return k;
}

SourceLocation Dictionary::location(const std::string& key) const {
    if (!key.empty()) {
        const YAML::Node n = node_[key];
        // a missing key is reported at its parent's position
        return {state_->file, node_[key] ? keyLine(key) : line_, fullKey(key)};
    }
    return {state_->file, line_, path_};
}

InputError Dictionary::error(const std::string& key, const std::string& message) const {
    return InputError(location(key), message);
}

void Dictionary::markRead(const std::string& key) const {
    state_->read.insert(fullKey(key));
    state_->known.insert(fullKey(key));
}

YAML::Node Dictionary::require(const std::string& key) const {
    const YAML::Node n = node_[key];
    if (!n) {
        std::string hint;
        const std::string close = closestMatch(key, keys());
        if (!close.empty())
            hint = fmt::format(" (found '{}': a typo?)", close);
        throw InputError(location(key), fmt::format("required key '{}' is missing{}", key, hint));
    }
    markRead(key);
    return n;
}

template <> bool Dictionary::get<bool>(const std::string& key) const {
    return scalarAs<bool>(require(key), location(key), "true or false");
}
template <> int Dictionary::get<int>(const std::string& key) const {
    return scalarAs<int>(require(key), location(key), "an integer");
}
template <> long Dictionary::get<long>(const std::string& key) const {
    return scalarAs<long>(require(key), location(key), "an integer");
}
template <> double Dictionary::get<double>(const std::string& key) const {
    return scalarAs<double>(require(key), location(key), "a number");
}
template <> std::string Dictionary::get<std::string>(const std::string& key) const {
    return scalarAs<std::string>(require(key), location(key), "a word");
}

template <class T>
static std::vector<T> sequenceAs(const YAML::Node& n, const SourceLocation& where, const char* expected) {
    if (!n.IsSequence())
        throw InputError(where, fmt::format("expected a list of {}, found {}", expected, typeName(n)));
    std::vector<T> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
        SourceLocation w = where;
        w.key += fmt::format("[{}]", i);
        if (n[i].Mark().line >= 0)
            w.line = n[i].Mark().line + 1;
        out.push_back(scalarAs<T>(n[i], w, expected));
    }
    return out;
}

template <> Vector Dictionary::get<Vector>(const std::string& key) const {
    const std::vector<double> v = sequenceAs<double>(require(key), location(key), "numbers");
    if (v.size() != 2 && v.size() != 3)
        throw InputError(location(key),
                         fmt::format("expected a vector of 2 or 3 numbers, found {}", v.size()));
    return Vector(v[0], v[1], v.size() == 3 ? v[2] : 0.0);
}
template <> std::vector<double> Dictionary::get<std::vector<double>>(const std::string& key) const {
    return sequenceAs<double>(require(key), location(key), "numbers");
}
template <> std::vector<int> Dictionary::get<std::vector<int>>(const std::string& key) const {
    return sequenceAs<int>(require(key), location(key), "integers");
}
template <> std::vector<std::string> Dictionary::get<std::vector<std::string>>(const std::string& key) const {
    return sequenceAs<std::string>(require(key), location(key), "words");
}
template <> std::vector<Vector> Dictionary::get<std::vector<Vector>>(const std::string& key) const {
    const YAML::Node n = require(key);
    if (!n.IsSequence())
        throw InputError(location(key), "expected a list of vectors, found " + typeName(n));
    std::vector<Vector> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
        SourceLocation w{state_->file, lineOf(n[i]), fullKey(key) + fmt::format("[{}]", i)};
        const std::vector<double> v = sequenceAs<double>(n[i], w, "numbers");
        if (v.size() != 2 && v.size() != 3)
            throw InputError(w, fmt::format("expected a vector of 2 or 3 numbers, found {}", v.size()));
        out.emplace_back(v[0], v[1], v.size() == 3 ? v[2] : 0.0);
    }
    return out;
}

double Dictionary::getInRange(const std::string& key, double lo, double hi) const {
    const double v = get<double>(key);
    if (!(v >= lo && v <= hi))
        throw InputError(location(key),
                         fmt::format("value {:g} is outside the allowed range [{:g}, {:g}]", v, lo, hi));
    return v;
}

double Dictionary::getInRangeOr(const std::string& key, double fallback, double lo, double hi) const {
    return has(key) ? getInRange(key, lo, hi) : fallback;
}

std::string Dictionary::getChoice(const std::string& key, const std::vector<std::string>& choices) const {
    const std::string v = get<std::string>(key);
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
        const std::string close = closestMatch(v, choices);
        throw InputError(location(key),
                         fmt::format("unknown value '{}'{}; valid choices are: {}", v,
                                     close.empty() ? "" : fmt::format(" (did you mean '{}'?)", close),
                                     fmt::join(choices, ", ")));
    }
    return v;
}

std::string Dictionary::getChoiceOr(const std::string& key, const std::string& fallback,
                                    const std::vector<std::string>& choices) const {
    return has(key) ? getChoice(key, choices) : fallback;
}

bool Dictionary::isSubDict(const std::string& key) const {
    const YAML::Node n = node_[key];
    return n && n.IsMap();
}

Dictionary Dictionary::subDict(const std::string& key) const {
    const YAML::Node n = require(key);
    if (n.IsNull()) // "key:" with nothing under it is an empty dictionary
        return Dictionary(state_, YAML::Node(YAML::NodeType::Map), fullKey(key), keyLine(key));
    if (!n.IsMap())
        throw InputError(location(key),
                         "expected a dictionary of 'key: value' entries, found " + typeName(n));
    return Dictionary(state_, n, fullKey(key), keyLine(key));
}

std::optional<Dictionary> Dictionary::optionalSubDict(const std::string& key) const {
    if (!has(key))
        return std::nullopt;
    return subDict(key);
}

std::vector<Dictionary> Dictionary::dictList(const std::string& key) const {
    const YAML::Node n = require(key);
    if (!n.IsSequence())
        throw InputError(location(key), "expected a list of dictionaries, found " + typeName(n));
    std::vector<Dictionary> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string p = fullKey(key) + fmt::format("[{}]", i);
        if (!n[i].IsMap())
            throw InputError(SourceLocation{state_->file, lineOf(n[i]), p},
                             "expected a dictionary of 'key: value' entries, found " + typeName(n[i]));
        out.push_back(Dictionary(state_, n[i], p, lineOf(n[i])));
    }
    return out;
}

void Dictionary::ignore(const std::string& key) const {
    if (!has(key))
        return;
    markRead(key);
    // collectUnread stops at the first unread level, so mark level by level until none is left
    for (std::vector<std::pair<std::string, YAML::Mark>> unread;; unread.clear()) {
        collectUnread(node_[key], fullKey(key), unread);
        if (unread.empty())
            break;
        for (const auto& [k, m] : unread)
            state_->read.insert(k);
    }
}

void Dictionary::collectUnread(const YAML::Node& n, const std::string& prefix,
                               std::vector<std::pair<std::string, YAML::Mark>>& out) const {
    if (n.IsMap()) {
        for (const auto& kv : n) {
            const std::string k = (prefix.empty() ? "" : prefix + ".") + kv.first.as<std::string>();
            if (!state_->read.count(k))
                out.emplace_back(k, kv.first.Mark());
            else
                collectUnread(kv.second, k, out);
        }
    } else if (n.IsSequence()) {
        for (std::size_t i = 0; i < n.size(); ++i)
            collectUnread(n[i], prefix + fmt::format("[{}]", i), out);
    }
}

void Dictionary::checkAllRead() const {
    std::vector<std::pair<std::string, YAML::Mark>> unread;
    collectUnread(node_, path_, unread);
    if (unread.empty())
        return;
    const auto& [key, mark] = unread.front();
    // Suggest among the sibling keys the program asked for.
    const auto dot = key.rfind('.');
    const std::string parent = dot == std::string::npos ? "" : key.substr(0, dot);
    const std::string leaf = dot == std::string::npos ? key : key.substr(dot + 1);
    std::vector<std::string> siblings;
    for (const auto& r : state_->known) {
        const auto d = r.rfind('.');
        const std::string rp = d == std::string::npos ? "" : r.substr(0, d);
        if (rp == parent)
            siblings.push_back(d == std::string::npos ? r : r.substr(d + 1));
    }
    const std::string close = closestMatch(leaf, siblings);
    throw InputError(SourceLocation{state_->file, mark.line + 1, key},
                     fmt::format("unknown key '{}'{}", leaf,
                                 close.empty() ? "" : fmt::format(" (did you mean '{}'?)", close)));
}

} // namespace dfdrl
