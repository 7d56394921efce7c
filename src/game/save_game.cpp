// buildSave / restoreSave (see save_game.h).
#include "game/save_game.h"

#include <cmath>

namespace terranaut::game {

std::vector<std::byte> buildSave(const Simulation& sim, int level) {
  const planet::PlanetDensity& d = sim.density();
  const ControllerState& s = sim.controller().state();
  const OrbitCamera& cam = sim.camera();
  SaveHeader h;
  h.grid = static_cast<std::uint32_t>(d.size());
  h.generatorVersion = planet::kGeneratorVersion;
  h.seed = sim.seed();
  h.position = s.position;
  h.heading = s.heading;
  h.cameraReference = cam.reference();
  h.cameraYaw = cam.yaw();
  h.cameraPitch = cam.pitch();
  h.cameraDistance = cam.distance();
  h.brushKind = static_cast<std::uint32_t>(sim.brush().kind());
  h.stampShape = static_cast<std::uint32_t>(sim.brush().shape());
  h.brushRadius = sim.brush().radius();
  h.encoding = DensityEncoding::Raw;
  std::vector<std::byte> raw = serialiseSave(h, floatWords(d.data()), level);
  if (sim.pristine().size() != d.data().size())
    return raw;
  h.encoding = DensityEncoding::XorSeed;
  std::vector<std::byte> diff = serialiseSave(h, xorWords(d.data(), sim.pristine()), level);
  return diff.size() < raw.size() ? diff : raw;
}

std::string restoreSave(Simulation& sim, const SaveData& save) {
  const SaveHeader& h = save.header;
  const int n = sim.density().size();
  if (h.grid != static_cast<std::uint32_t>(n)) {
    return "save is grid " + std::to_string(h.grid) + ", this game runs grid " + std::to_string(n) +
           " (start with --grid " + std::to_string(h.grid) + ")";
  }
  if (save.words.size() != static_cast<std::size_t>(n) * n * n)
    return "payload does not hold grid^3 samples";
  std::vector<float> reference;
  if (h.encoding == DensityEncoding::XorSeed) {
    if (h.generatorVersion != planet::kGeneratorVersion) {
      return "save stores its planet relative to generator version " + std::to_string(h.generatorVersion) +
             ", this build generates version " + std::to_string(planet::kGeneratorVersion);
    }
    if (h.seed == sim.seed() && sim.pristine().size() == save.words.size()) {
      reference = sim.pristine();
    } else {
      planet::PlanetDensity seedPlanet(n);
      seedPlanet.generate(h.seed);
      reference = seedPlanet.data();
    }
  }
  std::vector<float> data;
  decodeWords(save.words, h.encoding, reference, data);
  for (float v : data)
    if (!std::isfinite(v))
      return "density holds non-finite samples";
  const float r = glm::length(h.position);
  if (!(r > 1e-3f) || r > 2.0f * planet::kVolumeHalfExtent)
    return "astronaut position is outside the planet volume";
  if (h.encoding == DensityEncoding::Raw) {
    // Keep a reference for the next save's XOR encoding if this game already has the seed's planet.
    if (h.seed == sim.seed())
      reference = sim.pristine();
  }
  RestoredState st;
  st.seed = h.seed;
  st.position = h.position;
  st.heading = h.heading;
  st.cameraReference = h.cameraReference;
  st.cameraYaw = h.cameraYaw;
  st.cameraPitch = h.cameraPitch;
  st.cameraDistance = h.cameraDistance;
  st.brushKind = static_cast<BrushKind>(h.brushKind);
  st.stampShape = static_cast<planet::StampShape>(h.stampShape);
  st.brushRadius = h.brushRadius;
  sim.restore(std::move(data), std::move(reference), st);
  return {};
}

} // namespace terranaut::game
