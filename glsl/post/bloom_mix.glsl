// The bloom mix, shared by Bloom.mix (glsl/post/bloom_mix.comp.glsl) and the composite that folds it
// in (glsl/composite/composite.comp.glsl): hdr + intensity * (bloom - hdr), bloom = the accumulated
// finest (half-res) level / level count, so the mix is energy conserving (a lerp between two images
// of about the same total). One bilinear tap upsamples the chain: every coarser step already had its
// tent, and full-res taps are costly.
#ifndef POST_BLOOM_MIX_GLSL
#define POST_BLOOM_MIX_GLSL
// Mirror: passes::BloomMixParams (src/passes/pass_params.h).
layout(std140, binding = PASS_BLOCK) uniform BloomMixParams {
  float uIntensity; // 0: no bloom (the composite without a bloom chain samples nothing)
  float uInvLevels;
};

vec3 bloomMix(vec3 hdr, sampler2D chain, vec2 uv) {
  if (uIntensity == 0.0) return hdr;
  return mix(hdr, textureLod(chain, uv, 0.0).rgb * uInvLevels, uIntensity);
}
#endif
