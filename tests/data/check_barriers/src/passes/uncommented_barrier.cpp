// Fixture for tools/check-barriers.sh (ctest check_barriers_finds_uncommented): must fail on line 8.
// glMemoryBarrier(GL_ALL_BARRIER_BITS) in a comment is not a call.
void readBack() {
  // barrier-outside-graph: host read-back in a test helper
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
}
void pass() {
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}
