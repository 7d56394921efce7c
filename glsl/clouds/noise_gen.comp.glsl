#version 450 core
// Tiling cloud noise, generated once at start-up into a 3D RGBA8 texture (Schneider 2015 / Hillaire
// 2016 layout). BASE: r = Perlin-Worley, gba = Worley fBm at rising frequencies.
// DETAIL: rgb = Worley fBm at rising frequencies (the erosion noise). Every lattice wraps at the
// texture size, so the field tiles seamlessly under GL_REPEAT.
#include "lib/slots.glsl"
#include "lib/noise.glsl"
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(binding = OUT_IMAGE, rgba8) uniform writeonly image3D uNoise;

// Inverted Worley (1 at feature points, 0 far away) with `cells` cells per tile.
float worley(vec3 uvw, int cells, uint seed) {
  vec3 p = uvw * float(cells);
  ivec3 c = ivec3(floor(p));
  vec3 f = p - vec3(c);
  float d2 = 1e9;
  for (int z = -1; z <= 1; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x) {
        ivec3 o = ivec3(x, y, z);
        uvec3 id = uvec3((c + o + cells) % cells) + uvec3(seed, seed * 7u, seed * 13u);
        vec3 d = vec3(o) + hash33(id) - f;
        d2 = min(d2, dot(d, d));
      }
  return 1.0 - clamp(sqrt(d2), 0.0, 1.0);
}

vec3 gradient(ivec3 c, int period, uint seed) {
  uvec3 id = uvec3((c % period + period) % period) + uvec3(seed * 3u, seed * 5u, seed * 11u);
  return normalize(hash33(id) * 2.0 - 1.0 + 1e-4);
}

// Tiling gradient noise in [-1, 1] (roughly), quintic fade.
float perlin(vec3 uvw, int period, uint seed) {
  vec3 p = uvw * float(period);
  ivec3 c = ivec3(floor(p));
  vec3 f = p - vec3(c);
  vec3 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  float n[8];
  for (int i = 0; i < 8; ++i) {
    ivec3 o = ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    n[i] = dot(gradient(c + o, period, seed), f - vec3(o));
  }
  float x0 = mix(mix(n[0], n[1], u.x), mix(n[2], n[3], u.x), u.y);
  float x1 = mix(mix(n[4], n[5], u.x), mix(n[6], n[7], u.x), u.y);
  return mix(x0, x1, u.z);
}

float fbm3(float a, float b, float c) { return a * 0.625 + b * 0.25 + c * 0.125; }
float remap(float v, float lo, float hi, float nlo, float nhi) {
  return nlo + (v - lo) / (hi - lo) * (nhi - nlo);
}

void main() {
  ivec3 size = imageSize(uNoise);
  ivec3 t = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(t, size))) return;
  vec3 uvw = (vec3(t) + 0.5) / vec3(size);
#ifdef DETAIL
  float w2 = worley(uvw, 2, 101u), w4 = worley(uvw, 4, 102u), w8 = worley(uvw, 8, 103u);
  float w16 = worley(uvw, 16, 104u);
  imageStore(uNoise, t, vec4(fbm3(w2, w4, w8), fbm3(w4, w8, w16), fbm3(w8, w16, w16), 1.0));
#else
  float w4 = worley(uvw, 4, 1u), w8 = worley(uvw, 8, 2u), w16 = worley(uvw, 16, 3u);
  float w32 = worley(uvw, 32, 4u);
  float p = perlin(uvw, 4, 5u) + 0.5 * perlin(uvw, 8, 6u) + 0.25 * perlin(uvw, 16, 7u);
  p = clamp(p * 0.5 + 0.5, 0.0, 1.0);
  // Perlin-Worley: billowy Worley cells carved out of the connected Perlin shapes.
  float pw = clamp(remap(p, 0.0, 1.0, fbm3(w4, w8, w16), 1.0), 0.0, 1.0);
  imageStore(uNoise, t, vec4(pw, fbm3(w4, w8, w16), fbm3(w8, w16, w32), fbm3(w16, w32, w32)));
#endif
}
