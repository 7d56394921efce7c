// Texture implementation: immutable storage via glTextureStorage*, DSA uploads.
#include "gl/texture.h"

#include "gl/object_label.h"

#include <algorithm>
#include <cmath>

namespace terranaut::gl {

int fullMipCount(int w, int h) {
  return 1 + static_cast<int>(std::floor(std::log2(static_cast<double>(std::max(1, std::max(w, h))))));
}

Texture::Texture(const TextureDesc& desc, std::string_view label) : desc_(desc) {
  GLuint id = 0;
  glCreateTextures(desc.target, 1, &id);
  adopt(id);
  switch (desc.target) {
  case GL_TEXTURE_2D:
  case GL_TEXTURE_CUBE_MAP:
    glTextureStorage2D(id_, desc.levels, desc.format, desc.width, desc.height);
    break;
  case GL_TEXTURE_2D_ARRAY:
  case GL_TEXTURE_3D:
    glTextureStorage3D(id_, desc.levels, desc.format, desc.width, desc.height, desc.depth);
    break;
  default:
    break;
  }
  // Sensible defaults: clamp, linear (mip-linear when there are mips).
  setWrap(GL_CLAMP_TO_EDGE);
  setFilter(desc.levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
  labelObject(GL_TEXTURE, id_, label);
}

void Texture::upload(int level, GLenum format, GLenum type, const void* pixels, int zOffset, int depth) {
  const int w = std::max(1, desc_.width >> level);
  const int h = std::max(1, desc_.height >> level);
  if (desc_.target == GL_TEXTURE_2D) {
    glTextureSubImage2D(id_, level, 0, 0, w, h, format, type, pixels);
  } else {
    glTextureSubImage3D(id_, level, 0, 0, zOffset, w, h, depth, format, type, pixels);
  }
}

void Texture::setFilter(GLenum minFilter, GLenum magFilter) {
  glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
  glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
}

void Texture::setWrap(GLenum wrap) {
  glTextureParameteri(id_, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
  glTextureParameteri(id_, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
  glTextureParameteri(id_, GL_TEXTURE_WRAP_R, static_cast<GLint>(wrap));
}

Texture onePixelTexture(GLenum internalFormat, const std::array<float, 4>& rgba, std::string_view label) {
  Texture t({GL_TEXTURE_2D, internalFormat, 1, 1, 1, 1}, label);
  t.upload(0, GL_RGBA, GL_FLOAT, rgba.data());
  return t;
}

} // namespace terranaut::gl
