// ProgramCache: linked program binaries on disk (glGetProgramBinary), so a second start skips the
// GLSL compile and link. One file per program, named by a hash of the driver (vendor, renderer,
// version strings) and every stage's type and final source text, so any shader or driver change
// misses instead of loading a stale binary. Files carry a magic, the binary format, the length and a
// checksum; a corrupt, truncated or rejected file is ignored (deleted, recompiled, rewritten).
// Writes go through a temporary file and a rename, so a crash never leaves a half-written binary.
#pragma once

#include "gl/gl.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace terranaut::gl {

struct ProgramCacheStats {
  int hits = 0;     // programs created from a cached binary
  int misses = 0;   // no file: compiled (and stored when the driver gives a binary)
  int rejected = 0; // file present but corrupt, stale or refused by glProgramBinary: compiled instead
  int stored = 0;   // binaries written
};

class ProgramCache {
public:
  // dir is created on first store; an empty dir disables the cache (every lookup misses, nothing is written).
  explicit ProgramCache(std::filesystem::path dir);

  // $TERRANAUT_CACHE_DIR when set ("off" disables), else $XDG_CACHE_HOME/terranaut, else ~/.cache/terranaut.
  static std::filesystem::path defaultDirectory();

  // Key over the current context's driver strings and the stages (type, source text) in order.
  static std::string key(const std::vector<std::pair<GLenum, std::string>>& stages);

  // Loads the binary for `key` into `program` (a fresh glCreateProgram name) and returns true when
  // it linked; false (and counts a miss or a rejection) otherwise. The program may then be compiled.
  bool load(const std::string& key, GLuint program);
  // Stores the linked program's binary under `key` (no-op when disabled or the driver has none).
  void store(const std::string& key, GLuint program);

  bool enabled() const { return !dir_.empty() && formats_ > 0; }
  const std::filesystem::path& directory() const { return dir_; }
  std::filesystem::path fileFor(const std::string& key) const { return dir_ / (key + ".bin"); }
  const ProgramCacheStats& stats() const { return stats_; }

private:
  std::filesystem::path dir_;
  int formats_ = 0; // GL_NUM_PROGRAM_BINARY_FORMATS of the context the cache was made on
  ProgramCacheStats stats_;
};

// The cache Program consults (none by default: tests and tools compile every time unless they set one).
void setActiveProgramCache(ProgramCache* cache);
ProgramCache* activeProgramCache();

// Makes `cache` the active one for its lifetime.
class ScopedActiveProgramCache {
public:
  explicit ScopedActiveProgramCache(ProgramCache& cache) { setActiveProgramCache(&cache); }
  ~ScopedActiveProgramCache() { setActiveProgramCache(nullptr); }
  ScopedActiveProgramCache(const ScopedActiveProgramCache&) = delete;
  ScopedActiveProgramCache& operator=(const ScopedActiveProgramCache&) = delete;
};

} // namespace terranaut::gl
