// Ground motion: one probe per tried displacement (body samples, ground probe, slope ahead) and the
// collide-and-slide loop that removes the blocked component and keeps the rest along the obstacle.
#include "game/ground_motion.h"

#include "game/planet_controller.h"

#include <cmath>

namespace terranaut::game {

using planet::PlanetDensity;

namespace {

constexpr float kDegToRad = 0.0174532925f;
const float kMaxSlopeRise = std::tan(kMaxSlopeDeg * kDegToRad) * kSlopeBaseline;

// The obstacle normal n projected into the tangent plane at up, facing the mover. A normal that is
// mostly radial (a ceiling, or the blur of a ledge edge) or that does not oppose the move says nothing
// about which way to slide, so the move direction itself is blocked.
glm::vec3 tangentNormal(glm::vec3 n, glm::vec3 up, glm::vec3 dir) {
  const float nl = glm::length(n);
  glm::vec3 t = n - glm::dot(n, up) * up;
  const float tl = glm::length(t);
  if (!(nl > 1e-12f) || tl < 0.25f * nl)
    return -dir;
  t /= tl;
  if (glm::dot(t, dir) > -0.05f)
    return -dir;
  return t;
}

// Which way to round an obstacle met exactly head-on: the remembered side, else the intent's right.
glm::vec3 sideHintOf(const SlideMemory& memory, glm::vec3 up, glm::vec3 intent) {
  if (memory.active)
    return memory.follow;
  return glm::cross(intent, up);
}

} // namespace

float slopeDegrees(glm::vec3 groundNormal, glm::vec3 up) {
  const float l = glm::length(groundNormal);
  if (!(l > 1e-12f))
    return 0.0f;
  const float c = glm::clamp(glm::dot(groundNormal / l, glm::normalize(up)), -1.0f, 1.0f);
  return std::acos(c) / kDegToRad;
}

ProbeResult probeMove(const PlanetDensity& density, glm::vec3 foot, glm::vec3 delta, bool grounded) {
  ProbeResult res;
  const glm::vec3 up = glm::normalize(foot);
  const float dl = glm::length(delta);
  const bool moving = dl > 1e-7f;
  const glm::vec3 dir = moving ? delta / dl : glm::vec3(0.0f);
  // The move follows the sphere at the current radius; the ground probe then follows the relief.
  const glm::vec3 cand = moving ? glm::normalize(foot + delta) * glm::length(foot) : foot;
  const glm::vec3 cu = glm::normalize(cand);
  const glm::vec3 fwd = moving ? transportTangent(dir, cu, dir) : glm::vec3(0.0f);

  // Body: from just above the step height (grounded) or the knees (airborne) up to the head.
  const float low = grounded ? kStepHeight + 0.05f : 0.3f;
  // The top sample sits a little under the head, so a head grazing a ceiling (a gap that fits the body
  // exactly) does not block every move; the controller's buried test has the same tolerance.
  const float top = kBodyTop - 0.1f;
  const float heights[3] = {low, 0.5f * (low + top), top};
  for (float h : heights) {
    for (float ahead : {0.0f, kBodyRadius}) {
      if (ahead > 0.0f && !moving)
        continue;
      const glm::vec3 p = cand + cu * h + fwd * ahead;
      if (density.sampleDensity(p) < 0.0f) {
        res.block.wall = true;
        res.block.normal = moving ? tangentNormal(density.gradient(p), up, dir) : glm::vec3(0.0f);
        return res;
      }
    }
  }
  res.ok = true;
  res.foot = cand;
  if (!grounded)
    return res;

  // Ground from the head down: inside an air pocket under an overhang the probe stays below its roof.
  auto hit = density.raycast(cand + cu * kBodyTop, -cu, kBodyTop + kSnapDownDepth);
  if (!hit)
    return res; // walked off a ledge
  // The probe found ground above the step height (a sliver between body samples) or the body would not
  // fit standing on it (the head in an overhang): a wall.
  const float rise = glm::dot(hit->position - cand, cu);
  if (rise > kStepHeight + 0.1f ||
      density.sampleDensity(hit->position + glm::normalize(hit->position) * top) < 0.0f) {
    res.ok = false;
    res.foot = foot;
    res.block.wall = true;
    res.block.normal = moving ? tangentNormal(hit->normal, up, dir) : glm::vec3(0.0f);
    return res;
  }
  res.onGround = true;
  res.foot = hit->position;
  res.groundNormal = hit->normal;
  if (!moving)
    return res;

  // Slope: rise of the ground one baseline ahead. A step up to kStepHeight stays under the limit (the
  // baseline is chosen so), a steeper face does not, and noise in the gradient normal does not matter.
  const glm::vec3 g = hit->position;
  const glm::vec3 gu = glm::normalize(g);
  const glm::vec3 look = glm::normalize(g + transportTangent(fwd, gu, fwd) * kSlopeBaseline) * glm::length(g);
  const glm::vec3 lu = glm::normalize(look);
  auto ahead = density.raycast(look + lu * kBodyTop, -lu, kBodyTop + kMaxSlopeRise);
  if (ahead) {
    const float rise = glm::dot(ahead->position - g, lu);
    if (rise > kMaxSlopeRise) {
      res.ok = false;
      res.onGround = false;
      res.foot = foot;
      res.block.steep = true;
      res.block.normal = tangentNormal(ahead->normal, up, dir);
    }
  }
  return res;
}

SlideResult collideAndSlide(const PlanetDensity& density, glm::vec3 foot, glm::vec3 delta, bool grounded,
                            SlideMemory& memory) {
  SlideResult out;
  out.foot = foot;
  const glm::vec3 up = glm::normalize(foot);
  const float want = glm::length(delta);
  auto accept = [&](const ProbeResult& pr, glm::vec3 moved) {
    out.foot = pr.foot;
    out.onGround = pr.onGround;
    out.groundNormal = pr.groundNormal;
    out.tangentDistance = glm::length(moved);
    return out;
  };
  const ProbeResult first = probeMove(density, foot, delta, grounded);
  if (first.ok) {
    // The slide keeps a little off the face, so the intent is free now and then while rounding an
    // obstacle: the side is forgotten only after a while of free moves.
    if (++memory.freeSteps > kSlideMemorySteps)
      memory = {};
    return accept(first, delta);
  }
  memory.freeSteps = 0;
  out.blocked = true;
  out.lastBlock = first.block;
  out.blocks = 1;
  // A new intent (turned more than ~30 degrees) forgets the side the last obstacle was rounded by.
  const glm::vec3 intent = want > 1e-7f ? delta / want : glm::vec3(0.0f);
  if (memory.active && glm::dot(transportTangent(memory.intent, up, intent), intent) < 0.87f)
    memory = {};

  // Remove the component into the obstacle, keep the rest along it. Nearly head-on, the slide still
  // moves at kMinSlideFraction of the intent, toward the side the intent leans to (or the side this
  // obstacle was already being rounded by), so holding a key against a hill walks round it.
  const glm::vec3 n = first.block.normal;
  glm::vec3 along = glm::cross(up, n);
  const float al = glm::length(along);
  if (want > 1e-7f && al > 1e-6f) {
    along /= al;
    const glm::vec3 projected = delta - std::min(glm::dot(delta, n), 0.0f) * n;
    const float lean = glm::dot(projected, along);
    float side = std::fabs(lean) > 0.25f * want
                     ? (lean > 0.0f ? 1.0f : -1.0f)
                     : (glm::dot(along, sideHintOf(memory, up, intent)) >= 0.0f ? 1.0f : -1.0f);
    if (memory.active)
      side = glm::dot(along, transportTangent(memory.follow, up, along)) >= 0.0f ? 1.0f : -1.0f;
    for (int attempt = 0; attempt < 2; ++attempt) {
      // The projected length when following it, else (and at least) the minimum slide.
      const float len =
          side * lean > 0.0f ? std::max(std::fabs(lean), kMinSlideFraction * want) : kMinSlideFraction * want;
      // A little off the face too: the gradient normal is not exact, and a slide drifting into the
      // obstacle would block and turn round every few steps.
      const glm::vec3 slide = glm::normalize(along * side + n * 0.15f) * len;
      const ProbeResult pr = probeMove(density, foot, slide, grounded);
      if (pr.ok) {
        memory.active = true;
        memory.follow = along * side;
        memory.intent = intent;
        return accept(pr, slide);
      }
      out.lastBlock = pr.block;
      out.blocks += 1;
      side = -side; // a crease that way: round the obstacle the other way
    }
  }
  // Fully blocked: stay, but keep the ground contact current (an edit may have moved it).
  const ProbeResult stay = probeMove(density, foot, glm::vec3(0.0f), grounded);
  out.foot = stay.ok ? stay.foot : foot;
  out.onGround = stay.ok ? stay.onGround : grounded;
  out.groundNormal = stay.groundNormal;
  return out;
}

} // namespace terranaut::game
