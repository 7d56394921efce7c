// State hashes over the raw bytes (float bits, not printed decimals), with libxxhash's XXH64.
#include "game/state_hash.h"

#include "game/save_file.h"

#include <xxhash.h>

namespace terranaut::game {
namespace {

class Hasher {
public:
  Hasher() : s_(XXH64_createState()) { XXH64_reset(s_, 0); }
  ~Hasher() { XXH64_freeState(s_); }
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;
  template <typename T> void add(const T& v) { XXH64_update(s_, &v, sizeof v); }
  std::uint64_t digest() const { return XXH64_digest(s_); }

private:
  XXH64_state_t* s_;
};

} // namespace

std::uint64_t densityHash(const planet::PlanetDensity& density) {
  return densityChecksum(density.data()); // the saves' checksum: one definition of the density hash
}

std::uint64_t stateHash(const Simulation& sim) {
  Hasher h;
  h.add(densityHash(sim.density()));
  h.add(sim.seed());
  h.add(sim.frame());
  const ControllerState& s = sim.controller().state();
  h.add(s.position);
  h.add(s.up);
  h.add(s.heading);
  h.add(s.velocity);
  h.add(s.radialSpeed);
  h.add(static_cast<std::uint8_t>(s.grounded));
  const OrbitCamera& c = sim.camera();
  h.add(c.position());
  h.add(c.yaw());
  h.add(c.pitch());
  h.add(c.distance());
  h.add(c.actualDistance());
  h.add(sim.brush().radius());
  h.add(static_cast<std::uint8_t>(sim.brush().mode()));
  h.add(static_cast<std::uint8_t>(sim.brush().kind()));
  h.add(static_cast<std::uint8_t>(sim.brush().shape()));
  h.add(static_cast<std::uint8_t>(sim.exposureMode()));
  h.add(sim.bakeGate().bakeCount());
  return h.digest();
}

std::string hashHex(std::uint64_t h) {
  return checksumHex(h);
}

} // namespace terranaut::game
