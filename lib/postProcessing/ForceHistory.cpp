#include "postProcessing/ForceHistory.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/Error.hpp"
#include "core/Log.hpp"

namespace dfdrl {

namespace {

std::vector<std::string> splitWhitespace(const std::string& line) {
    std::vector<std::string> tokens;
    std::istringstream in(line);
    std::string token;
    while (in >> token)
        tokens.push_back(token);
    return tokens;
}

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos)
        return "";
    const auto last = s.find_last_not_of(" \t\r");
    return s.substr(first, last - first + 1);
}

std::optional<double> parseNumber(const std::string& token) {
    double value = 0.0;
    const char* begin = token.data();
    const char* end = begin + token.size();
    if (begin != end &&
        *begin == '+') // from_chars rejects a leading '+', C's printf never writes one but people do
        ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end)
        return std::nullopt;
    return value;
}

// Times that differ by less than this (relative) are the same time: the files store 10 significant digits.
double timeTolerance(double t) {
    return 1e-9 * std::max(1.0, std::abs(t));
}
bool sameOrLater(double t, double start) {
    return t >= start - timeTolerance(start);
}
bool sameOrEarlier(double t, double start) {
    return t <= start + timeTolerance(start);
}

} // namespace

ForceHistory ForceHistory::readFile(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in)
        throw IOError(fmt::format("cannot read '{}'", file.string()));
    ForceHistory h;
    h.sources_.push_back(file);
    const std::string fileName = file.string();

    std::string lastComment;
    int lastCommentLine = 0;
    std::optional<std::size_t> timeColumn;
    std::vector<std::string> columns; // all of them, Time included
    std::vector<std::vector<double>> rows;
    int lineNo = 0;
    std::string line;
    while (std::getline(in, line)) {
        ++lineNo;
        // A run killed while writing leaves a last row without its newline: drop it with a warning
        // rather than refusing the whole history.
        const bool lastLineUnterminated = in.eof();
        const std::string text = trim(line);
        if (text.empty())
            continue;
        if (text.front() == '#') {
            if (!columns.empty())
                continue; // comments after the data started do not rename the columns
            lastComment = trim(text.substr(1));
            lastCommentLine = lineNo;
            const auto colon = lastComment.find(':');
            if (colon != std::string::npos)
                h.metadata_[trim(lastComment.substr(0, colon))] = trim(lastComment.substr(colon + 1));
            continue;
        }
        if (columns.empty()) {
            // The first data row: the last comment line was the column names.
            columns = splitWhitespace(lastComment);
            const SourceLocation header{fileName, lastCommentLine, ""};
            if (columns.empty())
                throw InputError(SourceLocation{fileName, lineNo, ""},
                                 "data before a header line naming the columns (# Time\\tCd\\t...)");
            const auto it = std::find(columns.begin(), columns.end(), "Time");
            if (it == columns.end())
                throw InputError(header, fmt::format("the header names no 'Time' column (columns: {})",
                                                     fmt::join(columns, " ")));
            timeColumn = static_cast<std::size_t>(it - columns.begin());
            h.headers_.push_back({header.str(), {}});
            for (const std::string& c : columns)
                if (c != "Time")
                    h.names_.push_back(c);
            h.headers_.back().columns = h.names_;
            h.values_.assign(h.names_.size(), {});
        }
        const std::vector<std::string> tokens = splitWhitespace(text);
        std::vector<double> row;
        std::string problem;
        if (tokens.size() != columns.size())
            problem = fmt::format("the row has {} values but the header (line {}) names {} columns",
                                  tokens.size(), lastCommentLine, columns.size());
        for (std::size_t i = 0; problem.empty() && i < tokens.size(); ++i) {
            const std::optional<double> v = parseNumber(tokens[i]);
            if (!v)
                problem = fmt::format("'{}' (column {}) is not a number", tokens[i], columns[i]);
            else
                row.push_back(*v);
        }
        if (problem.empty() && !h.time_.empty() && !(row[*timeColumn] > h.time_.back()))
            problem = fmt::format("time {} does not follow the previous row's {}", row[*timeColumn],
                                  h.time_.back());
        if (!problem.empty()) {
            if (lastLineUnterminated) {
                log::warning("{}:{}: ignoring the incomplete last row ({})", fileName, lineNo, problem);
                break;
            }
            throw InputError(SourceLocation{fileName, lineNo, ""}, problem);
        }
        h.time_.push_back(row[*timeColumn]);
        std::size_t c = 0;
        for (std::size_t i = 0; i < row.size(); ++i)
            if (i != *timeColumn)
                h.values_[c++].push_back(row[i]);
    }
    if (columns.empty()) {
        // No data: still report the columns if there is a header, so that an empty file from a run that
        // just started is not mistaken for a broken one.
        columns = splitWhitespace(lastComment);
        if (std::find(columns.begin(), columns.end(), "Time") == columns.end())
            throw InputError(SourceLocation{fileName, std::max(lineNo, 1), ""},
                             "no header line naming the columns (# Time\\tCd\\t...) and no data");
        h.headers_.push_back({SourceLocation{fileName, lastCommentLine, ""}.str(), {}});
        for (const std::string& c : columns)
            if (c != "Time")
                h.names_.push_back(c);
        h.headers_.back().columns = h.names_;
        h.values_.assign(h.names_.size(), {});
    }
    h.startTime_ = h.time_.empty() ? 0.0 : h.time_.front();
    return h;
}

ForceHistory ForceHistory::readFunctionObject(const std::filesystem::path& caseRoot,
                                              const std::string& function, const std::string& fileName) {
    const std::filesystem::path dir = caseRoot / "postProcessing" / function;
    std::vector<std::pair<double, std::filesystem::path>> files;
    if (std::filesystem::is_directory(dir)) {
        for (const auto& entry : std::filesystem::directory_iterator(dir)) {
            if (!entry.is_directory())
                continue;
            const std::optional<double> start = parseNumber(entry.path().filename().string());
            if (!start)
                continue; // spectrum/ and other outputs of the post-processing utilities
            const std::filesystem::path file = entry.path() / fileName;
            if (std::filesystem::exists(file))
                files.emplace_back(*start, file);
            else
                log::warning("'{}' has no {}: skipped", entry.path().string(), fileName);
        }
    }
    if (files.empty())
        throw IOError(fmt::format("no force history: '{}' does not exist (expected {}/<startTime>/{})",
                                  (dir / "0" / fileName).string(), dir.string(), fileName));
    std::sort(files.begin(), files.end());
    std::vector<ForceHistory> parts;
    for (const auto& [start, file] : files) {
        ForceHistory part = readFile(file);
        part.startTime_ = start;
        parts.push_back(std::move(part));
    }
    return merge(parts);
}

ForceHistory ForceHistory::merge(const std::vector<ForceHistory>& parts) {
    if (parts.empty())
        throw Error("ForceHistory::merge: no histories");
    if (parts.size() == 1)
        return parts.front();
    ForceHistory m;
    m.startTime_ = parts.front().startTime_;
    // The columns every part has, in the first part's order.
    for (const std::string& name : parts.front().names_)
        if (std::all_of(parts.begin(), parts.end(), [&](const ForceHistory& p) { return p.hasColumn(name); }))
            m.names_.push_back(name);
    m.values_.assign(m.names_.size(), {});
    for (const ForceHistory& part : parts) {
        // A later start supersedes what the earlier runs wrote after its start time, and from its
        // first row on. A restart writes no row at its start time (that state was recorded by the
        // run that wrote it), so the earlier run's row there is kept: every sample exactly once.
        std::size_t keep = m.time_.size();
        while (keep > 0 && !sameOrEarlier(m.time_[keep - 1], part.startTime_))
            --keep;
        if (!part.time_.empty())
            while (keep > 0 && sameOrLater(m.time_[keep - 1], part.time_.front()))
                --keep;
        m.time_.resize(keep);
        for (auto& v : m.values_)
            v.resize(keep);
        m.time_.insert(m.time_.end(), part.time_.begin(), part.time_.end());
        for (std::size_t c = 0; c < m.names_.size(); ++c) {
            const std::vector<double>& src = part.column(m.names_[c]);
            m.values_[c].insert(m.values_[c].end(), src.begin(), src.end());
        }
        m.sources_.insert(m.sources_.end(), part.sources_.begin(), part.sources_.end());
        m.headers_.insert(m.headers_.end(), part.headers_.begin(), part.headers_.end());
        for (const auto& [k, v] : part.metadata_)
            m.metadata_[k] = v;
    }
    return m;
}

bool ForceHistory::hasColumn(const std::string& name) const {
    return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& ForceHistory::column(const std::string& name) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    if (it != names_.end())
        return values_[static_cast<std::size_t>(it - names_.begin())];
    // Name the first file whose header lacks it (after a merge, others may have it).
    for (const Header& h : headers_)
        if (std::find(h.columns.begin(), h.columns.end(), name) == h.columns.end())
            throw InputError(fmt::format("{}: no column '{}' (columns: Time {})", h.location, name,
                                         fmt::join(h.columns, " ")));
    throw InputError(fmt::format("{}: no column '{}' (columns: Time {})", describeSources(), name,
                                 fmt::join(names_, " ")));
}

void ForceHistory::requireColumns(const std::vector<std::string>& names) const {
    for (const std::string& n : names)
        column(n);
}

ForceHistory ForceHistory::window(double from, double to) const {
    ForceHistory w;
    w.names_ = names_;
    w.values_.assign(names_.size(), {});
    w.metadata_ = metadata_;
    w.sources_ = sources_;
    w.headers_ = headers_;
    for (std::size_t i = 0; i < time_.size(); ++i) {
        if (time_[i] < from || time_[i] > to)
            continue;
        w.time_.push_back(time_[i]);
        for (std::size_t c = 0; c < names_.size(); ++c)
            w.values_[c].push_back(values_[c][i]);
    }
    if (w.time_.empty())
        throw InputError(fmt::format("{}: no samples in the window [{}, {}] (the history covers [{}, {}])",
                                     describeSources(), from, to, time_.empty() ? 0.0 : time_.front(),
                                     time_.empty() ? 0.0 : time_.back()));
    w.startTime_ = w.time_.front();
    return w;
}

std::optional<double> ForceHistory::metadataNumber(const std::string& key) const {
    const auto it = metadata_.find(key);
    if (it == metadata_.end())
        return std::nullopt;
    return parseNumber(it->second);
}

std::string ForceHistory::describeSources() const {
    std::vector<std::string> names;
    for (const auto& s : sources_)
        names.push_back(s.string());
    return fmt::format("{}", fmt::join(names, ", "));
}

} // namespace dfdrl
