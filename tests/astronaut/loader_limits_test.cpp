// Hostile glTF inputs (the classes a probe of the release binary found): each is refused with one
// error naming the file and the limit or problem, without crashing, hanging or reading outside the
// model's directory. Inputs are built from tests/data/gltf/CorpusBase.gltf with one defect each.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "astronaut/gltf_limits.h"
#include "astronaut/gltf_model.h"
#include "common/test_paths.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace terranaut::astronaut;

namespace {

json base() {
  std::ifstream in(terranaut::testing::sourceDir() / "tests/data/gltf/CorpusBase.gltf");
  return json::parse(in);
}

fs::path dir() {
  const fs::path d = terranaut::testing::outputDir() / "gltf_limits" / "model";
  fs::create_directories(d);
  return d;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// The load error for `text` written as `name`; fails the test when it loads.
std::string loadError(const std::string& name, const std::string& text) {
  const fs::path p = write(name, text);
  try {
    (void)loadModel(p.string());
  } catch (const LoadError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(p.string() + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << name << " loaded";
  return {};
}

std::string withBuffer(const std::string& uri, std::uint64_t byteLength = 272) {
  json d = base();
  d["buffers"].push_back({{"uri", uri}, {"byteLength", byteLength}});
  return d.dump();
}

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

} // namespace

TEST(GltfLimits, DeepJsonNestingIsRefusedNotRecursed) {
  // 20,000 levels used to overflow the stack inside the parsers.
  json d = base();
  std::string deep = d.dump();
  deep.insert(deep.size() - 1, ",\"extras\":" + std::string(20000, '[') + std::string(20000, ']'));
  EXPECT_HAS(loadError("deep.gltf", deep), "JSON nests deeper than 64 levels");
  // Brackets inside strings do not count.
  d["nodes"][0]["name"] = std::string(1000, '[');
  EXPECT_NO_THROW(loadModel(write("brackets_in_string.gltf", d.dump()).string()));
}

TEST(GltfLimits, NodeChainsAreLinearAndCapped) {
  // A straight chain: the old cycle check walked to the root from every node (quadratic, 138 s at 100k).
  json d = base();
  const int chain = int(kMaxNodes) - 3;
  for (int i = 0; i < chain; ++i) {
    json n = {{"name", "c"}};
    if (i + 1 < chain)
      n["children"] = {3 + i + 1};
    d["nodes"].push_back(n);
  }
  d["nodes"][0]["children"].push_back(3);
  const Model m = loadModel(write("chain.gltf", d.dump()).string());
  EXPECT_EQ(m.nodes.size(), kMaxNodes);
  d["nodes"].push_back({{"name", "one too many"}});
  EXPECT_HAS(loadError("chain_too_long.gltf", d.dump()), "65537 nodes, more than the limit of 65536");
  // A cycle is still found, and named.
  json c = base();
  c["nodes"].push_back({{"children", {4}}});
  c["nodes"].push_back({{"children", {3}}});
  EXPECT_HAS(loadError("cycle.gltf", c.dump()), "cycle through node");
}

TEST(GltfLimits, CountsAndStridesAreChecked) {
  json d = base();
  d["bufferViews"][0]["byteStride"] = -4;
  EXPECT_HAS(loadError("negative_stride.gltf", d.dump()),
             "bufferViews[0].byteStride must be a non-negative integer, got '-4'");
  d = base();
  d["accessors"][0]["count"] = kMaxAccessorCount + 1;
  EXPECT_HAS(loadError("huge_accessor.gltf", d.dump()),
             "accessors[0].count 16777217 is more than the limit of 16777216");
  d = base();
  d["skins"][0]["joints"] = json::array();
  for (std::uint64_t i = 0; i <= kMaxJointsPerSkin; ++i)
    d["skins"][0]["joints"].push_back(0);
  EXPECT_HAS(loadError("many_joints.gltf", d.dump()),
             "skins[0] has 1025 joints, more than the limit of 1024");
  d = base();
  d["buffers"][0]["byteLength"] = (kMaxBufferBytes) + 1;
  EXPECT_HAS(loadError("huge_buffer.gltf", d.dump()), "more than the limit of 256 MiB in all");
}

TEST(GltfLimits, UnsupportedVersionsExtensionsAndEmptyModelsAreRefused) {
  json d = base();
  d["asset"]["version"] = "3.0";
  EXPECT_HAS(loadError("version3.gltf", d.dump()), "asset.version '3.0' is not supported (glTF 2.x only)");
  d = base();
  d["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  d["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  EXPECT_HAS(loadError("draco.gltf", d.dump()),
             "requires extension 'KHR_draco_mesh_compression', which this loader does not support");
  d = base();
  d["nodes"][1].erase("mesh");
  d["nodes"][1].erase("skin");
  d.erase("meshes");
  EXPECT_HAS(loadError("no_meshes.gltf", d.dump()), "has no meshes (nothing to draw)");
}

TEST(GltfLimits, DataUrisNeedValidBase64) {
  json d = base();
  std::string uri = d["buffers"][0]["uri"];
  uri[uri.size() - 10] = '*';
  d["buffers"][0]["uri"] = uri;
  EXPECT_HAS(loadError("bad_base64.gltf", d.dump()),
             "buffers[0].uri: data URI has invalid base64 character '*' at offset");
  d = base();
  d["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAAA";
  EXPECT_HAS(loadError("short_base64.gltf", d.dump()), "bad length");
  d = base();
  d["buffers"][0]["uri"] = "data:application/octet-stream,AAAA";
  EXPECT_HAS(loadError("not_base64.gltf", d.dump()), "only base64 data URIs are supported");
}

TEST(GltfLimits, UrisCannotLeaveTheModelDirectory) {
  std::ofstream(dir().parent_path() / "outside.bin", std::ios::binary) << std::string(272, '\0');
  for (const char* uri : {"../outside.bin", "sub/../../outside.bin", "%2e%2e/outside.bin", "..\\outside.bin"})
    EXPECT_HAS(loadError("escape.gltf", withBuffer(uri)), "leaves the model's directory");
  EXPECT_HAS(loadError("absolute.gltf", withBuffer("/etc/passwd")), "is an absolute path");
  EXPECT_HAS(loadError("file_scheme.gltf", withBuffer("file:///etc/passwd")), "has a scheme ('file:')");
  EXPECT_HAS(loadError("http.gltf", withBuffer("http://example.com/x.bin")), "has a scheme ('http:')");
  // A link inside the directory that points out of it.
  const fs::path link = dir() / "link.bin";
  fs::remove(link);
  fs::create_symlink(dir().parent_path() / "outside.bin", link);
  EXPECT_HAS(loadError("symlink.gltf", withBuffer("link.bin")), "resolves outside the model's directory");
  fs::remove(link);
  // Inside the directory is fine.
  std::ofstream(dir() / "inside.bin", std::ios::binary) << std::string(272, '\0');
  EXPECT_NO_THROW(loadModel(write("inside.gltf", withBuffer("inside.bin")).string()));
}

TEST(GltfLimits, BufferFilesMustBeRegularAndBounded) {
  const fs::path fifo = dir() / "buffer.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_HAS(loadError("fifo.gltf", withBuffer("buffer.fifo")),
             "is a FIFO, not a regular file"); // used to block forever
  fs::remove(fifo);
  fs::create_directories(dir() / "adir");
  EXPECT_HAS(loadError("dir_buffer.gltf", withBuffer("adir")), "is a directory");
  // A sparse 2 GiB file is refused from its size, not read.
  const fs::path sparse = dir() / "sparse.bin";
  {
    std::ofstream f(sparse, std::ios::binary);
    f.seekp(std::streamoff(2) << 30);
    f.put('\0');
  }
  EXPECT_HAS(loadError("sparse.gltf", withBuffer("sparse.bin", 200)), "larger than the limit of 256 MiB");
  fs::remove(sparse);
  // The model path itself.
  EXPECT_EQ(std::string([&] {
              try {
                (void)loadModel(dir().string());
              } catch (const LoadError& e) {
                return std::string(e.what());
              }
              return std::string();
            }()),
            dir().string() + ": is a directory, not a file");
}

namespace {

std::uint32_t crc32(const unsigned char* p, std::size_t n, std::uint32_t c = 0xFFFFFFFFu) {
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k)
      c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c;
}

void chunk(std::string& png, const char* type, const std::string& data) {
  auto be32 = [&](std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8)
      png.push_back(char((v >> s) & 0xFF));
  };
  be32(std::uint32_t(data.size()));
  const std::string body = std::string(type, 4) + data;
  png += body;
  be32(crc32(reinterpret_cast<const unsigned char*>(body.data()), body.size()) ^ 0xFFFFFFFFu);
}

// A PNG header claiming w x h RGBA (the pixel data is never reached: the size check comes first).
std::string pngHeader(std::uint32_t w, std::uint32_t h) {
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  for (std::uint32_t v : {w, h})
    for (int s = 24; s >= 0; s -= 8)
      ihdr.push_back(char((v >> s) & 0xFF));
  ihdr += std::string("\x08\x06\x00\x00\x00", 5);
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8));
  chunk(png, "IEND", "");
  return png;
}

} // namespace

TEST(GltfLimits, ImagesAreSizeCheckedBeforeDecoding) {
  // A 16000^2 PNG inside a small model used to take 13 s and 2.45 GB.
  std::ofstream(dir() / "huge.png", std::ios::binary) << pngHeader(16000, 16000);
  json d = base();
  d["images"] = {{{"uri", "huge.png"}}};
  d["textures"] = {{{"source", 0}}};
  EXPECT_HAS(loadError("huge_image.gltf", d.dump()),
             "images[0] is 16000x16000, larger than the limit of 4096x4096");
  std::ofstream(dir() / "not_an_image.png", std::ios::binary) << "hello";
  d["images"] = {{{"uri", "not_an_image.png"}}};
  EXPECT_HAS(loadError("bad_image.gltf", d.dump()), "images[0] is not a decodable image");
  // Many images within the per-image limit are capped together.
  // (tests/data/gltf_limits/black_4096.png: a real 1-bit 4096x4096 PNG of 2 KB.)
  fs::copy_file(terranaut::testing::sourceDir() / "tests/data/gltf_limits/black_4096.png", dir() / "big.png",
                fs::copy_options::overwrite_existing);
  d["images"] = {{{"uri", "big.png"}}, {{"uri", "big.png"}}};
  d["textures"] = {{{"source", 0}}, {{"source", 1}}};
  EXPECT_HAS(loadError("many_images.gltf", d.dump()), "more than the limit of 16777216 texels in all");
}
