// Input limits of the glTF loader, named in every refusal, and the checks that run before tinygltf
// sees a byte: JSON nesting depth, asset version, required extensions, counts, strides and URIs
// (data URIs must be valid base64; file URIs must stay inside the model's directory).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace terranaut::astronaut {

inline constexpr std::uint64_t kMaxModelFileBytes = 256ull << 20; // the .gltf/.glb itself
inline constexpr std::uint64_t kMaxBufferBytes = 256ull << 20;    // one buffer, and all buffers together
inline constexpr int kMaxJsonDepth = 64;                          // real assets nest about 10 deep
inline constexpr std::uint64_t kMaxNodes = 65536;
inline constexpr std::uint64_t kMaxJointsPerSkin = 1024;
inline constexpr std::uint64_t kMaxAccessorCount = 1ull << 24; // elements of one accessor
inline constexpr int kMaxImageSide = 4096;                     // pixels per side of one image
inline constexpr std::uint64_t kMaxImageTexels = 1ull << 24;   // decoded texels of all images together

namespace detail {

// Throws LoadError naming `file` for the first problem. `json` is the .gltf text or the GLB JSON chunk.
void preflightJson(std::string_view json, const std::string& file);

// A relative URI (already percent-decoded) that stays inside the model's directory: not absolute,
// no scheme (file:, http:), no ".." component. Returns the problem, or empty when fine.
std::string uriProblem(std::string_view decodedUri);

} // namespace detail
} // namespace terranaut::astronaut
