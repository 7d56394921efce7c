// libFuzzer harness for the glTF loader: bytes -> Model, .glb (magic "glTF") or .gltf JSON text, then
// a few clip samples and a CPU skin of the result. External URIs resolve inside a sandbox directory
// made at start-up (buffer.bin, image.png); a file planted beside it must never be read.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "astronaut/animation.h"
#include "astronaut/cpu_skinning.h"
#include "astronaut/gltf_model.h"

namespace fs = std::filesystem;
using namespace terranaut::astronaut;

namespace {

std::string g_modelDir;

// A 1x1 RGBA PNG, so image URIs and buffer-view images have something real to decode.
const unsigned char kPng[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d,
                              0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01,
                              0x08, 0x06, 0x00, 0x00, 0x00, 0x1f, 0x15, 0xc4, 0x89, 0x00, 0x00, 0x00,
                              0x0d, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xf0,
                              0x1f, 0x00, 0x05, 0x00, 0x01, 0xff, 0x89, 0x99, 0x3d, 0x1d, 0x00, 0x00,
                              0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

void writeFile(const fs::path& p, const void* data, std::size_t size) {
  std::ofstream(p, std::ios::binary).write(static_cast<const char*>(data), std::streamsize(size));
}

void removeSandbox() {
  std::error_code ec;
  fs::remove_all(fs::path(g_modelDir).parent_path(), ec);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::string tmpl = (fs::temp_directory_path() / "terranaut-gltf-fuzz-XXXXXX").string();
  if (!mkdtemp(tmpl.data()))
    return 1;
  const fs::path model = fs::path(tmpl) / "model";
  fs::create_directories(model / "sub");
  std::vector<unsigned char> bin(4096);
  for (std::size_t i = 0; i < bin.size(); ++i)
    bin[i] = static_cast<unsigned char>(i * 7 + 1);
  writeFile(model / "buffer.bin", bin.data(), bin.size());
  writeFile(model / "sub" / "buffer.bin", bin.data(), 256);
  writeFile(model / "image.png", kPng, sizeof kPng);
  writeFile(fs::path(tmpl) / "outside.bin", bin.data(), bin.size()); // reachable only by escaping
  g_modelDir = model.string();
  std::atexit(removeSandbox);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<unsigned char> bytes(data, data + size);
  try {
    const Model m = loadModelFromMemory(bytes, "fuzz.gltf", g_modelDir);
    // Bounded extra work on what loaded: a few samples of up to two clips, one CPU skin.
    std::size_t clips = 0;
    for (const Clip& c : m.clips) {
      if (++clips > 2)
        break;
      for (int s = 0; s <= 2; ++s)
        (void)sampleClip(m, c, c.duration * float(s) / 2.0f, Wrap::Loop);
    }
    if (m.positions.size() <= 100000)
      (void)skinModel(m, restPose(m));
  } catch (const LoadError& e) {
    // Every refusal names the file first.
    if (std::string(e.what()).rfind("fuzz.gltf: ", 0) != 0) {
      std::fprintf(stderr, "LoadError without the file name: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
