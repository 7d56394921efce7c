// Cloud parameter block shared by the march, the shadow map and the deferred lighting's cloud-shadow
// lookup. Mirror: src/passes/cloud_layout.h (static_asserts on offsets); its slots and the cloud
// texture units are named in lib/slots.glsl.
#ifndef CLOUDS_CLOUD_LAYOUT_GLSL
#define CLOUDS_CLOUD_LAYOUT_GLSL

#include "lib/slots.glsl"

layout(std140, binding = CLOUD_BLOCK) uniform CloudBlock {
  mat4 cNoiseFrame; // upper 3x3: world -> wind-advected noise frame (clouds_shell.h: cloudNoiseFrame)
  vec4 cShell;      // inner radius, outer radius, coverage, extinction per unit at density 1
  vec4 cNoise;      // base frequency (1/tile), detail frequency, detail erosion, light march length (thicknesses)
  vec4 cFade;       // camera fade start, end (units from the camera), shadow extinction scale, unused
  vec4 cAmbient;    // rgb sky light on the clouds (x sun light), w unused
  ivec4 cSteps;     // march min steps, max steps, overlay stride (1 or 2), shadow-map steps
  vec4 cShadowU;    // cloud shadow map frame: xyz unit axis, w = 1 / (2 * extent); w = 0: no map
  vec4 cShadowV;    // xyz unit axis, w unused
  vec4 cShadowS;    // xyz unit vector toward the sun, w = distance of the map plane from the centre
};

#endif
