// Render-graph vocabulary: usages, descs, typed versioned handles and the error type.
// GL-free in behaviour (only GL enums/typedefs), so the core runs and is tested without a context.
#pragma once
#include "gl/texture.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

namespace terranaut::render_graph {

// How a pass touches a resource. The barrier derivation (barriers.h) is a function of these.
enum class Usage : std::uint8_t {
  Sampled,         // texture fetch through a sampler
  StorageRead,     // image load
  StorageWrite,    // image store / atomics
  ColorAttachment, // framebuffer colour write (load/store as the pass likes)
  DepthAttachment, // framebuffer depth write
  SsboRead,        // shader storage block read
  SsboWrite,       // shader storage block write / atomics
  Uniform,         // UBO
  IndirectArgs,    // Draw*Indirect / DispatchComputeIndirect command data
  VertexPull,      // SSBO read in a vertex shader (vertex pulling)
  TransferRead,    // either kind: source of a GL copy (glCopy*SubData, blit, mipmap generation)
  TransferWrite,   // either kind: destination of a GL copy, clear or upload (glClear*Data, *SubData)
  HostRead,        // either kind: the CPU reads it back (glGetNamedBufferSubData, glGetTextureImage)
  Present,         // texture: leaves the frame for code outside the graph (window blit, HUD, screenshot)
};
inline constexpr int kUsageCount = 14;

enum class ResourceKind : std::uint8_t { Texture, Buffer };

constexpr bool isWrite(Usage u) {
  return u == Usage::StorageWrite || u == Usage::ColorAttachment || u == Usage::DepthAttachment ||
         u == Usage::SsboWrite || u == Usage::TransferWrite;
}
// Writes issued by shaders that bypass GL's implicit ordering; only these need glMemoryBarrier.
constexpr bool isIncoherentWrite(Usage u) {
  return u == Usage::StorageWrite || u == Usage::SsboWrite;
}
// Whether a usage applies to a resource kind (transfers and host reads apply to both).
constexpr bool usageFits(Usage u, ResourceKind k) {
  switch (u) {
  case Usage::Sampled:
  case Usage::StorageRead:
  case Usage::StorageWrite:
  case Usage::ColorAttachment:
  case Usage::DepthAttachment:
  case Usage::Present:
    return k == ResourceKind::Texture;
  case Usage::SsboRead:
  case Usage::SsboWrite:
  case Usage::Uniform:
  case Usage::IndirectArgs:
  case Usage::VertexPull:
    return k == ResourceKind::Buffer;
  case Usage::TransferRead:
  case Usage::TransferWrite:
  case Usage::HostRead:
    return true;
  }
  return false;
}
std::string_view toString(Usage u);

// Textures share the GL layer's desc so one type describes a texture everywhere (it is the pool key).
using TextureDesc = gl::TextureDesc;

struct BufferDesc {
  std::size_t size = 0;
  GLbitfield flags = GL_DYNAMIC_STORAGE_BIT; // glNamedBufferStorage flags
  bool operator==(const BufferDesc&) const = default;
};

// A handle names one *version* of a virtual resource. `epoch` identifies the graph that issued it,
// so a handle kept from last frame's graph is reported instead of silently aliasing a new resource.
template <class Tag> struct Handle {
  static constexpr std::uint32_t kInvalid = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t index = kInvalid;
  std::uint32_t epoch = 0;
  bool valid() const { return index != kInvalid; }
  bool operator==(const Handle&) const = default;
};
struct TextureTag;
struct BufferTag;
using TextureHandle = Handle<TextureTag>;
using BufferHandle = Handle<BufferTag>;

// Every graph misuse (stale/unknown handle, read-before-write, cycle, undeclared access) lands here,
// with the pass and resource named in what().
class RenderGraphError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// A mip range of a texture, for passes that write one level of a chain while sampling another
// (bloom, prefiltered cubes). Barriers are derived per level; the default covers every level.
struct Subresource {
  static constexpr std::uint8_t kAll = 0xff;
  std::uint8_t baseMip = 0;
  std::uint8_t mipCount = kAll;
  static constexpr Subresource mip(int level) { return {static_cast<std::uint8_t>(level), 1}; }
};

} // namespace terranaut::render_graph
