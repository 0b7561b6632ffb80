#pragma once
// Minimal NumPy .npy I/O for float32 arrays (the completion data set and network I/O).
// Format version 1.0: magic "\x93NUMPY", 1, 0, uint16 little-endian header length, then an ASCII
// dict {'descr': '<f4', 'fortran_order': False, 'shape': (...), } padded with spaces and a final
// '\n' so that the data starts at a multiple of 64 bytes; data little-endian float32, C order.
#include <cstddef>
#include <string>
#include <vector>

namespace mapnbv {

// Throws InputError naming `path` when product(shape) != data.size() or the file can't be written.
void writeNpyFloat32(const std::string& path, const std::vector<float>& data, const std::vector<std::size_t>& shape);

// Reads a '<f4', C-order .npy (versions 1.0, 2.0 and 3.0 headers are accepted). Throws
// InputError naming `path` on a missing/truncated file, bad magic, other dtypes or fortran order.
std::vector<float> readNpyFloat32(const std::string& path, std::vector<std::size_t>* shape);

}  // namespace mapnbv
