#version 450 core
// cs_cull: one invocation per (chunk, view) copies the chunk's draw command into the view's command
// list, with instanceCount 0 when the chunk cannot add a fragment to that view. Mirrors
// src/planet/chunk_cull.cpp (cullKeeps), which the tests compare it against; the reasoning that makes
// each test conservative is written there.
#include "planet/cull_layout.glsl"

layout(local_size_x = 64) in;

float densityAt(ivec3 i) {
  int n = int(cullCounts.z);
  return cullDensity[i.x + n * (i.y + n * i.z)];
}

// The eye's cell has no corner in solid (outside the volume is air): the eye is on the air side.
bool eyeInAir(vec3 eye) {
  ivec3 c = ivec3(floor((eye - cullOriginCell.xyz) / cullOriginCell.w));
  int cells = int(cullCounts.z) - 1;
  if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(cells)))) return true;
  for (int k = 0; k < 8; ++k)
    if (densityAt(c + ivec3(k & 1, (k >> 1) & 1, k >> 2)) < 0.0) return false;
  return true;
}

// The segment eye -> p passes within sqrt(r2) of the centre.
bool behindBall(vec3 eye, vec3 p, float r2) {
  vec3 v = p - eye;
  float vv = dot(v, v);
  float t = vv > 0.0 ? clamp(-dot(eye, v) / vv, 0.0, 1.0) : 0.0;
  vec3 q = eye + t * v;
  return dot(q, q) < r2;
}

// p lies in the ball's shadow cylinder, on the far side from the light.
bool inBallShadow(vec3 toLight, vec3 p, float r2) {
  float a = dot(p, toLight);
  return a < 0.0 && dot(p, p) - a * a < r2;
}

bool keeps(CullView view, vec3 lo, vec3 hi) {
  for (int i = 0; i < 6; ++i) {
    vec4 pl = view.planes[i];
    vec3 far = mix(lo, hi, greaterThanEqual(pl.xyz, vec3(0.0))); // the box corner deepest inside
    if (dot(pl.xyz, far) + pl.w < 0.0) return false;
  }
  int mode = int(view.eye.w);
  float r = cullOccluder.x;
  if (r <= 0.0 || mode == kCullPlanesOnly) return true;
  if (mode == kCullEyePoint && !eyeInAir(view.eye.xyz)) return true;
  float r2 = r * r;
  // Both hidden regions are convex, so the box is hidden when its eight corners are.
  for (int k = 0; k < 8; ++k) {
    vec3 p = vec3((k & 1) != 0 ? hi.x : lo.x, (k & 2) != 0 ? hi.y : lo.y, (k & 4) != 0 ? hi.z : lo.z);
    bool hidden = mode == kCullEyePoint ? behindBall(view.eye.xyz, p, r2) : inBallShadow(view.eye.xyz, p, r2);
    if (!hidden) return true;
  }
  return false;
}

void main() {
  uint chunk = gl_GlobalInvocationID.x;
  uint view = gl_WorkGroupID.y;
  uint chunks = cullCounts.x;
  if (chunk >= chunks) return;
  ChunkDraw d = cullDraws[chunk];
  DrawArraysIndirectCommand cmd = d.command;
  if (cmd.count > 0u && cmd.instanceCount > 0u) {
    vec3 lo = cullOriginCell.xyz + vec3(d.cellsLo.xyz) * cullOriginCell.w;
    vec3 hi = cullOriginCell.xyz + vec3(d.cellsHi.xyz) * cullOriginCell.w;
    if (!keeps(cullViews[view], lo, hi)) cmd.instanceCount = 0u;
  }
  culled[view * chunks + chunk] = cmd;
}
