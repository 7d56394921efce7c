#version 450 core
// Writes 3 * index (+ OFFSET when defined) into an SSBO: a program whose results prove it really ran.
#ifndef OFFSET
#define OFFSET 0
#endif
layout(local_size_x = 4) in;
layout(std430, binding = 0) buffer Out { uint values[]; };
void main() { values[gl_GlobalInvocationID.x] = 3u * gl_GlobalInvocationID.x + uint(OFFSET); }
