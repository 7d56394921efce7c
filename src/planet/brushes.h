// Sculpting kernels beyond PlanetDensity::edit's add/carve sphere: smooth, flatten and stamp. Plain
// functions over the CPU density (the single source of truth): each changes interior samples only (the
// outer ring stays +kBorderDensity so the mesh closes), grows the dirty box by what it touched (the GPU
// mirror uploads just that) and returns false, field untouched, for non-finite or degenerate input.
#pragma once

#include "planet/planet_density.h"

#include <glm/glm.hpp>

namespace terranaut::planet {

enum class StampShape { Cube = 0, Cylinder = 1 };

// Interior sample box covering the world-space cube center +- halfExtent (what a brush may touch).
DirtyBox interiorBox(const PlanetDensity& d, glm::vec3 center, float halfExtent);

// Smoothstep falloff weight of a sample at distance dist from the centre of a radius-r sphere (1 at the
// centre, 0 at and beyond r): the same profile edit() uses.
float brushFalloff(float dist, float radius);

// Moves each sample inside the sphere toward the mean of its 6 neighbours (all read before any is
// written) by amount * falloff, amount in [0, 1]. Relaxes bumps and pits, keeps flat regions.
bool smoothSphere(PlanetDensity& d, glm::vec3 center, float radius, float amount);

// Moves each sample inside the sphere toward the signed distance to the plane (point, unit normal
// pointing into air) by amount * falloff: above the plane becomes air, below solid, so the surface
// is pulled onto the plane (roads, landing pads).
bool flattenSphere(PlanetDensity& d, glm::vec3 center, float radius, glm::vec3 planePoint,
                   glm::vec3 planeNormal, float amount);

// Signed distance to a stamp shape centred at center with axis up (unit) and forward (unit, perpendicular to
// up): a cube of half size `half`, or a cylinder of radius `half` and half height `half` along up.
float stampDistance(StampShape shape, glm::vec3 p, glm::vec3 center, glm::vec3 up, glm::vec3 forward,
                    float half);

// Adds (union: min(density, sdf)) or carves (max(density, -sdf)) the shape in one go.
bool stamp(PlanetDensity& d, StampShape shape, glm::vec3 center, glm::vec3 up, glm::vec3 forward, float half,
           bool add);

} // namespace terranaut::planet
