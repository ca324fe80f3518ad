#pragma once
// NumPy's .npz archives of float arrays, the subset np.savez writes and np.load reads: a zip file of
// uncompressed ("stored") members NAME.npy, each an .npy file of format 1.0 (little-endian float32
// or float64, C or Fortran order).  This is how policies leave the project for other frameworks
// (rl/PolicyExport.hpp), so only what NumPy itself writes by default is read: a compressed member
// (np.savez_compressed) or another dtype is an IOError naming the archive and the member.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace dfdrl {

/// One array: its shape and its values in C (row-major) order, as doubles.
struct NpyArray {
    std::vector<long> shape;
    std::vector<double> values;
    bool isFloat32 = true; // the dtype it was stored with (written: as asked; read: as found)
    long size() const;
};

/// Writes `arrays` (name without ".npy" → array) to `file` atomically.
void writeNpz(const std::filesystem::path& file, const std::map<std::string, NpyArray>& arrays);
/// Reads every member of an archive np.savez (or writeNpz) wrote.
std::map<std::string, NpyArray> readNpz(const std::filesystem::path& file);

} // namespace dfdrl
