// glMemoryBarrier derivation from producer -> consumer usage pairs (the table lives in barriers.cpp).
#pragma once
#include "render_graph/types.h"

namespace terranaut::render_graph {

// Bits needed between an access `before` (in an earlier pass or frame) and an access `after` of the
// same resource of kind `kind`, assuming no barrier was issued in between. 0 when GL orders the pair
// implicitly.
GLbitfield barrierBits(Usage before, Usage after, ResourceKind kind);
// The same for pairs where at least one usage names the kind (Sampled, SsboWrite...).
GLbitfield barrierBits(Usage before, Usage after);

// Human-readable "GL_COMMAND_BARRIER_BIT | ..." for logs, Graphviz and test messages.
std::string barrierBitsToString(GLbitfield bits);

} // namespace terranaut::render_graph
