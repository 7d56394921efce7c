// PLY / NPY writers. Values are serialised byte by byte in little-endian order whatever the host is.
#include "planet/mesh_export.h"

#include "io/atomic_write.h"
#include "planet/planet_density.h"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

namespace terranaut::planet {
namespace {

void putU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}
void putF32(std::string& out, float f) {
  putU32(out, std::bit_cast<std::uint32_t>(f));
}

bool fail(std::string* error, const std::string& message) {
  if (error)
    *error = message;
  return false;
}

// Unique temporary + fsync + rename (io/atomic_write.h); staged while the app's OutputBatch is alive.
bool writeAtomically(const std::filesystem::path& path, const std::string& bytes, std::string* error) {
  if (path.empty())
    return fail(error, "empty output path");
  return io::writeFileAtomic(path, bytes, error);
}

} // namespace

bool writePly(const std::filesystem::path& path, const std::vector<MeshVertex>& soup, std::string* error) {
  if (soup.size() % 3 != 0)
    return fail(error, "triangle soup size " + std::to_string(soup.size()) + " is not a multiple of 3");
  if (soup.size() > 0xFFFFFFF0u)
    return fail(error, "too many vertices for 32-bit PLY indices");
  const std::size_t faces = soup.size() / 3;
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment terranaut marching-cubes mesh\n";
  out += "element vertex " + std::to_string(soup.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "element face " + std::to_string(faces) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + soup.size() * 24 + faces * 13);
  for (const MeshVertex& v : soup) {
    for (int k = 0; k < 3; ++k)
      putF32(out, v.position[k]);
    for (int k = 0; k < 3; ++k)
      putF32(out, v.normal[k]);
  }
  for (std::size_t f = 0; f < faces; ++f) {
    out.push_back(3);
    for (std::size_t k = 0; k < 3; ++k)
      putU32(out, static_cast<std::uint32_t>(3 * f + k));
  }
  return writeAtomically(path, out, error);
}

bool writeNpy(const std::filesystem::path& path, const float* data, int n, std::string* error) {
  if (data == nullptr || n <= 0)
    return fail(error, "no density data to write");
  const std::string dim = std::to_string(n);
  std::string header =
      "{'descr': '<f4', 'fortran_order': False, 'shape': (" + dim + ", " + dim + ", " + dim + "), }";
  // Magic (6) + version (2) + length (2) + header must be a multiple of 64, ending in '\n'.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(static_cast<char>(header.size() & 0xFF));
  out.push_back(static_cast<char>((header.size() >> 8) & 0xFF));
  out += header;
  const std::size_t count = static_cast<std::size_t>(n) * n * n;
  out.reserve(out.size() + count * 4);
  for (std::size_t i = 0; i < count; ++i)
    putF32(out, data[i]);
  return writeAtomically(path, out, error);
}

bool writeNpy(const std::filesystem::path& path, const PlanetDensity& density, std::string* error) {
  return writeNpy(path, density.data().data(), density.size(), error);
}

} // namespace terranaut::planet
