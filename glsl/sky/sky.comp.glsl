#version 450 core
// Sky pass: background pixels (reverse-Z depth == 0) get sky radiance from the sky-view LUT, the
// transmittance-tinted sun disk and stars where the sky is dark. Geometry pixels are left untouched.
#include "lib/compute.glsl"
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "lib/atmosphere.glsl"
#include "lib/view_uniforms.glsl"
#include "sky/sky_common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform image2D uHdr;

void main() {
  COMPUTE_TEXEL(p, size, uHdr);
  if (texelFetch(uDepth, p, 0).r != 0.0) return;
  vec2 ndc = texelUv(p, size) * 2.0 - 1.0;
  vec4 nearH = uInvViewProj * vec4(ndc, 1.0, 1.0); // reverse-Z: depth 1 is the near plane
  vec3 pos = uCameraPos.xyz;
  vec3 dir = normalize(nearH.xyz / nearH.w - pos);
  vec3 sunDir = normalize(uTowardSun.xyz);

  vec4 sky = skyFromLut(pos, dir, sunDir);
  vec3 L = sky.rgb;
  vec3 viewPos = normalize(pos) * lutViewHeight(pos);
  bool ground = raySphereNearest(viewPos, dir, bottomRadius()) > 0.0;
  if (!ground) {
    vec3 tView = transmittanceToTop(length(viewPos), dot(dir, normalize(viewPos)));
    L += sunDiskRadiance(dir, sunDir) * tView;
    float starVis = 1.0 - smoothstep(0.0, aStars.y, dot(sky.rgb, vec3(0.2126, 0.7152, 0.0722)));
    L += starField(dir) * aStars.x * starVis * tView;
  }
  imageStore(uHdr, p, vec4(min(L, vec3(60000.0)), 1.0));
}
