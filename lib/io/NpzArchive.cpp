#include "io/NpzArchive.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <numeric>
#include <sstream>

#include <fmt/format.h>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

static_assert(std::endian::native == std::endian::little, "the .npy members are written little-endian");

namespace dfdrl {

long NpyArray::size() const {
    return std::accumulate(shape.begin(), shape.end(), 1L, std::multiplies<long>());
}

namespace {

constexpr std::uint32_t localSignature = 0x04034b50, centralSignature = 0x02014b50, endSignature = 0x06054b50;
constexpr std::uint16_t dosDate1980 = (0 << 9) | (1 << 5) | 1; // 1980-01-01: a fixed date, reproducible files

std::uint32_t crc32(std::string_view bytes) {
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n) {
            std::uint32_t c = n;
            for (int k = 0; k < 8; ++k)
                c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    std::uint32_t c = 0xFFFFFFFFu;
    for (const unsigned char b : bytes)
        c = table[(c ^ b) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

template <class T> void put(std::string& out, T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

std::string npyBytes(const NpyArray& a) {
    if (static_cast<long>(a.values.size()) != a.size())
        throw Error(
            fmt::format("npz: an array of shape with {} entries holds {} values", a.size(), a.values.size()));
    std::string shape;
    for (const long n : a.shape)
        shape += fmt::format("{}, ", n);
    if (a.shape.size() > 1)
        shape.resize(shape.size() - 2); // "(3, 4)"; a 1-d shape keeps its comma: "(3,)"
    else if (!a.shape.empty())
        shape.resize(shape.size() - 1);
    std::string header = fmt::format("{{'descr': '{}', 'fortran_order': False, 'shape': ({}), }}",
                                     a.isFloat32 ? "<f4" : "<f8", shape);
    const std::size_t unpadded = 10 + header.size() + 1; // magic, version, length, header, '\n'
    header.append((64 - unpadded % 64) % 64, ' ');       // the data starts 64-byte aligned
    header += '\n';
    std::string out = "\x93NUMPY";
    out += '\x01';
    out += '\x00';
    put<std::uint16_t>(out, static_cast<std::uint16_t>(header.size()));
    out += header;
    for (const double v : a.values) {
        if (a.isFloat32)
            put<float>(out, static_cast<float>(v));
        else
            put<double>(out, v);
    }
    return out;
}

/// Reads the .npy format 1.0 in `bytes`; `where` names the archive and member for errors.
NpyArray parseNpy(std::string_view bytes, const std::string& where) {
    auto fail = [&](const std::string& what) { return IOError(fmt::format("{}: {}", where, what)); };
    if (bytes.size() < 10 || bytes.substr(0, 6) != "\x93NUMPY")
        throw fail("not an .npy array");
    if (bytes[6] != 1)
        throw fail(fmt::format(".npy format {}.{} (only 1.0 is read)", int(bytes[6]), int(bytes[7])));
    std::uint16_t headerLength;
    std::memcpy(&headerLength, bytes.data() + 8, 2);
    if (bytes.size() < 10u + headerLength)
        throw fail("truncated .npy header");
    const std::string header(bytes.substr(10, headerLength));
    auto value = [&](const std::string& key) {
        const auto k = header.find("'" + key + "':");
        if (k == std::string::npos)
            throw fail(fmt::format("the .npy header has no '{}'", key));
        std::size_t v = header.find_first_not_of(' ', k + key.size() + 3);
        const std::size_t end = header[v] == '(' ? header.find(')', v) + 1 : header.find_first_of(",}", v);
        return header.substr(v, end - v);
    };
    NpyArray a;
    const std::string descr = value("descr");
    if (descr == "'<f4'")
        a.isFloat32 = true;
    else if (descr == "'<f8'")
        a.isFloat32 = false;
    else
        throw fail(fmt::format("dtype {} (float32 '<f4' or float64 '<f8' are read)", descr));
    const bool fortran = value("fortran_order") == "True";
    std::string shape = value("shape");
    std::stringstream dims(shape.substr(1, shape.size() - 2));
    for (std::string n; std::getline(dims, n, ',');)
        if (n.find_first_not_of(' ') != std::string::npos)
            a.shape.push_back(std::stol(n));
    const std::size_t width = a.isFloat32 ? 4 : 8, count = static_cast<std::size_t>(a.size());
    if (bytes.size() != 10u + headerLength + count * width)
        throw fail(fmt::format("{} bytes of data for shape {} of {}-byte values",
                               bytes.size() - 10 - headerLength, shape, width));
    a.values.resize(count);
    const char* data = bytes.data() + 10 + headerLength;
    for (std::size_t k = 0; k < count; ++k) {
        if (a.isFloat32) {
            float f;
            std::memcpy(&f, data + 4 * k, 4);
            a.values[k] = f;
        } else {
            std::memcpy(&a.values[k], data + 8 * k, 8);
        }
    }
    if (fortran && a.shape.size() == 2) { // to C order
        std::vector<double> c(count);
        const long rows = a.shape[0], cols = a.shape[1];
        for (long i = 0; i < rows; ++i)
            for (long j = 0; j < cols; ++j)
                c[i * cols + j] = a.values[j * rows + i];
        a.values = std::move(c);
    } else if (fortran && a.shape.size() > 2) {
        throw fail("Fortran-ordered arrays of more than 2 dimensions are not read");
    }
    return a;
}

template <class T> T get(std::string_view bytes, std::size_t at) {
    T value;
    std::memcpy(&value, bytes.data() + at, sizeof(T));
    return value;
}

} // namespace

void writeNpz(const std::filesystem::path& file, const std::map<std::string, NpyArray>& arrays) {
    std::string out, central;
    for (const auto& [name, array] : arrays) {
        const std::string member = name + ".npy", data = npyBytes(array);
        const std::uint32_t crc = crc32(data), offset = static_cast<std::uint32_t>(out.size());
        const auto size = static_cast<std::uint32_t>(data.size());
        auto common = [&](std::string& s) { // version needed .. name length, shared by both headers
            put<std::uint16_t>(s, 20);
            put<std::uint16_t>(s, 0); // flags
            put<std::uint16_t>(s, 0); // stored
            put<std::uint16_t>(s, 0); // time
            put<std::uint16_t>(s, dosDate1980);
            put<std::uint32_t>(s, crc);
            put<std::uint32_t>(s, size);
            put<std::uint32_t>(s, size);
            put<std::uint16_t>(s, static_cast<std::uint16_t>(member.size()));
            put<std::uint16_t>(s, 0); // extra field length
        };
        put<std::uint32_t>(out, localSignature);
        common(out);
        out += member;
        out += data;
        put<std::uint32_t>(central, centralSignature);
        put<std::uint16_t>(central, 20); // made by
        common(central);
        put<std::uint16_t>(central, 0); // comment length
        put<std::uint16_t>(central, 0); // disk
        put<std::uint16_t>(central, 0); // internal attributes
        put<std::uint32_t>(central, 0); // external attributes
        put<std::uint32_t>(central, offset);
        central += member;
    }
    const auto centralOffset = static_cast<std::uint32_t>(out.size());
    out += central;
    put<std::uint32_t>(out, endSignature);
    put<std::uint16_t>(out, 0);
    put<std::uint16_t>(out, 0);
    put<std::uint16_t>(out, static_cast<std::uint16_t>(arrays.size()));
    put<std::uint16_t>(out, static_cast<std::uint16_t>(arrays.size()));
    put<std::uint32_t>(out, static_cast<std::uint32_t>(central.size()));
    put<std::uint32_t>(out, centralOffset);
    put<std::uint16_t>(out, 0);
    writeFileAtomically(file, out);
}

std::map<std::string, NpyArray> readNpz(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw IOError(fmt::format("{}: cannot be opened", file.string()));
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto fail = [&](const std::string& what) { return IOError(fmt::format("{}: {}", file.string(), what)); };
    // The end-of-central-directory record: the last 22 bytes unless the archive has a comment.
    std::size_t end = std::string::npos;
    if (bytes.size() >= 22) {
        const std::size_t lowest = bytes.size() > 22 + 65535 ? bytes.size() - 22 - 65535 : 0;
        for (std::size_t k = bytes.size() - 21; k-- > lowest;)
            if (get<std::uint32_t>(bytes, k) == endSignature) {
                end = k;
                break;
            }
    }
    if (end == std::string::npos)
        throw fail("not a zip archive (.npz): no end-of-central-directory record");
    const auto entries = get<std::uint16_t>(bytes, end + 10);
    std::size_t at = get<std::uint32_t>(bytes, end + 16);
    std::map<std::string, NpyArray> arrays;
    for (int e = 0; e < entries; ++e) {
        if (at + 46 > bytes.size() || get<std::uint32_t>(bytes, at) != centralSignature)
            throw fail("a corrupted central directory");
        const auto method = get<std::uint16_t>(bytes, at + 10);
        const auto crc = get<std::uint32_t>(bytes, at + 16);
        const auto size = get<std::uint32_t>(bytes, at + 20);
        const auto nameLength = get<std::uint16_t>(bytes, at + 28);
        const auto extraLength = get<std::uint16_t>(bytes, at + 30);
        const auto commentLength = get<std::uint16_t>(bytes, at + 32);
        const auto offset = get<std::uint32_t>(bytes, at + 42);
        const std::string member = bytes.substr(at + 46, nameLength);
        at += 46 + nameLength + extraLength + commentLength;
        const std::string where = fmt::format("{} member {}", file.string(), member);
        if (method != 0)
            throw IOError(fmt::format("{}: compressed (method {}); write the archive with np.savez, not "
                                      "np.savez_compressed",
                                      where, method));
        if (member.size() < 5 || member.substr(member.size() - 4) != ".npy")
            throw IOError(fmt::format("{}: not an .npy array", where));
        if (offset + 30u > bytes.size() || get<std::uint32_t>(bytes, offset) != localSignature)
            throw IOError(fmt::format("{}: a corrupted local header", where));
        const std::size_t data =
            offset + 30u + get<std::uint16_t>(bytes, offset + 26) + get<std::uint16_t>(bytes, offset + 28);
        if (data + size > bytes.size())
            throw IOError(fmt::format("{}: truncated", where));
        const std::string_view content(bytes.data() + data, size);
        if (crc32(content) != crc)
            throw IOError(fmt::format("{}: checksum mismatch (a corrupted file)", where));
        arrays[member.substr(0, member.size() - 4)] = parseNpy(content, where);
    }
    return arrays;
}

} // namespace dfdrl
