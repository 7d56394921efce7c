// libFuzzer harness for the input-script parser: text -> events or one "source:line: problem"
// error, then a replay of the parsed script into an InputState.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "platform/input_script.h"

using namespace terranaut::platform;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  InputScriptResult r = parseInputScript(text, "fuzz.txt");
  if (!r.ok()) {
    // One line, naming the source, no raw control bytes (messages quote tokens escaped).
    const std::string& e = r.error;
    bool bad = e.rfind("fuzz.txt:", 0) != 0 || e.size() > 512;
    for (unsigned char c : e)
      bad |= c < 0x20 || c == 0x7f;
    if (bad) {
      std::fprintf(stderr, "bad error message (%zu bytes)\n", e.size());
      std::abort();
    }
    return 0;
  }
  ScriptPlayer player(std::move(r.script));
  InputState state;
  player.apply(player.script().lastFrame(), state);
  if (!player.finished())
    std::abort();
  state.endFrame();
  return 0;
}
