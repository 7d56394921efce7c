#version 450 core
// Debug views (--view): replaces the composite, showing one intermediate as an sRGB image.
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "lib/view_uniforms.glsl"
#include "lib/color.glsl"
#include "lib/octahedral.glsl"
#include "shadow/cascades.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = AO_UNIT) uniform sampler2D uAo;
layout(binding = SHADOW_MAP_UNIT) uniform sampler2DArrayShadow uShadow;
layout(binding = DEBUG_HDR_UNIT) uniform sampler2D uHdr;
layout(binding = DEBUG_SKY_UNIT) uniform sampler2D uSky;
layout(binding = OUT_IMAGE, rgba8) uniform writeonly image2D uOut;
// Mirror: passes::DebugViewParams (src/passes/pass_params.h).
layout(std140, binding = PASS_BLOCK) uniform DebugViewParams {
  int uDebugView; // DebugView enum value (frame_inputs.h)
  int uHasSky;
  float uLitExposure;
  vec3 uSkyColor; // shown by `sky` when no sky pass ran
};

// Mirrors of passes::DebugView.
const int kAlbedo = 1, kNormal = 2, kDepth = 3, kShadow = 4, kCascades = 5, kSky = 6, kLit = 7, kAo = 8,
          kMotion = 9;
// Cascade colours; kNoCascade marks geometry that no cascade covers (tests look for it).
const vec3 kCascadeColors[4] = vec3[4](vec3(1, 0.25, 0.25), vec3(0.25, 1, 0.25), vec3(0.25, 0.25, 1), vec3(1, 1, 0.25));
const vec3 kNoCascade = vec3(1, 0, 1);

void main() {
  const ivec2 o = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(o, imageSize(uOut)))) return;
  // The G-buffer may be at a lower render scale than the output (quality low): nearest texel.
  const ivec2 p = ivec2((vec2(o) + 0.5) * vec2(textureSize(uDepth, 0)) / vec2(imageSize(uOut)));
  vec2 uv = (vec2(p) + 0.5) * uViewport.zw;
  float depth = texelFetch(uDepth, p, 0).r;
  bool geometry = depth > 0.0;
  vec4 w = uInvViewProj * vec4(uv * 2.0 - 1.0, depth, 1.0);
  vec3 pos = w.xyz / max(w.w, 1e-20);
  vec3 n = octDecode(texelFetch(uNormal, p, 0).rg);
  float viewDist = -(uView * vec4(pos, 1.0)).z;
  vec3 c = vec3(0.0); // linear colour, sRGB-encoded at the end
  if (uDebugView == kAlbedo) c = texelFetch(uAlbedo, p, 0).rgb;
  else if (uDebugView == kNormal) c = geometry ? srgbToLinear(n * 0.5 + 0.5) : vec3(0.0);
  else if (uDebugView == kDepth) c = geometry ? srgbToLinear(vec3(1.0 - clamp(viewDist / 40.0, 0.0, 1.0))) : vec3(0.0);
  else if (uDebugView == kShadow) c = geometry ? vec3(shadowVisibility(uShadow, pos, n, viewDist)) : vec3(0.0);
  else if (uDebugView == kCascades) {
    int ci = cascadeIndex(viewDist);
    c = !geometry ? vec3(0.0) : (ci < 4 ? kCascadeColors[ci] : kNoCascade);
  } else if (uDebugView == kSky) // the sky pass's pixels (x the lit view's exposure), geometry black
    c = uHasSky != 0 ? (geometry ? vec3(0.0) : texelFetch(uSky, p, 0).rgb * uLitExposure) : uSkyColor;
  else if (uDebugView == kLit) c = texelFetch(uHdr, p, 0).rgb * uLitExposure;
  else if (uDebugView == kAo) c = vec3(texture(uAo, uv).r);
  else if (uDebugView == kMotion) {
    vec2 m = clamp(texelFetch(uMotion, p, 0).rg * 20.0 + 0.5, 0.0, 1.0); // UV units, x20 to be visible
    c = geometry ? srgbToLinear(vec3(m, 0.5)) : vec3(0.0);
  }
  imageStore(uOut, o, vec4(linearToSrgb(c), 1.0));
}
