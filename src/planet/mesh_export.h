// Mesh and density exports: binary little-endian PLY for triangle soups, NumPy .npy for the volume.
// Files are written to a temporary sibling and renamed, so a failure never leaves a partial file.
#pragma once

#include "planet/cpu_marcher.h"

#include <filesystem>
#include <string>
#include <vector>

namespace terranaut::planet {

class PlanetDensity;

// PLY 1.0 binary_little_endian: vertex {float x y z nx ny nz}, face {list uchar int vertex_indices}.
// The soup is written as-is: 3 vertices per face, face i uses vertices 3i, 3i+1, 3i+2.
bool writePly(const std::filesystem::path& path, const std::vector<MeshVertex>& soup,
              std::string* error = nullptr);

// NPY 1.0: '<f4', C order, shape (n, n, n); element [z][y][x] = data[x + n*(y + n*z)].
bool writeNpy(const std::filesystem::path& path, const float* data, int n, std::string* error = nullptr);
bool writeNpy(const std::filesystem::path& path, const PlanetDensity& density, std::string* error = nullptr);

} // namespace terranaut::planet
