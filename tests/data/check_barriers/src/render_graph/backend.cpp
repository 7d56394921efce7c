// Fixture: the render graph itself issues barriers; the check skips src/render_graph/.
void memoryBarrier(unsigned bits) {
  glMemoryBarrier(bits);
}
