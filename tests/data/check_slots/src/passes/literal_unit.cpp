// Fixture for tools/check-slots.sh (ctest check_slots_finds_literals): a literal texture unit.
void bindInput(unsigned texture) {
  glBindTextureUnit(0, texture);
}
