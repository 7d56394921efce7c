// Deferred lighting of one geometry pixel: sun (GGX + Lambert, cascaded shadows, cloud shadows) + IBL
// diffuse/specular with AO, hazed by the froxel aerial LUT when AERIAL_LUT is defined. Shared by the
// lighting pass (lighting/deferred.comp.glsl) and the low preset's merged shading pass
// (lighting/shading.comp.glsl), which both bind LightingParams at PASS_BLOCK.
#ifndef LIGHTING_DEFERRED_SHADE_GLSL
#define LIGHTING_DEFERRED_SHADE_GLSL
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "lib/view_uniforms.glsl"
#include "lib/octahedral.glsl"
#include "lighting/brdf.glsl"
#include "shadow/cascades.glsl"
#include "clouds/shadow_sample.glsl"

layout(binding = AO_UNIT) uniform sampler2D uAo;
layout(binding = SHADOW_MAP_UNIT) uniform sampler2DArrayShadow uShadow;
layout(binding = LIGHTING_IRRADIANCE_UNIT) uniform samplerCube uIrradiance;
layout(binding = LIGHTING_PREFILTERED_UNIT) uniform samplerCube uPrefiltered;
layout(binding = LIGHTING_BRDF_LUT_UNIT) uniform sampler2D uBrdfLut;
#ifdef AERIAL_LUT
// The low preset's aerial perspective (src/passes/aerial_lut.h): screen x, y and sqrt(distance / max).
layout(binding = LIGHTING_AERIAL_INSCATTER_UNIT) uniform sampler3D uAerialInScatter;
layout(binding = LIGHTING_AERIAL_TRANSMITTANCE_UNIT) uniform sampler3D uAerialTransmittance;
#endif

// Mirror: passes::LightingParams (src/passes/lighting_pass.h).
layout(std140, binding = PASS_BLOCK) uniform LightingParams {
  vec3 uSkyColor;
  int uWriteSky; // 1: no sky pass ran, fill depth==0 pixels with uSkyColor
  float uPrefilteredMaxMip;
  float uIblIntensity;
  float uAerialMaxDist; // AERIAL_LUT: the distance of the last slice
};

// The lit (and, with AERIAL_LUT, hazed) radiance of the geometry pixel p of reverse-Z depth > 0.
vec3 shadeDeferred(ivec2 p, float depth) {
  vec2 uv = (vec2(p) + 0.5) * uViewport.zw;
  vec4 w = uInvViewProj * vec4(uv * 2.0 - 1.0, depth, 1.0);
  vec3 pos = w.xyz / w.w;
  vec3 albedo = texelFetch(uAlbedo, p, 0).rgb;
  vec3 n = octDecode(texelFetch(uNormal, p, 0).rg);
  vec2 mat = texelFetch(uMaterial, p, 0).rg;
  float rough = clamp(mat.r, 0.045, 1.0);
  float metal = mat.g;
#ifdef WHITE_AO
  float ao = 1.0; // no GTAO (the low preset): the bound AO map is 1x1 white, so skip the lookup
#else
  float ao = texture(uAo, uv).r;
#endif

  vec3 v = normalize(uCameraPos.xyz - pos);
  vec3 l = normalize(uTowardSun.xyz);
  vec3 h = normalize(v + l);
  float ndv = max(dot(n, v), 1e-4);
  float ndl = clamp(dot(n, l), 0.0, 1.0);
  float ndh = clamp(dot(n, h), 0.0, 1.0);
  float vdh = clamp(dot(v, h), 0.0, 1.0);
  float a = rough * rough;
  vec3 f0 = mix(vec3(0.04), albedo, metal);
  vec3 diffColor = albedo * (1.0 - metal);

  // World-Y horizon fade for a setting sun on a flat world. On the planet the player-pinned sun can
  // sit below world y = 0 while overhead locally, so Terranaut bypasses it (spec §8).
  float horizonFade = uTimeFrame.w > 0.5 ? 1.0 : smoothstep(-0.05, 0.05, l.y);

  float viewDist = -(uView * vec4(pos, 1.0)).z;
  float vis = ndl > 0.0 ? shadowVisibility(uShadow, pos, n, viewDist) * cloudShadowTransmittance(pos) : 0.0;
  vec3 f = fSchlick(vdh, f0);
  vec3 spec = dGgx(ndh, a) * vSmithGgxCorrelated(ndv, ndl, a) * f;
  vec3 diff = (1.0 - f) * diffColor / kPi;
  vec3 sun = uSunColor.rgb * uTowardSun.w;
  vec3 direct = (diff + spec) * sun * ndl * vis;

  vec3 fr = fSchlickRoughness(ndv, f0, rough);
  vec2 env = texture(uBrdfLut, vec2(ndv, rough)).rg;
  vec3 irr = texture(uIrradiance, n).rgb;
  vec3 r = reflect(-v, n);
  float specLod = rough * uPrefilteredMaxMip;
#ifdef AERIAL_LUT
  // The low preset (the only one with AERIAL_LUT): the nearest prefiltered mip. llvmpipe filters the
  // second mip of a trilinear lookup only when some lane needs it (a fractional lod), and that second
  // mip was about a sixth of this pass at 448x252; the rough terrain's reflection barely changes.
  specLod = floor(specLod + 0.5);
#endif
  vec3 pre = textureLod(uPrefiltered, r, specLod).rgb;
  vec3 ambient = ((1.0 - fr) * diffColor * irr + pre * (f0 * env.x + env.y)) * ao * uIblIntensity;

  vec3 color = (direct + ambient) * horizonFade;
#ifdef AERIAL_LUT
  // Slice k of N holds the haze to maxDist * (k / (N-1))^2; texel centres sit at (k + 0.5) / N.
  float slices = float(textureSize(uAerialTransmittance, 0).z);
  float k = sqrt(clamp(distance(uCameraPos.xyz, pos) / uAerialMaxDist, 0.0, 1.0)) * (slices - 1.0);
  vec3 tc = vec3(uv, (k + 0.5) / slices);
  color = color * textureLod(uAerialTransmittance, tc, 0.0).rgb + textureLod(uAerialInScatter, tc, 0.0).rgb;
#endif
  return color;
}
#endif
