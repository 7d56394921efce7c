// The brush gizmo as a function: an analytic ray hit per pixel against the brush's shape (a sphere, or
// the stamp's cube / cylinder in its frame), tested against the scene depth and blended over the
// pixel's radiance; the flatten brush adds its plane as a disc with a bright rim, fainter where the
// terrain hides it. Used by the gizmo pass (gizmo/brush.comp.glsl) and the low preset's merged shading
// pass (lighting/shading.comp.glsl), which draws it before the clouds as the separate passes do.
#ifndef GIZMO_BRUSH_GIZMO_GLSL
#define GIZMO_BRUSH_GIZMO_GLSL
#include "lib/compute.glsl"
#include "lib/slots.glsl"
#include "lib/view_uniforms.glsl"

// Mirror: passes::BrushGizmoParams (src/passes/pass_params.h).
layout(std140, binding = GIZMO_BLOCK) uniform BrushGizmoParams {
  vec4 uSphere;      // xyz centre, w radius
  vec3 uColor;
  float uAlpha;
  mat3 uShapeFrame;  // columns: right, up, forward (orthonormal)
  int uShape;        // 0 sphere, 1 cube, 2 cylinder (half size uShapeHalf, axes uShapeFrame)
  float uShapeHalf;
  int uPlaneOn;      // 1: draw the flatten plane
  vec4 uPlane;       // xyz unit normal (into air), w = dot(normal, point on the plane)
  vec3 uPlaneColor;
  ivec2 uOrigin;     // the shape's screen rectangle [uOrigin, uRectMax) (gizmo_pass.cpp: brushGizmoRect)
  ivec2 uRectMax;
};

const float kFar = 3.4e38;

vec3 worldAt(vec2 ndc, float depth) {
  vec4 w = uInvViewProj * vec4(ndc, depth, 1.0);
  return w.xyz / w.w;
}

// Front hit of the ray (ro, rd) with the shape: t (kFar when missed or when the camera is inside),
// world normal and an edge weight (1 on the box / cylinder edges, 0 elsewhere).
float hitShape(vec3 ro, vec3 rd, out vec3 n, out float edge) {
  edge = 0.0;
  if (uShape == 0) {
    vec3 oc = ro - uSphere.xyz;
    float b = dot(oc, rd);
    float h = b * b - (dot(oc, oc) - uSphere.w * uSphere.w);
    if (h < 0.0) return kFar;
    float t = -b - sqrt(h);
    if (t < 0.0) return kFar; // camera inside the brush: no front surface to draw
    n = normalize(oc + rd * t);
    return t;
  }
  vec3 lo = (ro - uSphere.xyz) * uShapeFrame; // into the shape's frame (transpose of an orthonormal basis)
  vec3 ld = rd * uShapeFrame;
  float s = uShapeHalf;
  float w = 0.08 * s; // edge band width
  if (uShape == 1) {
    vec3 inv = 1.0 / ld;
    vec3 t0 = (-s - lo) * inv, t1 = (s - lo) * inv;
    vec3 tmin = min(t0, t1), tmax = max(t0, t1);
    float tn = max(max(tmin.x, tmin.y), tmin.z), tf = min(min(tmax.x, tmax.y), tmax.z);
    if (tn > tf || tn < 0.0) return kFar;
    vec3 ln = step(vec3(tn), tmin) * -sign(ld);
    n = uShapeFrame * ln;
    vec3 q = abs(lo + ld * tn);
    vec3 near = step(vec3(s - w), q); // face coordinate is s on its own axis; two near s: an edge
    edge = step(2.0, near.x + near.y + near.z);
    return tn;
  }
  // Cylinder of radius s around the up axis (y), half height s.
  float a = dot(ld.xz, ld.xz), b = dot(lo.xz, ld.xz), c = dot(lo.xz, lo.xz) - s * s;
  float tBest = kFar;
  vec3 lnBest = vec3(0.0);
  if (a > 1e-8) {
    float h = b * b - a * c;
    if (h >= 0.0) {
      float t = (-b - sqrt(h)) / a;
      if (t >= 0.0 && abs(lo.y + ld.y * t) <= s) {
        tBest = t;
        lnBest = vec3((lo.xz + ld.xz * t).x, 0.0, (lo.xz + ld.xz * t).y) / s;
      }
    }
  }
  if (abs(ld.y) > 1e-8) {
    float t = (sign(lo.y) * s - lo.y) / ld.y; // the cap facing the camera
    vec2 q = lo.xz + ld.xz * t;
    if (t >= 0.0 && t < tBest && dot(q, q) <= s * s) {
      tBest = t;
      lnBest = vec3(0.0, sign(lo.y), 0.0);
    }
  }
  if (tBest == kFar) return kFar;
  vec3 q = lo + ld * tBest;
  edge = step(s - w, abs(q.y)) * step(s - w, length(q.xz));
  n = uShapeFrame * lnBest;
  return tBest;
}

// Blends the gizmo over rgb at pixel p (of size) whose scene depth is `depth` (reverse-Z, 0 = none);
// touched: the gizmo covers p (else rgb comes back unchanged).
vec3 brushGizmoBlend(ivec2 p, ivec2 size, float depth, vec3 rgb, out bool touched) {
  vec2 ndc = texelUv(p, size) * 2.0 - 1.0;
  vec3 ro = uCameraPos.xyz;
  vec3 rd = normalize(worldAt(ndc, 0.5) - ro);
  float scene = depth > 0.0 ? distance(worldAt(ndc, depth), ro) : kFar;
  touched = false;
  // The plane first: it lies inside the sphere, behind the sphere's front surface.
  float denom = dot(uPlane.xyz, rd);
  if (uPlaneOn == 1 && abs(denom) > 1e-6) {
    float t = (uPlane.w - dot(uPlane.xyz, ro)) / denom;
    float h = dot(uPlane.xyz, uSphere.xyz) - uPlane.w; // sphere centre's height above the plane
    float discR = sqrt(max(uSphere.w * uSphere.w - h * h, 0.0));
    float r = distance(ro + rd * t, uSphere.xyz - uPlane.xyz * h);
    if (t > 0.0 && r < discR) {
      float rim = smoothstep(discR * 0.88, discR * 0.97, r);
      // Terrain on the plane itself (flat ground) counts as not hiding it: a 2% band, no flicker.
      bool hidden = scene < t * 0.98;
      float a = (0.28 + 0.6 * rim) * (hidden ? 0.35 : 1.0);
      rgb = mix(rgb, uPlaneColor * (1.0 + 2.0 * rim), a);
      touched = true;
    }
  }

  vec3 n;
  float edge;
  float t = hitShape(ro, rd, n, edge);
  if (t < kFar && scene >= t) {
    float rim = pow(1.0 - clamp(abs(dot(n, -rd)), 0.0, 1.0), 3.0);
    rim = max(rim, edge);
    float a = clamp(uAlpha + 0.5 * rim, 0.0, 1.0);
    rgb = mix(rgb, uColor * (1.0 + 2.0 * rim), a);
    touched = true;
  }
  return rgb;
}

// p lies in the shape's screen rectangle (outside it the gizmo cannot cover anything).
bool inBrushGizmoRect(ivec2 p) { return all(greaterThanEqual(p, uOrigin)) && all(lessThan(p, uRectMax)); }
#endif
