// PLY and NPY writers: read the files back, parse the headers, check payloads; failures leave no files.
#include "planet/cpu_marcher.h"
#include "planet/mesh_export.h"
#include "planet/planet_density.h"

#include "common/test_paths.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

namespace terranaut::planet {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::uint32_t le32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}
float leF32(const std::string& s, std::size_t at) {
  const std::uint32_t u = le32(s, at);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

fs::path freshPath(const std::string& name) {
  const fs::path p = testing::outputDir() / "planet" / name;
  fs::create_directories(p.parent_path());
  fs::remove(p);
  return p;
}

TEST(MeshExport, PlyRoundTrip) {
  PlanetDensity d(32);
  d.generate(3);
  const std::vector<MeshVertex> soup = marchCubes(d);
  ASSERT_FALSE(soup.empty());
  const fs::path path = freshPath("mesh.ply");
  std::string error;
  ASSERT_TRUE(writePly(path, soup, &error)) << error;
  EXPECT_FALSE(fs::exists(fs::path(path.string() + ".tmp")));

  const std::string bytes = readAll(path);
  const std::size_t end = bytes.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(header, line))
    lines.push_back(line);
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[0], "ply");
  EXPECT_EQ(lines[1], "format binary_little_endian 1.0");
  std::size_t vertices = 0, faces = 0, properties = 0;
  for (const std::string& l : lines) {
    std::istringstream ls(l);
    std::string a, b;
    ls >> a >> b;
    if (a == "element" && b == "vertex")
      ls >> vertices;
    if (a == "element" && b == "face")
      ls >> faces;
    if (a == "property" && b == "float")
      ++properties;
  }
  EXPECT_EQ(vertices, soup.size());
  EXPECT_EQ(faces, soup.size() / 3);
  EXPECT_EQ(properties, 6u);
  const std::size_t body = end + std::strlen("end_header\n");
  ASSERT_EQ(bytes.size(), body + vertices * 24 + faces * 13);

  for (std::size_t i : {std::size_t{0}, soup.size() / 2, soup.size() - 1}) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(leF32(bytes, body + i * 24 + 4 * k), soup[i].position[k]);
      EXPECT_EQ(leF32(bytes, body + i * 24 + 12 + 4 * k), soup[i].normal[k]);
    }
  }
  const std::size_t faceAt = body + vertices * 24;
  for (std::size_t f : {std::size_t{0}, faces - 1}) {
    EXPECT_EQ(static_cast<unsigned char>(bytes[faceAt + f * 13]), 3u);
    for (std::uint32_t k = 0; k < 3; ++k)
      EXPECT_EQ(le32(bytes, faceAt + f * 13 + 1 + 4 * k), 3 * f + k);
  }
}

TEST(MeshExport, NpyRoundTripInZYXOrder) {
  PlanetDensity d(33);
  d.generate(8);
  d.at(1, 2, 3) = 123.5f; // a marker with distinct indices, to pin the axis order
  const fs::path path = freshPath("density.npy");
  std::string error;
  ASSERT_TRUE(writeNpy(path, d, &error)) << error;

  const std::string bytes = readAll(path);
  ASSERT_GE(bytes.size(), 10u);
  EXPECT_EQ(bytes.substr(0, 6), std::string("\x93NUMPY", 6));
  EXPECT_EQ(bytes[6], 1);
  EXPECT_EQ(bytes[7], 0);
  const std::size_t headerLen =
      static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
  EXPECT_EQ((10 + headerLen) % 64, 0u);
  const std::string header = bytes.substr(10, headerLen);
  EXPECT_EQ(header.back(), '\n');
  EXPECT_NE(header.find("'descr': '<f4'"), std::string::npos) << header;
  EXPECT_NE(header.find("'fortran_order': False"), std::string::npos) << header;
  EXPECT_NE(header.find("'shape': (33, 33, 33)"), std::string::npos) << header;
  const int n = d.size();
  ASSERT_EQ(bytes.size(), 10 + headerLen + static_cast<std::size_t>(n) * n * n * 4);
  // C order of shape (z, y, x): flat index ((z * n) + y) * n + x.
  auto element = [&](int z, int y, int x) {
    return leF32(bytes, 10 + headerLen + 4 * (static_cast<std::size_t>(z * n + y) * n + x));
  };
  EXPECT_EQ(element(3, 2, 1), 123.5f);
  EXPECT_EQ(element(20, 5, 9), d.at(9, 5, 20));
  EXPECT_EQ(element(0, 0, 0), kBorderDensity);
  EXPECT_EQ(0, std::memcmp(bytes.data() + 10 + headerLen, d.data().data(),
                           d.data().size() * 4)); // little-endian host
}

TEST(MeshExport, FailuresReportAndLeaveNoFiles) {
  const fs::path dir = testing::outputDir() / "planet" / "no_such_dir";
  fs::remove_all(dir);
  std::string error;
  EXPECT_FALSE(writeNpy(dir / "x.npy", std::vector<float>(8, 1.0f).data(), 2, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(fs::exists(dir));

  // The target is a non-empty directory: the rename fails and the temporary must be cleaned up.
  const fs::path blocker = testing::outputDir() / "planet" / "blocker.ply";
  fs::remove_all(blocker);
  fs::create_directories(blocker / "inside");
  error.clear();
  const std::vector<MeshVertex> tri(3, MeshVertex{glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 1, 0)});
  EXPECT_FALSE(writePly(blocker, tri, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(fs::exists(fs::path(blocker.string() + ".tmp")));
  EXPECT_TRUE(fs::is_directory(blocker));

  error.clear();
  EXPECT_FALSE(writePly(freshPath("bad.ply"), std::vector<MeshVertex>(4), &error)); // not whole triangles
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(fs::exists(freshPath("bad.ply")));
  EXPECT_FALSE(writeNpy(freshPath("empty.npy"), nullptr, 4, &error));
}

} // namespace
} // namespace terranaut::planet
