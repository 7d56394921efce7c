// gltf_corpus_sanitized driver (built with ASan+UBSan): loads every file of the broken corpus and
// expects a clean LoadError naming it; loads each good model, samples and skins its clips.
// Usage: gltf_corpus_sanitized CORPUS_DIR GOOD_MODEL... (kept in corpus/ so test_astronaut does not glob its
// main)
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "astronaut/animation.h"
#include "astronaut/cpu_skinning.h"
#include "astronaut/gltf_model.h"

namespace fs = std::filesystem;
using namespace terranaut::astronaut;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR GOOD_MODEL...\n", argv[0]);
    return 2;
  }
  std::map<std::string, std::string> expected;
  std::ifstream manifest(fs::path(argv[1]) / "EXPECTED.txt");
  for (std::string line; std::getline(manifest, line);)
    if (!line.empty() && line[0] != '#' && line.find('\t') != std::string::npos)
      expected[line.substr(0, line.find('\t'))] = line.substr(line.find('\t') + 1);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(argv[1]))
    if (e.path().extension() == ".gltf" || e.path().extension() == ".glb")
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  files.push_back(fs::path(argv[1]) / "missing_file.glb");
  expected["missing_file.glb"] = "file not found";
  int failures = 0;
  for (const fs::path& f : files) {
    try {
      (void)loadModel(f.string());
      std::printf("FAIL %s: loaded without error\n", f.c_str());
      ++failures;
    } catch (const LoadError& e) {
      const std::string msg = e.what();
      const std::string want = expected.count(f.filename().string()) ? expected[f.filename().string()] : "";
      const bool ok =
          msg.rfind(f.string() + ": ", 0) == 0 && !want.empty() && msg.find(want) != std::string::npos;
      std::printf("%s %s\n", ok ? "ok  " : "FAIL", msg.c_str());
      failures += ok ? 0 : 1;
    }
  }
  for (int i = 2; i < argc; ++i) {
    try {
      const Model m = loadModel(argv[i]);
      std::size_t samples = 0;
      for (const Clip& c : m.clips)
        for (int s = 0; s <= 16; ++s) {
          const Pose p = sampleClip(m, c, c.duration * float(s) / 16.0f, Wrap::Loop);
          const SkinnedMesh sk = skinModel(m, p);
          samples += sk.positions.size() ? 1 : 0;
        }
      std::printf("ok   %s: %zu vertices, %zu clips, %zu poses skinned\n", argv[i], m.positions.size(),
                  m.clips.size(), samples);
    } catch (const LoadError& e) {
      std::printf("FAIL %s\n", e.what());
      ++failures;
    }
  }
  std::printf("%d failure(s)\n", failures);
  return failures ? 1 : 0;
}
