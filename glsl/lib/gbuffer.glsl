// The G-buffer as the full-screen passes sample it (written by glsl/gbuffer/*; slots in
// lib/slots.glsl, C++ src/passes/slots.h). A pass that leaves one unused leaves it inactive.
#ifndef LIB_GBUFFER_GLSL
#define LIB_GBUFFER_GLSL
#include "lib/slots.glsl"
layout(binding = GBUFFER_ALBEDO_UNIT) uniform sampler2D uAlbedo;     // rgb albedo
layout(binding = GBUFFER_NORMAL_UNIT) uniform sampler2D uNormal;     // octahedral world normal
layout(binding = GBUFFER_MATERIAL_UNIT) uniform sampler2D uMaterial; // roughness, metalness
layout(binding = GBUFFER_DEPTH_UNIT) uniform sampler2D uDepth;       // reverse-Z: 0 = nothing drawn
layout(binding = GBUFFER_MOTION_UNIT) uniform sampler2D uMotion;     // current - previous, UV units
#endif
