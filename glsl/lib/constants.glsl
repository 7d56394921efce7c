// Numeric constants shared by the shader libraries (lighting/brdf.glsl, lib/atmosphere.glsl), so a
// shader may include both.
#ifndef LIB_CONSTANTS_GLSL
#define LIB_CONSTANTS_GLSL
const float kPi = 3.14159265358979;
#endif
