// GtaoFilterParams: the depth-aware GTAO filters' block (denoise and upsample), declared once here.
// Mirror: passes::GtaoFilterParams (src/passes/pass_params.h). Include after lib/slots.glsl.
layout(std140, binding = PASS_BLOCK) uniform GtaoFilterParams {
  float uDepthTolerance; // relative view-distance difference that gets zero weight
};
