// libFuzzer harness for the save-file parser (game/save_file.h): bytes -> a save or one error line.
// An accepted file must survive a round trip: serialised again from what was parsed, it parses to the
// same header and words (so the parser and the writer agree on every field they accept).
#include "game/save_file.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

using namespace terranaut::game;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> file(reinterpret_cast<const std::byte*>(data), size);
  const SaveParseResult r = parseSave(file);
  if (!r.ok()) {
    bool bad = r.error.size() > 256;
    for (unsigned char c : r.error)
      bad |= c < 0x20 || c == 0x7f;
    if (bad) {
      std::fprintf(stderr, "bad error message (%zu bytes)\n", r.error.size());
      std::abort();
    }
    return 0;
  }
  const SaveHeader& h = r.data.header;
  if (r.data.words.size() != static_cast<std::size_t>(h.grid) * h.grid * h.grid)
    std::abort();
  const SaveParseResult again = parseSave(serialiseSave(h, r.data.words, 1));
  if (!again.ok() || again.data.words != r.data.words || again.data.header.seed != h.seed ||
      again.data.header.grid != h.grid || again.data.header.encoding != h.encoding)
    std::abort();
  return 0;
}
