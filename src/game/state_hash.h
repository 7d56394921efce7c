// Hashes of the simulation state, for --dump-state ("state_hash", "density.hash") and the end line of
// a recording: a replay that reaches the same hash reproduced the session exactly (positions, camera,
// brush, every density sample), so two machines can compare runs with one string.
#pragma once

#include "game/game_state.h"

#include <cstdint>
#include <string>

namespace terranaut::game {

std::uint64_t densityHash(const planet::PlanetDensity& density); // XXH64 of the float samples
std::uint64_t stateHash(const Simulation& sim);                  // density hash + the gameplay state
std::string hashHex(std::uint64_t h);                            // 16 lower-case hex digits

} // namespace terranaut::game
