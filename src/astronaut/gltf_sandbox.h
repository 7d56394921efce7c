// The file-system and image callbacks the loader gives tinygltf: external URIs are read only from
// inside the model's directory, only as regular files and within the buffer budget; images are
// size-checked from their header before they are decoded, within the texel budget.
#pragma once
#include <cstdint>
#include <string>

#include <tiny_gltf.h>

namespace terranaut::astronaut::detail {

struct LoadSandbox {
  std::string baseDir;           // the model's directory as given ("" or "." for the working directory)
  bool decodeImages = true;      // false: images are skipped, not decoded
  std::uint64_t bufferBytes = 0; // read from external files so far
  std::uint64_t texels = 0;      // decoded so far
};

// Installs the callbacks on `parser`; `sandbox` must outlive the parse.
void installSandbox(tinygltf::TinyGLTF& parser, LoadSandbox& sandbox);

} // namespace terranaut::astronaut::detail
