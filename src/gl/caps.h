// GlCaps: what the current context is (vendor, renderer, versions) and which optional features it has.
#pragma once

#include <string>

namespace terranaut::gl {

struct GlCaps {
  std::string vendor, renderer, version, glslVersion;
  int major = 0, minor = 0;
  // Mesa's CPU rasterisers (llvmpipe, softpipe): timer queries are garbage there and every texel costs.
  bool software = false;
  bool spirv = false;              // GL_ARB_gl_spirv (core in 4.6)
  bool anisotropic = false;        // GL_ARB/EXT_texture_filter_anisotropic
  bool polygonOffsetClamp = false; // GL_ARB_polygon_offset_clamp (core in 4.6)
  bool indirectParameters = false; // GL_ARB_indirect_parameters (core in 4.6)
  bool shaderDrawParameters = false;
  bool bindlessTexture = false;
  bool khrDebug = false;
  bool meshShaderNV = false;
  float maxAnisotropy = 1.0f;
  int maxComputeInvocations = 0;
  int maxSsboSize = 0;
};

GlCaps queryCaps(); // needs a current context with glad loaded
std::string capsToJson(const GlCaps& caps, const std::string& backend);

} // namespace terranaut::gl
