// Context capability query and its JSON form for --gl-info.
#include "gl/caps.h"

#include "gl/gl.h"

#include <nlohmann/json.hpp>

namespace terranaut::gl {
namespace {
std::string str(GLenum e) {
  const auto* s = reinterpret_cast<const char*>(glGetString(e));
  return s ? s : "";
}
} // namespace

GlCaps queryCaps() {
  GlCaps c;
  c.vendor = str(GL_VENDOR);
  c.renderer = str(GL_RENDERER);
  c.version = str(GL_VERSION);
  c.glslVersion = str(GL_SHADING_LANGUAGE_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &c.major);
  glGetIntegerv(GL_MINOR_VERSION, &c.minor);
  c.software =
      c.renderer.find("llvmpipe") != std::string::npos || c.renderer.find("softpipe") != std::string::npos;
  const bool gl46 = c.major > 4 || (c.major == 4 && c.minor >= 6);
  c.spirv = gl46 || GLAD_GL_ARB_gl_spirv;
  c.anisotropic = gl46 || GLAD_GL_ARB_texture_filter_anisotropic || GLAD_GL_EXT_texture_filter_anisotropic;
  c.polygonOffsetClamp = gl46 || GLAD_GL_ARB_polygon_offset_clamp;
  c.indirectParameters = gl46 || GLAD_GL_ARB_indirect_parameters;
  c.shaderDrawParameters = gl46 || GLAD_GL_ARB_shader_draw_parameters;
  c.bindlessTexture = GLAD_GL_ARB_bindless_texture;
  c.khrDebug = GLAD_GL_KHR_debug || c.major > 4 || (c.major == 4 && c.minor >= 3);
  c.meshShaderNV = GLAD_GL_NV_mesh_shader;
  if (c.anisotropic)
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &c.maxAnisotropy);
  glGetIntegerv(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS, &c.maxComputeInvocations);
  glGetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &c.maxSsboSize);
  return c;
}

std::string capsToJson(const GlCaps& c, const std::string& backend) {
  nlohmann::json j;
  j["backend"] = backend;
  j["vendor"] = c.vendor;
  j["renderer"] = c.renderer;
  j["version"] = c.version;
  j["glsl_version"] = c.glslVersion;
  j["context_version"] = std::to_string(c.major) + "." + std::to_string(c.minor);
  j["features"] = {{"GL_ARB_gl_spirv", c.spirv},
                   {"anisotropic_filtering", c.anisotropic},
                   {"max_anisotropy", c.maxAnisotropy},
                   {"polygon_offset_clamp", c.polygonOffsetClamp},
                   {"indirect_parameters", c.indirectParameters},
                   {"shader_draw_parameters", c.shaderDrawParameters},
                   {"bindless_texture", c.bindlessTexture},
                   {"khr_debug", c.khrDebug},
                   {"nv_mesh_shader", c.meshShaderNV},
                   {"max_compute_invocations", c.maxComputeInvocations},
                   {"max_ssbo_bytes", c.maxSsboSize}};
  return j.dump();
}

} // namespace terranaut::gl
