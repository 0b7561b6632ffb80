#include "mapnbv/completion/npy_io.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "mapnbv/common/errors.h"

namespace mapnbv {

namespace {
const char kMagic[] = "\x93NUMPY";  // 6 bytes

std::string shapeString(const std::vector<std::size_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    s += std::to_string(shape[i]);
    if (shape.size() == 1 || i + 1 < shape.size()) s += shape.size() == 1 ? "," : ", ";
  }
  return s + ")";
}

std::size_t product(const std::vector<std::size_t>& shape) {
  std::size_t n = 1;
  for (auto d : shape) n *= d;
  return n;
}

// Value text after 'key': in the header dict (up to the next ',' outside parentheses or '}').
std::string dictValue(const std::string& header, const std::string& key, const std::string& path) {
  const std::string k = "'" + key + "'";
  std::size_t pos = header.find(k);
  if (pos == std::string::npos) throw InputError(path, "npy header has no " + k + " entry: " + header);
  pos = header.find(':', pos + k.size());
  if (pos == std::string::npos) throw InputError(path, "malformed npy header: " + header);
  ++pos;
  int depth = 0;
  std::size_t end = pos;
  for (; end < header.size(); ++end) {
    const char c = header[end];
    if (c == '(') ++depth;
    else if (c == ')') --depth;
    else if ((c == ',' || c == '}') && depth == 0) break;
  }
  std::string v = header.substr(pos, end - pos);
  const auto a = v.find_first_not_of(" \t"), b = v.find_last_not_of(" \t");
  return a == std::string::npos ? "" : v.substr(a, b - a + 1);
}
}  // namespace

void writeNpyFloat32(const std::string& path, const std::vector<float>& data, const std::vector<std::size_t>& shape) {
  if (product(shape) != data.size())
    throw InputError(path, "npy shape " + shapeString(shape) + " has " + std::to_string(product(shape)) +
                               " elements but the data has " + std::to_string(data.size()));
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': " + shapeString(shape) + ", }";
  // magic(6) + version(2) + header_len(2) + header + '\n' must be a multiple of 64.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  if (header.size() > 65535) throw InputError(path, "npy header too long for format 1.0");
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw InputError(path, "cannot open for writing");
  const std::uint16_t hl = static_cast<std::uint16_t>(header.size());
  const unsigned char pre[10] = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, static_cast<unsigned char>(hl & 0xff),
                                 static_cast<unsigned char>(hl >> 8)};
  f.write(reinterpret_cast<const char*>(pre), 10);
  f.write(header.data(), static_cast<std::streamsize>(header.size()));
  // Explicit little-endian bytes, independent of the host byte order.
  std::vector<unsigned char> buf;
  const std::size_t chunk = 1 << 16;
  for (std::size_t i = 0; i < data.size(); i += chunk) {
    const std::size_t n = std::min(chunk, data.size() - i);
    buf.resize(n * 4);
    for (std::size_t j = 0; j < n; ++j) {
      std::uint32_t u;
      std::memcpy(&u, &data[i + j], 4);
      for (int b = 0; b < 4; ++b) buf[4 * j + b] = static_cast<unsigned char>(u >> (8 * b));
    }
    f.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
  }
  f.close();
  if (!f) throw InputError(path, "write failed (disk full?)");
}

std::vector<float> readNpyFloat32(const std::string& path, std::vector<std::size_t>* shape) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "cannot open npy file (missing or unreadable)");
  unsigned char pre[8];
  if (!f.read(reinterpret_cast<char*>(pre), 8) || std::memcmp(pre, kMagic, 6) != 0)
    throw InputError(path, "not a NumPy .npy file (bad magic)");
  const int major = pre[6];
  std::size_t header_len = 0;
  if (major == 1) {
    unsigned char l[2];
    if (!f.read(reinterpret_cast<char*>(l), 2)) throw InputError(path, "truncated npy header");
    header_len = l[0] | (static_cast<std::size_t>(l[1]) << 8);
  } else if (major == 2 || major == 3) {
    unsigned char l[4];
    if (!f.read(reinterpret_cast<char*>(l), 4)) throw InputError(path, "truncated npy header");
    header_len = l[0] | (static_cast<std::size_t>(l[1]) << 8) | (static_cast<std::size_t>(l[2]) << 16) |
                 (static_cast<std::size_t>(l[3]) << 24);
  } else {
    throw InputError(path, "unsupported npy format version " + std::to_string(major) + "." + std::to_string(pre[7]));
  }
  std::string header(header_len, '\0');
  if (!f.read(&header[0], static_cast<std::streamsize>(header_len))) throw InputError(path, "truncated npy header");

  const std::string descr = dictValue(header, "descr", path);
  if (descr != "'<f4'" && descr != "\"<f4\"")
    throw InputError(path, "npy dtype is " + descr + ", expected '<f4' (little-endian float32)");
  const std::string fortran = dictValue(header, "fortran_order", path);
  if (fortran != "False") throw InputError(path, "npy array is in Fortran order; only C order is supported");
  std::string s = dictValue(header, "shape", path);
  if (s.size() < 2 || s.front() != '(' || s.back() != ')') throw InputError(path, "malformed npy shape " + s);
  std::vector<std::size_t> dims;
  std::stringstream ss(s.substr(1, s.size() - 2));
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto a = item.find_first_not_of(" \t"), b = item.find_last_not_of(" \t");
    if (a == std::string::npos) continue;  // trailing comma of a 1-tuple
    const std::string t = item.substr(a, b - a + 1);
    if (t.find_first_not_of("0123456789") != std::string::npos) throw InputError(path, "malformed npy shape " + s);
    dims.push_back(static_cast<std::size_t>(std::stoull(t)));
  }
  const std::size_t count = product(dims);
  std::vector<unsigned char> buf(count * 4);
  if (count && !f.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size())))
    throw InputError(path, "truncated npy data: expected " + std::to_string(count) + " float32 values for shape " + s);
  std::vector<float> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t u = 0;
    for (int b = 0; b < 4; ++b) u |= static_cast<std::uint32_t>(buf[4 * i + b]) << (8 * b);
    std::memcpy(&out[i], &u, 4);
  }
  if (shape) *shape = dims;
  return out;
}

}  // namespace mapnbv
