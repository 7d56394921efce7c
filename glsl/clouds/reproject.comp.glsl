#version 450 core
// Clouds.reproject (quality low, clouds/temporal.glsl): the three overlay texels of each 2x2 block
// that Clouds.march did not march this frame (gl_GlobalInvocationID.z picks which), from last frame's
// overlay. The texel's ray is followed to last frame's cloud distance there (two fixed-point steps),
// projected with last frame's view-projection and sampled bilinearly; taps whose scene distance
// differs from this ray's (an edge moved across) get no weight, and a texel with less than half its
// weight left, or reprojected off the old overlay, takes this frame's freshly marched neighbours
// instead (depth-weighted like the composite). Writes the overlay and its distances (next frame's
// history). CPU reference: src/passes/cloud_temporal.cpp (tests/passes/cloud_temporal_test.cpp).
#include "clouds/temporal.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform image2D uOverlay;             // fresh texels in, the rest out
layout(binding = CLOUD_AUX_IMAGE, rg32f) uniform image2D uAux;             // cloud, scene distance
layout(binding = CLOUD_HISTORY_UNIT) uniform sampler2D uHistory;           // last frame's overlay
layout(binding = CLOUD_HISTORY_AUX_UNIT) uniform sampler2D uHistoryAux;    // and its distances

// The composite's depth weight (clouds/overlay_sample.glsl) on reverse-Z depths.
float freshWeight(float d, float t) {
  float rel = abs(d - t) / max(max(d, t), 1e-7);
  if (rel < 0.1) return 1.0 / (1e-3 + rel);
  return t > d ? 1e-3 : 0.0;
}

void main() {
  ivec2 block = ivec2(gl_GlobalInvocationID.xy);
  int k = int(gl_GlobalInvocationID.z) + 1; // 1..3: the block's texels after the marched one
  ivec2 o = block * 2 + ((tLattice.xy + ivec2(k & 1, k >> 1)) & 1);
  ivec2 osize = imageSize(uOverlay);
  if (any(greaterThanEqual(o, osize))) return;
  CloudRay ray = cloudRay(o);
  vec3 cam = uCameraPos.xyz;

  // Fixed point: the cloud distance last frame stored near where this ray was.
  float t = texelFetch(uHistoryAux, o, 0).x;
  vec2 c = previousOverlayCoord(cam + ray.dir * (t > 0.0 ? t : kCloudSkyDistance));
  t = texelFetch(uHistoryAux, clamp(ivec2(floor(c + 0.5)), ivec2(0), osize - 1), 0).x;
  c = previousOverlayCoord(cam + ray.dir * (t > 0.0 ? t : kCloudSkyDistance));

  vec4 cloud = vec4(0.0);
  float cloudT = 0.0, wsum = 0.0;
  if (all(greaterThanEqual(c, vec2(-0.5))) && all(lessThanEqual(c, vec2(osize) - 0.5))) {
    ivec2 i0 = ivec2(floor(c));
    vec2 f = c - vec2(i0);
    for (int i = 0; i < 4; ++i) {
      ivec2 d = ivec2(i & 1, i >> 1);
      ivec2 tap = clamp(i0 + d, ivec2(0), osize - 1);
      float bil = (d.x == 1 ? f.x : 1.0 - f.x) * (d.y == 1 ? f.y : 1.0 - f.y);
      vec2 aux = texelFetch(uHistoryAux, tap, 0).xy;
      float w = sameSurface(aux.y, ray.tEnd) ? bil : 0.0;
      cloud += w * texelFetch(uHistory, tap, 0);
      cloudT += w * aux.x;
      wsum += w;
    }
  }
  if (wsum >= 0.5) {
    cloud /= wsum;
    cloudT /= wsum;
  } else { // no usable history: this frame's marched texels around o (1, 2 or 4 of them)
    ivec2 r = (o - tLattice.xy) & 1;
    float d = texelFetch(uDepth, min(o * cSteps.z, textureSize(uDepth, 0) - 1), 0).r;
    cloud = vec4(0.0);
    cloudT = 0.0;
    wsum = 0.0;
    for (int i = 0; i < 4; ++i) {
      ivec2 n = o + ivec2((i & 1) == 0 ? -r.x : r.x, (i >> 1) == 0 ? -r.y : r.y);
      if (any(lessThan(n, ivec2(0))) || any(greaterThanEqual(n, osize))) continue;
      float w = freshWeight(d, texelFetch(uDepth, min(n * cSteps.z, textureSize(uDepth, 0) - 1), 0).r);
      cloud += w * imageLoad(uOverlay, n);
      cloudT += w * imageLoad(uAux, n).x;
      wsum += w;
    }
    cloud /= max(wsum, 1e-12);
    cloudT /= max(wsum, 1e-12);
  }
  imageStore(uOverlay, o, cloud);
  imageStore(uAux, o, vec4(cloudT, ray.tEnd, 0.0, 0.0));
}
