// Between a Simulation and the save-file format (game/save_file.h): builds a file image from the live
// game, and restores a parsed save into it. The restore checks everything first and touches the game only
// when the whole save is usable, so a refused file leaves the planet exactly as it was.
#pragma once

#include "game/game_state.h"
#include "game/save_file.h"

#include <cstddef>
#include <string>
#include <vector>

namespace terranaut::game {

// The density as the XOR with the seed's generated planet when the game has that field and the result
// compresses smaller, else raw.
std::vector<std::byte> buildSave(const Simulation& sim, int level = 3);
// Empty string on success, else the reason ("save is grid 128, this game runs grid 64 (start with --grid
// 128)").
std::string restoreSave(Simulation& sim, const SaveData& save);

} // namespace terranaut::game
