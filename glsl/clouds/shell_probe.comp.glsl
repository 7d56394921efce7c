#version 450 core
// Test probe: evaluates shellRange/cloudStepCount for a list of rays so the GPU twin can be compared
// with the CPU one (tests/passes/clouds_shell_test.cpp).
#include "lib/slots.glsl"
#include "clouds/shell.glsl"
layout(local_size_x = 64) in;
struct Probe {
  vec4 origin;    // xyz, w = rInner
  vec4 direction; // xyz, w = rOuter
};
layout(std430, binding = CLOUD_PROBE_BUFFER) readonly buffer Probes { Probe probes[]; };
layout(std430, binding = CLOUD_PROBE_RESULT_BUFFER) writeonly buffer Results { vec4 results[]; }; // t0, t1, steps, 0
uniform int uCount;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(uCount)) return;
  Probe p = probes[i];
  vec2 r = shellRange(p.origin.xyz, p.direction.xyz, p.origin.w, p.direction.w);
  float span = r.y > r.x ? r.y - r.x : 0.0;
  results[i] = vec4(r, float(cloudStepCount(span, p.direction.w - p.origin.w, 16, 64)), 0.0);
}
