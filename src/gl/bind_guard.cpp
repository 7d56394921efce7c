// BindGuard: swaps glad's pointers for checking wrappers (zero cost while no guard is installed).
#include "gl/bind_guard.h"

namespace terranaut::gl {

namespace {
BindGuard* g_guard = nullptr;

// The real entry points, saved when the outermost guard installs the wrappers.
struct Real {
  PFNGLBINDTEXTUREUNITPROC bindTextureUnit;
  PFNGLBINDTEXTUREPROC bindTexture;
  PFNGLBINDTEXTURESPROC bindTextures;
  PFNGLBINDIMAGETEXTUREPROC bindImageTexture;
  PFNGLBINDIMAGETEXTURESPROC bindImageTextures;
  PFNGLBINDBUFFERPROC bindBuffer;
  PFNGLBINDBUFFERBASEPROC bindBufferBase;
  PFNGLBINDBUFFERRANGEPROC bindBufferRange;
  PFNGLBINDBUFFERSBASEPROC bindBuffersBase;
  PFNGLBINDBUFFERSRANGEPROC bindBuffersRange;
  PFNGLVERTEXARRAYVERTEXBUFFERPROC vertexArrayVertexBuffer;
  PFNGLVERTEXARRAYELEMENTBUFFERPROC vertexArrayElementBuffer;
  PFNGLNAMEDFRAMEBUFFERTEXTUREPROC namedFramebufferTexture;
  PFNGLNAMEDFRAMEBUFFERTEXTURELAYERPROC namedFramebufferTextureLayer;
  // Calls that name the object directly instead of binding it: clears, copies, uploads, read-backs.
  PFNGLCLEARTEXIMAGEPROC clearTexImage;
  PFNGLCLEARTEXSUBIMAGEPROC clearTexSubImage;
  PFNGLCOPYIMAGESUBDATAPROC copyImageSubData;
  PFNGLTEXTURESUBIMAGE2DPROC textureSubImage2D;
  PFNGLTEXTURESUBIMAGE3DPROC textureSubImage3D;
  PFNGLGENERATETEXTUREMIPMAPPROC generateTextureMipmap;
  PFNGLGETTEXTUREIMAGEPROC getTextureImage;
  PFNGLCLEARNAMEDBUFFERDATAPROC clearNamedBufferData;
  PFNGLCLEARNAMEDBUFFERSUBDATAPROC clearNamedBufferSubData;
  PFNGLCOPYNAMEDBUFFERSUBDATAPROC copyNamedBufferSubData;
  PFNGLNAMEDBUFFERSUBDATAPROC namedBufferSubData;
  PFNGLGETNAMEDBUFFERSUBDATAPROC getNamedBufferSubData;
} real{};

void check(BoundKind kind, GLuint name, std::string_view call) {
  if (g_guard && name)
    g_guard->check(kind, name, call);
}
void checkAll(BoundKind kind, GLsizei count, const GLuint* names, std::string_view call) {
  for (GLsizei i = 0; names && i < count; ++i)
    check(kind, names[i], call);
}

void GLAD_API_PTR bindTextureUnit(GLuint unit, GLuint texture) {
  check(BoundKind::Texture, texture, "glBindTextureUnit");
  real.bindTextureUnit(unit, texture);
}
void GLAD_API_PTR bindTexture(GLenum target, GLuint texture) {
  check(BoundKind::Texture, texture, "glBindTexture");
  real.bindTexture(target, texture);
}
void GLAD_API_PTR bindTextures(GLuint first, GLsizei count, const GLuint* textures) {
  checkAll(BoundKind::Texture, count, textures, "glBindTextures");
  real.bindTextures(first, count, textures);
}
void GLAD_API_PTR bindImageTexture(GLuint unit, GLuint texture, GLint level, GLboolean layered, GLint layer,
                                   GLenum access, GLenum format) {
  check(BoundKind::Texture, texture, "glBindImageTexture");
  real.bindImageTexture(unit, texture, level, layered, layer, access, format);
}
void GLAD_API_PTR bindImageTextures(GLuint first, GLsizei count, const GLuint* textures) {
  checkAll(BoundKind::Texture, count, textures, "glBindImageTextures");
  real.bindImageTextures(first, count, textures);
}
void GLAD_API_PTR bindBuffer(GLenum target, GLuint buffer) {
  check(BoundKind::Buffer, buffer, "glBindBuffer");
  real.bindBuffer(target, buffer);
}
void GLAD_API_PTR bindBufferBase(GLenum target, GLuint index, GLuint buffer) {
  check(BoundKind::Buffer, buffer, "glBindBufferBase");
  real.bindBufferBase(target, index, buffer);
}
void GLAD_API_PTR bindBufferRange(GLenum target, GLuint index, GLuint buffer, GLintptr offset,
                                  GLsizeiptr size) {
  check(BoundKind::Buffer, buffer, "glBindBufferRange");
  real.bindBufferRange(target, index, buffer, offset, size);
}
void GLAD_API_PTR bindBuffersBase(GLenum target, GLuint first, GLsizei count, const GLuint* buffers) {
  checkAll(BoundKind::Buffer, count, buffers, "glBindBuffersBase");
  real.bindBuffersBase(target, first, count, buffers);
}
void GLAD_API_PTR bindBuffersRange(GLenum target, GLuint first, GLsizei count, const GLuint* buffers,
                                   const GLintptr* offsets, const GLsizeiptr* sizes) {
  checkAll(BoundKind::Buffer, count, buffers, "glBindBuffersRange");
  real.bindBuffersRange(target, first, count, buffers, offsets, sizes);
}
void GLAD_API_PTR vertexArrayVertexBuffer(GLuint vao, GLuint index, GLuint buffer, GLintptr offset,
                                          GLsizei stride) {
  check(BoundKind::Buffer, buffer, "glVertexArrayVertexBuffer");
  real.vertexArrayVertexBuffer(vao, index, buffer, offset, stride);
}
void GLAD_API_PTR vertexArrayElementBuffer(GLuint vao, GLuint buffer) {
  check(BoundKind::Buffer, buffer, "glVertexArrayElementBuffer");
  real.vertexArrayElementBuffer(vao, buffer);
}
void GLAD_API_PTR namedFramebufferTexture(GLuint fbo, GLenum attachment, GLuint texture, GLint level) {
  check(BoundKind::Texture, texture, "glNamedFramebufferTexture");
  real.namedFramebufferTexture(fbo, attachment, texture, level);
}
void GLAD_API_PTR namedFramebufferTextureLayer(GLuint fbo, GLenum attachment, GLuint texture, GLint level,
                                               GLint layer) {
  check(BoundKind::Texture, texture, "glNamedFramebufferTextureLayer");
  real.namedFramebufferTextureLayer(fbo, attachment, texture, level, layer);
}

void GLAD_API_PTR clearTexImage(GLuint texture, GLint level, GLenum format, GLenum type, const void* data) {
  check(BoundKind::Texture, texture, "glClearTexImage");
  real.clearTexImage(texture, level, format, type, data);
}
void GLAD_API_PTR clearTexSubImage(GLuint texture, GLint level, GLint x, GLint y, GLint z, GLsizei w,
                                   GLsizei h, GLsizei d, GLenum format, GLenum type, const void* data) {
  check(BoundKind::Texture, texture, "glClearTexSubImage");
  real.clearTexSubImage(texture, level, x, y, z, w, h, d, format, type, data);
}
// glCopyImageSubData takes textures or renderbuffers; a renderbuffer name shares no namespace with the
// graph's textures, so only texture targets are checked.
void GLAD_API_PTR copyImageSubData(GLuint src, GLenum srcTarget, GLint srcLevel, GLint sx, GLint sy, GLint sz,
                                   GLuint dst, GLenum dstTarget, GLint dstLevel, GLint dx, GLint dy, GLint dz,
                                   GLsizei w, GLsizei h, GLsizei d) {
  if (srcTarget != GL_RENDERBUFFER)
    check(BoundKind::Texture, src, "glCopyImageSubData (source)");
  if (dstTarget != GL_RENDERBUFFER)
    check(BoundKind::Texture, dst, "glCopyImageSubData (destination)");
  real.copyImageSubData(src, srcTarget, srcLevel, sx, sy, sz, dst, dstTarget, dstLevel, dx, dy, dz, w, h, d);
}
void GLAD_API_PTR textureSubImage2D(GLuint texture, GLint level, GLint x, GLint y, GLsizei w, GLsizei h,
                                    GLenum format, GLenum type, const void* pixels) {
  check(BoundKind::Texture, texture, "glTextureSubImage2D");
  real.textureSubImage2D(texture, level, x, y, w, h, format, type, pixels);
}
void GLAD_API_PTR textureSubImage3D(GLuint texture, GLint level, GLint x, GLint y, GLint z, GLsizei w,
                                    GLsizei h, GLsizei d, GLenum format, GLenum type, const void* pixels) {
  check(BoundKind::Texture, texture, "glTextureSubImage3D");
  real.textureSubImage3D(texture, level, x, y, z, w, h, d, format, type, pixels);
}
void GLAD_API_PTR generateTextureMipmap(GLuint texture) {
  check(BoundKind::Texture, texture, "glGenerateTextureMipmap");
  real.generateTextureMipmap(texture);
}
void GLAD_API_PTR getTextureImage(GLuint texture, GLint level, GLenum format, GLenum type, GLsizei bufSize,
                                  void* pixels) {
  check(BoundKind::Texture, texture, "glGetTextureImage");
  real.getTextureImage(texture, level, format, type, bufSize, pixels);
}
void GLAD_API_PTR clearNamedBufferData(GLuint buffer, GLenum internalformat, GLenum format, GLenum type,
                                       const void* data) {
  check(BoundKind::Buffer, buffer, "glClearNamedBufferData");
  real.clearNamedBufferData(buffer, internalformat, format, type, data);
}
void GLAD_API_PTR clearNamedBufferSubData(GLuint buffer, GLenum internalformat, GLintptr offset,
                                          GLsizeiptr size, GLenum format, GLenum type, const void* data) {
  check(BoundKind::Buffer, buffer, "glClearNamedBufferSubData");
  real.clearNamedBufferSubData(buffer, internalformat, offset, size, format, type, data);
}
void GLAD_API_PTR copyNamedBufferSubData(GLuint readBuffer, GLuint writeBuffer, GLintptr readOffset,
                                         GLintptr writeOffset, GLsizeiptr size) {
  check(BoundKind::Buffer, readBuffer, "glCopyNamedBufferSubData (source)");
  check(BoundKind::Buffer, writeBuffer, "glCopyNamedBufferSubData (destination)");
  real.copyNamedBufferSubData(readBuffer, writeBuffer, readOffset, writeOffset, size);
}
void GLAD_API_PTR namedBufferSubData(GLuint buffer, GLintptr offset, GLsizeiptr size, const void* data) {
  check(BoundKind::Buffer, buffer, "glNamedBufferSubData");
  real.namedBufferSubData(buffer, offset, size, data);
}
void GLAD_API_PTR getNamedBufferSubData(GLuint buffer, GLintptr offset, GLsizeiptr size, void* data) {
  check(BoundKind::Buffer, buffer, "glGetNamedBufferSubData");
  real.getNamedBufferSubData(buffer, offset, size, data);
}

// Swaps one pointer for its wrapper; an entry point the driver lacks stays null.
template <class P> void hook(P& glad, P& saved, P wrapper) {
  saved = glad;
  if (glad)
    glad = wrapper;
}
template <class P> void unhook(P& glad, P saved) {
  glad = saved;
}

void install() {
  hook(glad_glBindTextureUnit, real.bindTextureUnit, &bindTextureUnit);
  hook(glad_glBindTexture, real.bindTexture, &bindTexture);
  hook(glad_glBindTextures, real.bindTextures, &bindTextures);
  hook(glad_glBindImageTexture, real.bindImageTexture, &bindImageTexture);
  hook(glad_glBindImageTextures, real.bindImageTextures, &bindImageTextures);
  hook(glad_glBindBuffer, real.bindBuffer, &bindBuffer);
  hook(glad_glBindBufferBase, real.bindBufferBase, &bindBufferBase);
  hook(glad_glBindBufferRange, real.bindBufferRange, &bindBufferRange);
  hook(glad_glBindBuffersBase, real.bindBuffersBase, &bindBuffersBase);
  hook(glad_glBindBuffersRange, real.bindBuffersRange, &bindBuffersRange);
  hook(glad_glVertexArrayVertexBuffer, real.vertexArrayVertexBuffer, &vertexArrayVertexBuffer);
  hook(glad_glVertexArrayElementBuffer, real.vertexArrayElementBuffer, &vertexArrayElementBuffer);
  hook(glad_glNamedFramebufferTexture, real.namedFramebufferTexture, &namedFramebufferTexture);
  hook(glad_glNamedFramebufferTextureLayer, real.namedFramebufferTextureLayer, &namedFramebufferTextureLayer);
  hook(glad_glClearTexImage, real.clearTexImage, &clearTexImage);
  hook(glad_glClearTexSubImage, real.clearTexSubImage, &clearTexSubImage);
  hook(glad_glCopyImageSubData, real.copyImageSubData, &copyImageSubData);
  hook(glad_glTextureSubImage2D, real.textureSubImage2D, &textureSubImage2D);
  hook(glad_glTextureSubImage3D, real.textureSubImage3D, &textureSubImage3D);
  hook(glad_glGenerateTextureMipmap, real.generateTextureMipmap, &generateTextureMipmap);
  hook(glad_glGetTextureImage, real.getTextureImage, &getTextureImage);
  hook(glad_glClearNamedBufferData, real.clearNamedBufferData, &clearNamedBufferData);
  hook(glad_glClearNamedBufferSubData, real.clearNamedBufferSubData, &clearNamedBufferSubData);
  hook(glad_glCopyNamedBufferSubData, real.copyNamedBufferSubData, &copyNamedBufferSubData);
  hook(glad_glNamedBufferSubData, real.namedBufferSubData, &namedBufferSubData);
  hook(glad_glGetNamedBufferSubData, real.getNamedBufferSubData, &getNamedBufferSubData);
}
void uninstall() {
  unhook(glad_glBindTextureUnit, real.bindTextureUnit);
  unhook(glad_glBindTexture, real.bindTexture);
  unhook(glad_glBindTextures, real.bindTextures);
  unhook(glad_glBindImageTexture, real.bindImageTexture);
  unhook(glad_glBindImageTextures, real.bindImageTextures);
  unhook(glad_glBindBuffer, real.bindBuffer);
  unhook(glad_glBindBufferBase, real.bindBufferBase);
  unhook(glad_glBindBufferRange, real.bindBufferRange);
  unhook(glad_glBindBuffersBase, real.bindBuffersBase);
  unhook(glad_glBindBuffersRange, real.bindBuffersRange);
  unhook(glad_glVertexArrayVertexBuffer, real.vertexArrayVertexBuffer);
  unhook(glad_glVertexArrayElementBuffer, real.vertexArrayElementBuffer);
  unhook(glad_glNamedFramebufferTexture, real.namedFramebufferTexture);
  unhook(glad_glNamedFramebufferTextureLayer, real.namedFramebufferTextureLayer);
  unhook(glad_glClearTexImage, real.clearTexImage);
  unhook(glad_glClearTexSubImage, real.clearTexSubImage);
  unhook(glad_glCopyImageSubData, real.copyImageSubData);
  unhook(glad_glTextureSubImage2D, real.textureSubImage2D);
  unhook(glad_glTextureSubImage3D, real.textureSubImage3D);
  unhook(glad_glGenerateTextureMipmap, real.generateTextureMipmap);
  unhook(glad_glGetTextureImage, real.getTextureImage);
  unhook(glad_glClearNamedBufferData, real.clearNamedBufferData);
  unhook(glad_glClearNamedBufferSubData, real.clearNamedBufferSubData);
  unhook(glad_glCopyNamedBufferSubData, real.copyNamedBufferSubData);
  unhook(glad_glNamedBufferSubData, real.namedBufferSubData);
  unhook(glad_glGetNamedBufferSubData, real.getNamedBufferSubData);
}
} // namespace

ScopedBindGuard::ScopedBindGuard(BindGuard& guard) : previous_(g_guard) {
  if (!previous_)
    install();
  g_guard = &guard;
}

ScopedBindGuard::~ScopedBindGuard() {
  g_guard = previous_;
  if (!previous_)
    uninstall();
}

} // namespace terranaut::gl
