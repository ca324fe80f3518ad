#include "rl/BinaryFile.hpp"

#include "io/AtomicFile.hpp"

#include <cerrno>
#include <fcntl.h>
#include <fstream>
#include <unistd.h>

namespace dfdrl::rl {

namespace {
constexpr char magic[8] = {'D', 'F', 'D', 'R', 'L', '-', 'R', 'L'};
constexpr std::uint32_t formatVersion = 1;
constexpr std::size_t headerSize = 24;
constexpr std::size_t hashSize = 8;

const char* kindName(FileKind kind) {
    return kind == FileKind::checkpoint ? "checkpoint" : "policy";
}

} // namespace

std::uint64_t fnv1a64(const char* data, std::size_t size) {
    std::uint64_t h = 14695981039346656037ULL;
    for (std::size_t k = 0; k < size; ++k) {
        h ^= static_cast<unsigned char>(data[k]);
        h *= 1099511628211ULL;
    }
    return h;
}

BinaryWriter::BinaryWriter(FileKind kind) {
    bytes_.append(magic, sizeof magic);
    write<std::uint32_t>(formatVersion);
    write<std::uint32_t>(static_cast<std::uint32_t>(kind));
    write<std::uint64_t>(0); // payload size, filled by commit
}

void BinaryWriter::beginSection(std::string_view name) {
    DFDRL_ASSERT(openSection_ == 0);
    writeString(name);
    openSection_ = bytes_.size();
    write<std::uint64_t>(0);
}

void BinaryWriter::endSection() {
    DFDRL_ASSERT(openSection_ != 0);
    const std::uint64_t size = bytes_.size() - openSection_ - sizeof(std::uint64_t);
    std::memcpy(bytes_.data() + openSection_, &size, sizeof size);
    openSection_ = 0;
}

void BinaryWriter::writeString(std::string_view s) {
    write<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    bytes_.append(s);
}

void BinaryWriter::commit(const std::filesystem::path& file) {
    DFDRL_ASSERT(openSection_ == 0);
    const std::uint64_t payload = bytes_.size() - headerSize;
    std::memcpy(bytes_.data() + 16, &payload, sizeof payload);
    const std::uint64_t hash = fnv1a64(bytes_.data(), bytes_.size());
    write<std::uint64_t>(hash);
    writeFileAtomically(file, bytes_);
    bytes_.resize(bytes_.size() - hashSize); // the writer stays usable (more sections, another commit)
}

BinaryReader::BinaryReader(const std::filesystem::path& file, FileKind kind) : file_(file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw IOError(systemError(file, "cannot open"));
    bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad())
        throw IOError(systemError(file, "read failed"));

    if (bytes_.size() < headerSize || std::memcmp(bytes_.data(), magic, sizeof magic) != 0)
        throw IOError(fmt::format("{}: not a dfdrl {} file (bad magic number or shorter than its header)",
                                  file.string(), kindName(kind)));
    position_ = sizeof magic;
    end_ = headerSize;
    const auto version = read<std::uint32_t>();
    if (version != formatVersion)
        throw IOError(fmt::format("{}: format version {}, this build reads version {}", file.string(),
                                  version, formatVersion));
    const auto storedKind = read<std::uint32_t>();
    if (storedKind != static_cast<std::uint32_t>(kind))
        throw IOError(fmt::format("{}: this is not a {} file", file.string(), kindName(kind)));
    const auto payload = read<std::uint64_t>();
    const std::uint64_t expected = headerSize + payload + hashSize;
    if (bytes_.size() != expected)
        throw IOError(fmt::format("{}: truncated or padded: {} bytes where the header announces {}",
                                  file.string(), bytes_.size(), expected));
    std::uint64_t storedHash;
    std::memcpy(&storedHash, bytes_.data() + headerSize + payload, hashSize);
    if (storedHash != fnv1a64(bytes_.data(), headerSize + payload))
        throw IOError(fmt::format("{}: corrupted (checksum mismatch)", file.string()));
    end_ = headerSize + payload;
}

void BinaryReader::enterSection(std::string_view name) {
    section_.clear();
    const std::string found = readString();
    if (found != name)
        fail(fmt::format("found section '{}' where '{}' was expected", found, name));
    const auto size = read<std::uint64_t>();
    if (size > end_ - position_)
        fail(fmt::format("section '{}' runs past the end of the file", name));
    section_ = name;
    end_ = position_ + size;
}

bool BinaryReader::nextSectionIs(std::string_view name) const {
    std::uint32_t n = 0;
    if (end_ - position_ < sizeof n)
        return false;
    std::memcpy(&n, bytes_.data() + position_, sizeof n);
    return n == name.size() && end_ - position_ - sizeof n >= n &&
           std::string_view(bytes_.data() + position_ + sizeof n, n) == name;
}

void BinaryReader::leaveSection() {
    if (position_ != end_)
        fail(fmt::format("{} unread bytes at the end of the section", end_ - position_));
    section_.clear();
    end_ = bytes_.size() - hashSize;
}

std::string BinaryReader::readString() {
    const auto n = read<std::uint32_t>();
    return std::string(take(n), n);
}

void BinaryReader::fail(const std::string& what) const {
    if (section_.empty())
        throw IOError(fmt::format("{}: {}", file_.string(), what));
    throw IOError(fmt::format("{}: section '{}': {}", file_.string(), section_, what));
}

const char* BinaryReader::take(std::size_t n) {
    if (n > end_ - position_)
        fail(fmt::format("needs {} more bytes, only {} left", n, end_ - position_));
    const char* p = bytes_.data() + position_;
    position_ += n;
    return p;
}

} // namespace dfdrl::rl
