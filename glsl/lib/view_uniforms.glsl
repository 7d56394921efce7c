// The per-frame view block, bound at binding 0 by the renderer. Mirror: src/passes/frame_inputs.h.
#ifndef LIB_VIEW_UNIFORMS_GLSL
#define LIB_VIEW_UNIFORMS_GLSL
#include "lib/slots.glsl"
layout(std140, binding = VIEW_BLOCK) uniform ViewBlock {
  mat4 uView;
  mat4 uProj;
  mat4 uViewProj;
  mat4 uInvViewProj;
  mat4 uPrevViewProj;
  mat4 uUnjitteredViewProj;
  vec4 uCameraPos;  // w = planet radius
  vec4 uTowardSun;  // w = sun intensity
  vec4 uSunColor;
  vec4 uViewport;   // w, h, 1/w, 1/h
  vec4 uJitter;
  vec4 uTimeFrame;  // time, frame, near, disableHorizonFade
};
#endif
