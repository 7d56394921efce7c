// The usage-pair -> glMemoryBarrier table, derived from the GL 4.6 core spec §7.13.2 (MemoryBarrier).
//
// The spec's rule: the bits name the *consuming* path and synchronise it with *shader stores*
// (image store/atomics, SSBO writes) issued earlier; they are "the set of operations that are
// synchronized with shader stores". Fixed-function writes (colour/depth attachments) are ordinary
// GL commands and later commands see them without a barrier (sampling a render target in a later
// pass, or loading it as an image, needs nothing; only same-draw feedback loops need
// glTextureBarrier, which the graph does not express).
//
//   before (earlier pass)        after (later pass)                         bits
//   StorageWrite                 Sampled                                    TEXTURE_FETCH
//   StorageWrite                 StorageRead, StorageWrite                  SHADER_IMAGE_ACCESS
//   StorageWrite                 ColorAttachment, DepthAttachment           FRAMEBUFFER
//   SsboWrite                    SsboRead, SsboWrite, VertexPull            SHADER_STORAGE
//   SsboWrite                    IndirectArgs                               COMMAND (Draw*Indirect and
//                                                                           DispatchComputeIndirect alike)
//   SsboWrite                    Uniform                                    UNIFORM
//   StorageWrite                 TransferRead, TransferWrite                TEXTURE_UPDATE | FRAMEBUFFER
//                                                                           | TEXTURE_FETCH (**)
//   StorageWrite                 HostRead                                   TEXTURE_UPDATE | PIXEL_BUFFER
//                                                                           | FRAMEBUFFER
//   StorageWrite                 Present                                    TEXTURE_FETCH | FRAMEBUFFER
//                                                                           | TEXTURE_UPDATE
//   SsboWrite                    TransferRead, TransferWrite, HostRead      BUFFER_UPDATE
//   ColorAttachment/Depth        Sampled, StorageRead, Color/Depth          0 (implicitly ordered)
//   any access                   StorageWrite                               SHADER_IMAGE_ACCESS (*)
//   any access                   SsboWrite                                  SHADER_STORAGE (*)
//   reads                        non-shader-store reads/attachments         0
//
// (*) write-after-read / write-after-write: SHADER_IMAGE_ACCESS_BARRIER_BIT "additionally, image
// stores and atomics issued after the barrier will not execute until all memory accesses (loads,
// stores, texture fetches, vertex fetches) initiated prior to the barrier complete", and
// SHADER_STORAGE_BARRIER_BIT says the same for buffer-variable assignments. Without it a later
// dispatch's stores may overtake an earlier pass still reading the old contents.
// VertexPull is an SSBO read from a vertex shader, so it is the SSBO path, not VERTEX_ATTRIB_ARRAY.
// (**) texture copies, clears and mipmap generation are GL commands the driver may implement by
// sampling or rendering (Mesa does), so they get the fetch and framebuffer bits besides the update bit.
// Present is what code outside the graph does with the frame's image: sample it (HUD), blit it
// (window) or read it (screenshot). A transfer write (clear/upload) after shader reads needs nothing:
// GL orders API updates after earlier commands' reads.
#include "render_graph/barriers.h"

namespace terranaut::render_graph {

namespace {

GLbitfield readAfterShaderStore(Usage before, Usage after) {
  if (before == Usage::StorageWrite) {
    switch (after) {
    case Usage::Sampled:
      return GL_TEXTURE_FETCH_BARRIER_BIT;
    case Usage::StorageRead:
    case Usage::StorageWrite:
      return GL_SHADER_IMAGE_ACCESS_BARRIER_BIT;
    case Usage::ColorAttachment:
    case Usage::DepthAttachment:
      return GL_FRAMEBUFFER_BARRIER_BIT;
    case Usage::TransferRead:
    case Usage::TransferWrite:
      return GL_TEXTURE_UPDATE_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT;
    case Usage::HostRead:
      return GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT;
    case Usage::Present:
      return GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT;
    default:
      return 0;
    }
  }
  if (before == Usage::SsboWrite) {
    switch (after) {
    case Usage::SsboRead:
    case Usage::SsboWrite:
    case Usage::VertexPull:
      return GL_SHADER_STORAGE_BARRIER_BIT;
    case Usage::IndirectArgs:
      return GL_COMMAND_BARRIER_BIT;
    case Usage::Uniform:
      return GL_UNIFORM_BARRIER_BIT;
    case Usage::TransferRead:
    case Usage::TransferWrite:
    case Usage::HostRead:
      return GL_BUFFER_UPDATE_BARRIER_BIT;
    default:
      return 0;
    }
  }
  return 0;
}

// The kind a usage pair is about: Buffer when either usage is buffer-only, Texture otherwise.
ResourceKind kindOf(Usage before, Usage after) {
  if (!usageFits(before, ResourceKind::Texture) || !usageFits(after, ResourceKind::Texture))
    return ResourceKind::Buffer;
  return ResourceKind::Texture;
}

} // namespace

GLbitfield barrierBits(Usage before, Usage after, ResourceKind kind) {
  if (!usageFits(before, kind) || !usageFits(after, kind))
    return 0; // different resources by construction
  GLbitfield bits = readAfterShaderStore(before, after);
  if (after == Usage::StorageWrite)
    bits |= GL_SHADER_IMAGE_ACCESS_BARRIER_BIT;
  if (after == Usage::SsboWrite)
    bits |= GL_SHADER_STORAGE_BARRIER_BIT;
  return bits;
}

GLbitfield barrierBits(Usage before, Usage after) {
  return barrierBits(before, after, kindOf(before, after));
}

std::string_view toString(Usage u) {
  switch (u) {
  case Usage::Sampled:
    return "Sampled";
  case Usage::StorageRead:
    return "StorageRead";
  case Usage::StorageWrite:
    return "StorageWrite";
  case Usage::ColorAttachment:
    return "ColorAttachment";
  case Usage::DepthAttachment:
    return "DepthAttachment";
  case Usage::SsboRead:
    return "SsboRead";
  case Usage::SsboWrite:
    return "SsboWrite";
  case Usage::Uniform:
    return "Uniform";
  case Usage::IndirectArgs:
    return "IndirectArgs";
  case Usage::VertexPull:
    return "VertexPull";
  case Usage::TransferRead:
    return "TransferRead";
  case Usage::TransferWrite:
    return "TransferWrite";
  case Usage::HostRead:
    return "HostRead";
  case Usage::Present:
    return "Present";
  }
  return "?";
}

std::string barrierBitsToString(GLbitfield bits) {
  static constexpr struct {
    GLbitfield bit;
    const char* name;
  } kNames[] = {
      {GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT, "GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT"},
      {GL_ELEMENT_ARRAY_BARRIER_BIT, "GL_ELEMENT_ARRAY_BARRIER_BIT"},
      {GL_UNIFORM_BARRIER_BIT, "GL_UNIFORM_BARRIER_BIT"},
      {GL_TEXTURE_FETCH_BARRIER_BIT, "GL_TEXTURE_FETCH_BARRIER_BIT"},
      {GL_SHADER_IMAGE_ACCESS_BARRIER_BIT, "GL_SHADER_IMAGE_ACCESS_BARRIER_BIT"},
      {GL_COMMAND_BARRIER_BIT, "GL_COMMAND_BARRIER_BIT"},
      {GL_PIXEL_BUFFER_BARRIER_BIT, "GL_PIXEL_BUFFER_BARRIER_BIT"},
      {GL_TEXTURE_UPDATE_BARRIER_BIT, "GL_TEXTURE_UPDATE_BARRIER_BIT"},
      {GL_BUFFER_UPDATE_BARRIER_BIT, "GL_BUFFER_UPDATE_BARRIER_BIT"},
      {GL_FRAMEBUFFER_BARRIER_BIT, "GL_FRAMEBUFFER_BARRIER_BIT"},
      {GL_TRANSFORM_FEEDBACK_BARRIER_BIT, "GL_TRANSFORM_FEEDBACK_BARRIER_BIT"},
      {GL_ATOMIC_COUNTER_BARRIER_BIT, "GL_ATOMIC_COUNTER_BARRIER_BIT"},
      {GL_SHADER_STORAGE_BARRIER_BIT, "GL_SHADER_STORAGE_BARRIER_BIT"},
  };
  std::string out;
  for (const auto& n : kNames) {
    if (bits & n.bit) {
      if (!out.empty())
        out += " | ";
      out += n.name;
    }
  }
  return out.empty() ? "0" : out;
}

} // namespace terranaut::render_graph
