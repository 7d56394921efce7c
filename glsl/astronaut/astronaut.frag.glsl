#version 450 core
// Astronaut G-buffer fill: base colour factor x texture, metallic-roughness, octahedral normal, motion.
// uOpacity < 1 (the camera forced close to the helmet, src/game/framing.h) discards an ordered 4x4
// dither of the fragments; the pattern shifts every frame so TAA resolves it to a see-through figure.
#include "lib/octahedral.glsl"
#include "lib/view_uniforms.glsl"
in vec3 vNormal;
in vec2 vUv;
in vec4 vClip;
in vec4 vPrevClip;
layout(binding = 0) uniform sampler2D uBaseColorTex; // sRGB texture (or 1x1 white)
uniform vec4 uBaseColor;
uniform vec2 uMaterial; // roughness, metalness
uniform float uOpacity;  // 1 drawn .. 0 gone
layout(location = 0) out vec4 oAlbedo;
layout(location = 1) out vec2 oNormal;
layout(location = 2) out vec2 oMaterial;
layout(location = 3) out vec2 oMotion;
// Bayer 4x4 thresholds in (0, 1): exactly k/16 of every 4x4 block passes an opacity of k/16.
float ditherThreshold(uvec2 p) {
  const uint bayer[16] = uint[16](0u, 8u, 2u, 10u, 12u, 4u, 14u, 6u, 3u, 11u, 1u, 9u, 15u, 7u, 13u, 5u);
  return (float(bayer[(p.y & 3u) * 4u + (p.x & 3u)]) + 0.5) / 16.0;
}
void main() {
  if (uOpacity < 1.0) {
    // Per-frame offset: 16 frames visit all 16 shifts of the block, so every pixel sees every
    // threshold and the TAA history converges on the opacity.
    uint i = uint(uTimeFrame.y) & 15u;
    uvec2 offset = uvec2(i & 3u, ((i >> 2u) + 2u * (i & 1u)) & 3u);
    if (ditherThreshold(uvec2(gl_FragCoord.xy) + offset) >= uOpacity)
      discard;
  }
  vec3 n = normalize(gl_FrontFacing ? vNormal : -vNormal);
  oAlbedo = vec4((uBaseColor * texture(uBaseColorTex, vUv)).rgb, 1.0);
  oNormal = octEncode(n);
  oMaterial = uMaterial;
  oMotion = (vClip.xy / vClip.w - vPrevClip.xy / vPrevClip.w) * 0.5;
}
