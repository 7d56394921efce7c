// The GLFW key-name table, one row per GLFW_KEY_* constant, with lookups in both directions.
#include "platform/key_names.h"

#include <GLFW/glfw3.h>

#include <array>
#include <cctype>
#include <string>

namespace terranaut::platform {
namespace {

struct KeyEntry {
  std::string_view name;
  int code;
};

// Spelled through the macro so every name is exactly the GLFW constant's suffix.
#define TERRANAUT_KEY(n)                                                                                     \
  KeyEntry {                                                                                                 \
#n, GLFW_KEY_##n                                                                                         \
  }
constexpr std::array kKeys = {
    TERRANAUT_KEY(SPACE),
    TERRANAUT_KEY(APOSTROPHE),
    TERRANAUT_KEY(COMMA),
    TERRANAUT_KEY(MINUS),
    TERRANAUT_KEY(PERIOD),
    TERRANAUT_KEY(SLASH),
    TERRANAUT_KEY(0),
    TERRANAUT_KEY(1),
    TERRANAUT_KEY(2),
    TERRANAUT_KEY(3),
    TERRANAUT_KEY(4),
    TERRANAUT_KEY(5),
    TERRANAUT_KEY(6),
    TERRANAUT_KEY(7),
    TERRANAUT_KEY(8),
    TERRANAUT_KEY(9),
    TERRANAUT_KEY(SEMICOLON),
    TERRANAUT_KEY(EQUAL),
    TERRANAUT_KEY(A),
    TERRANAUT_KEY(B),
    TERRANAUT_KEY(C),
    TERRANAUT_KEY(D),
    TERRANAUT_KEY(E),
    TERRANAUT_KEY(F),
    TERRANAUT_KEY(G),
    TERRANAUT_KEY(H),
    TERRANAUT_KEY(I),
    TERRANAUT_KEY(J),
    TERRANAUT_KEY(K),
    TERRANAUT_KEY(L),
    TERRANAUT_KEY(M),
    TERRANAUT_KEY(N),
    TERRANAUT_KEY(O),
    TERRANAUT_KEY(P),
    TERRANAUT_KEY(Q),
    TERRANAUT_KEY(R),
    TERRANAUT_KEY(S),
    TERRANAUT_KEY(T),
    TERRANAUT_KEY(U),
    TERRANAUT_KEY(V),
    TERRANAUT_KEY(W),
    TERRANAUT_KEY(X),
    TERRANAUT_KEY(Y),
    TERRANAUT_KEY(Z),
    TERRANAUT_KEY(LEFT_BRACKET),
    TERRANAUT_KEY(BACKSLASH),
    TERRANAUT_KEY(RIGHT_BRACKET),
    TERRANAUT_KEY(GRAVE_ACCENT),
    TERRANAUT_KEY(WORLD_1),
    TERRANAUT_KEY(WORLD_2),
    TERRANAUT_KEY(ESCAPE),
    TERRANAUT_KEY(ENTER),
    TERRANAUT_KEY(TAB),
    TERRANAUT_KEY(BACKSPACE),
    TERRANAUT_KEY(INSERT),
    TERRANAUT_KEY(DELETE),
    TERRANAUT_KEY(RIGHT),
    TERRANAUT_KEY(LEFT),
    TERRANAUT_KEY(DOWN),
    TERRANAUT_KEY(UP),
    TERRANAUT_KEY(PAGE_UP),
    TERRANAUT_KEY(PAGE_DOWN),
    TERRANAUT_KEY(HOME),
    TERRANAUT_KEY(END),
    TERRANAUT_KEY(CAPS_LOCK),
    TERRANAUT_KEY(SCROLL_LOCK),
    TERRANAUT_KEY(NUM_LOCK),
    TERRANAUT_KEY(PRINT_SCREEN),
    TERRANAUT_KEY(PAUSE),
    TERRANAUT_KEY(F1),
    TERRANAUT_KEY(F2),
    TERRANAUT_KEY(F3),
    TERRANAUT_KEY(F4),
    TERRANAUT_KEY(F5),
    TERRANAUT_KEY(F6),
    TERRANAUT_KEY(F7),
    TERRANAUT_KEY(F8),
    TERRANAUT_KEY(F9),
    TERRANAUT_KEY(F10),
    TERRANAUT_KEY(F11),
    TERRANAUT_KEY(F12),
    TERRANAUT_KEY(F13),
    TERRANAUT_KEY(F14),
    TERRANAUT_KEY(F15),
    TERRANAUT_KEY(F16),
    TERRANAUT_KEY(F17),
    TERRANAUT_KEY(F18),
    TERRANAUT_KEY(F19),
    TERRANAUT_KEY(F20),
    TERRANAUT_KEY(F21),
    TERRANAUT_KEY(F22),
    TERRANAUT_KEY(F23),
    TERRANAUT_KEY(F24),
    TERRANAUT_KEY(F25),
    TERRANAUT_KEY(KP_0),
    TERRANAUT_KEY(KP_1),
    TERRANAUT_KEY(KP_2),
    TERRANAUT_KEY(KP_3),
    TERRANAUT_KEY(KP_4),
    TERRANAUT_KEY(KP_5),
    TERRANAUT_KEY(KP_6),
    TERRANAUT_KEY(KP_7),
    TERRANAUT_KEY(KP_8),
    TERRANAUT_KEY(KP_9),
    TERRANAUT_KEY(KP_DECIMAL),
    TERRANAUT_KEY(KP_DIVIDE),
    TERRANAUT_KEY(KP_MULTIPLY),
    TERRANAUT_KEY(KP_SUBTRACT),
    TERRANAUT_KEY(KP_ADD),
    TERRANAUT_KEY(KP_ENTER),
    TERRANAUT_KEY(KP_EQUAL),
    TERRANAUT_KEY(LEFT_SHIFT),
    TERRANAUT_KEY(LEFT_CONTROL),
    TERRANAUT_KEY(LEFT_ALT),
    TERRANAUT_KEY(LEFT_SUPER),
    TERRANAUT_KEY(RIGHT_SHIFT),
    TERRANAUT_KEY(RIGHT_CONTROL),
    TERRANAUT_KEY(RIGHT_ALT),
    TERRANAUT_KEY(RIGHT_SUPER),
    TERRANAUT_KEY(MENU),
};
#undef TERRANAUT_KEY

} // namespace

std::optional<int> keyFromName(std::string_view name) {
  if (name.empty() || name.size() > 32)
    return std::nullopt;
  std::string upper(name);
  for (char& c : upper)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const KeyEntry& k : kKeys)
    if (k.name == upper)
      return k.code;
  return std::nullopt;
}

std::string_view keyName(int key) {
  for (const KeyEntry& k : kKeys)
    if (k.code == key)
      return k.name;
  return {};
}

} // namespace terranaut::platform
