// --bench lines for the planet (JSON, one object per line): full march, edit-to-remesh per brush radius
// and mesh memory, per grid size. Run by GameScene::benchReport; GL context required.
#pragma once

#include "gl/shader_loader.h"

#include <cstdint>
#include <string>
#include <vector>

namespace terranaut::planet {

// finishCpu: time with glFinish + a steady clock (llvmpipe) instead of GL_TIME_ELAPSED queries.
std::string planetBenchLines(const gl::ShaderLoader& loader, std::uint64_t seed, bool finishCpu,
                             const std::vector<int>& grids = {64, 128, 256});

} // namespace terranaut::planet
