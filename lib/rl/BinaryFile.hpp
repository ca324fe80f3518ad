#pragma once
// The binary container of checkpoints and policy files.
//
//   offset 0   magic "DFDRL-RL" (8 bytes)
//          8   uint32 format version, uint32 file kind (checkpoint / policy)
//         16   uint64 payload size P
//         24   payload: sections, each  uint32 name length, name, uint64 size, bytes
//     24 + P   uint64 FNV-1a hash of bytes [0, 24 + P)
// Numbers are little-endian (the host order, checked at compile time); matrices are stored as int64 rows,
// int64 cols, uint8 element size, then the column-major data.  A reader checks the size first (a truncated
// file), then the hash (a corrupted one), then every section name and size, so each failure is an IOError
// that names the file and what was wrong.  Files are written atomically: to "name.tmp" in the same folder,
// fsync'ed, then renamed over the destination, so a crash never leaves a half-written checkpoint.
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>

#include <Eigen/Core>

#include "core/Error.hpp"

namespace dfdrl::rl {

static_assert(std::endian::native == std::endian::little, "the file format assumes a little-endian host");

enum class FileKind : std::uint32_t { checkpoint = 1, policy = 2 };

/// FNV-1a, 64-bit (Fowler, Noll & Vo).
std::uint64_t fnv1a64(const char* data, std::size_t size);

class BinaryWriter {
public:
    explicit BinaryWriter(FileKind kind);

    /// Sections are flat: begin, write, end, then the next one.
    void beginSection(std::string_view name);
    void endSection();

    template <class T> void write(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
    }
    void writeString(std::string_view s);
    /// A rows x cols column-major array (a matrix, or its first columns).
    template <class S> void writeArray(const S* data, Eigen::Index rows, Eigen::Index cols) {
        write<std::int64_t>(rows);
        write<std::int64_t>(cols);
        write<std::uint8_t>(sizeof(S));
        bytes_.append(reinterpret_cast<const char*>(data), sizeof(S) * rows * cols);
    }
    template <class Derived> void writeMatrix(const Eigen::PlainObjectBase<Derived>& m) {
        writeArray(m.data(), m.rows(), m.cols());
    }

    /// Closes the container (size and hash) and writes it atomically.
    void commit(const std::filesystem::path& file);

private:
    std::string bytes_;
    std::size_t openSection_ = 0; // offset of the open section's size field; 0 = none open
};

class BinaryReader {
public:
    /// Reads and checks the whole file (size, magic, version, kind, hash).
    BinaryReader(const std::filesystem::path& file, FileKind kind);

    /// Enters the next section, which must be called `name`.
    void enterSection(std::string_view name);
    /// Whether the next section is called `name` (for sections that older files do not have).
    bool nextSectionIs(std::string_view name) const;
    /// Leaves the current section, which must have been read to its end.
    void leaveSection();

    template <class T> T read() {
        static_assert(std::is_trivially_copyable_v<T>);
        T value;
        std::memcpy(&value, take(sizeof(T)), sizeof(T));
        return value;
    }
    std::string readString();
    /// Reads an array written by writeArray that must be rows x cols (also checks the element type).
    template <class S> void readArray(S* data, Eigen::Index rows, Eigen::Index cols) {
        const auto r = read<std::int64_t>();
        const auto c = read<std::int64_t>();
        const auto elementSize = read<std::uint8_t>();
        if (r != rows || c != cols || elementSize != sizeof(S))
            fail(fmt::format(
                "a {}x{} array of {}-byte numbers where a {}x{} array of {}-byte numbers was expected", r, c,
                elementSize, rows, cols, sizeof(S)));
        std::memcpy(data, take(sizeof(S) * rows * cols), sizeof(S) * rows * cols);
    }
    template <class Derived>
    void readMatrix(Eigen::PlainObjectBase<Derived>& m, Eigen::Index rows, Eigen::Index cols) {
        m.resize(rows, cols);
        readArray(m.data(), rows, cols);
    }

    /// Throws IOError "file: section 'name': what".
    [[noreturn]] void fail(const std::string& what) const;
    const std::filesystem::path& file() const { return file_; }

private:
    const char* take(std::size_t n);

    std::filesystem::path file_;
    std::string bytes_;
    std::size_t position_ = 0;
    std::size_t end_ = 0; // end of the current section (or of the payload)
    std::string section_;
};

} // namespace dfdrl::rl
