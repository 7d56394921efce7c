// Texture: move-only owner of an immutable-storage texture (2D, 2D array, 3D, cube) and its desc.
// The render graph's transient pool is keyed by TextureDesc, so it is comparable and hashable.
#pragma once
#include "gl/gl.h"
#include "gl/unique_name.h"

#include <array>
#include <cstddef>
#include <functional>
#include <string_view>
#include <utility>

namespace terranaut::gl {

struct TextureDesc {
  GLenum target = GL_TEXTURE_2D; // GL_TEXTURE_2D, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP
  GLenum format = GL_RGBA8;      // sized internal format
  int width = 1;
  int height = 1;
  int depth = 1; // layers for arrays, depth for 3D, 1 otherwise
  int levels = 1;
  bool operator==(const TextureDesc&) const = default;
};

struct TextureDescHash {
  std::size_t operator()(const TextureDesc& d) const {
    std::size_t h = std::hash<unsigned>()(d.target);
    auto mix = [&h](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
    mix(d.format);
    mix(static_cast<std::size_t>(d.width));
    mix(static_cast<std::size_t>(d.height));
    mix(static_cast<std::size_t>(d.depth));
    mix(static_cast<std::size_t>(d.levels));
    return h;
  }
};

// Number of mips of a full chain for a w x h image.
int fullMipCount(int w, int h);

struct TextureTraits {
  static constexpr ObjectKind kind = ObjectKind::Texture;
  static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};

class Texture : public UniqueName<TextureTraits> {
public:
  Texture() = default;
  Texture(const TextureDesc& desc, std::string_view label);
  // The desc travels with the name; a moved-from texture keeps no name and a default desc.
  Texture(Texture&& o) noexcept : UniqueName(std::move(o)), desc_(std::exchange(o.desc_, {})) {}
  Texture& operator=(Texture&& o) noexcept {
    if (this != &o) {
      UniqueName::operator=(std::move(o));
      desc_ = std::exchange(o.desc_, {});
    }
    return *this;
  }

  const TextureDesc& desc() const { return desc_; }

  // Uploads a whole level (or a layer / cube face via zOffset) from client memory.
  void upload(int level, GLenum format, GLenum type, const void* pixels, int zOffset = 0, int depth = 1);
  void setFilter(GLenum minFilter, GLenum magFilter);
  void setWrap(GLenum wrap);
  void generateMipmaps() { glGenerateTextureMipmap(id_); }

private:
  TextureDesc desc_{};
};

// A 1x1 2D texture holding one RGBA value (converted to internalFormat on upload): the stand-in a pass
// binds where an optional input is absent (no cloud overlay, no cloud shadow, white AO or albedo).
Texture onePixelTexture(GLenum internalFormat, const std::array<float, 4>& rgba, std::string_view label);

} // namespace terranaut::gl
