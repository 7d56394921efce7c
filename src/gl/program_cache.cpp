// ProgramCache implementation: key hashing (XXH3-128), the file format, validation and atomic writes.
#include "gl/program_cache.h"

#include <xxhash.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace terranaut::gl {
namespace {

// File layout: Header then `length` bytes of the driver's binary. Bump kMagic when it changes.
constexpr char kMagic[8] = {'T', 'N', 'P', 'B', 'I', 'N', '0', '1'};
struct Header {
  char magic[8];
  std::uint32_t format;
  std::uint32_t length;
  std::uint64_t checksum; // XXH3-64 of the payload
};
static_assert(sizeof(Header) == 24);

ProgramCache* g_active = nullptr;

std::string glString(GLenum e) {
  const auto* s = reinterpret_cast<const char*>(glGetString(e));
  return s ? s : "";
}

bool formatSupported(GLenum format) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &n);
  std::vector<GLint> formats(static_cast<std::size_t>(std::max(n, 0)));
  if (n > 0)
    glGetIntegerv(GL_PROGRAM_BINARY_FORMATS, formats.data());
  return std::find(formats.begin(), formats.end(), static_cast<GLint>(format)) != formats.end();
}

} // namespace

ProgramCache::ProgramCache(std::filesystem::path dir) : dir_(std::move(dir)) {
  glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats_);
}

std::filesystem::path ProgramCache::defaultDirectory() {
  if (const char* d = std::getenv("TERRANAUT_CACHE_DIR")) {
    if (std::strcmp(d, "off") == 0)
      return {};
    return d;
  }
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::filesystem::path(x) / "terranaut";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".cache" / "terranaut";
  return {};
}

std::string ProgramCache::key(const std::vector<std::pair<GLenum, std::string>>& stages) {
  XXH3_state_t* st = XXH3_createState();
  XXH3_128bits_reset(st);
  auto add = [st](const std::string& s) {
    const std::uint64_t n = s.size();
    XXH3_128bits_update(st, &n, sizeof(n)); // length-prefixed: no two inputs concatenate alike
    XXH3_128bits_update(st, s.data(), s.size());
  };
  add(std::string(kMagic, sizeof(kMagic)));
  for (GLenum e : {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_SHADING_LANGUAGE_VERSION})
    add(glString(e));
  for (const auto& [type, text] : stages) {
    const std::uint32_t t = type;
    XXH3_128bits_update(st, &t, sizeof(t));
    add(text);
  }
  const XXH128_hash_t h = XXH3_128bits_digest(st);
  XXH3_freeState(st);
  char hex[33];
  std::snprintf(hex, sizeof(hex), "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                static_cast<unsigned long long>(h.low64));
  return hex;
}

bool ProgramCache::load(const std::string& key, GLuint program) {
  if (!enabled())
    return false;
  const auto path = fileFor(key);
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    ++stats_.misses;
    return false;
  }
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  f.close();
  auto reject = [&] {
    ++stats_.rejected;
    std::error_code ec;
    std::filesystem::remove(path, ec); // rewritten after the compile
    return false;
  };
  Header h{};
  if (bytes.size() < sizeof(Header))
    return reject();
  std::memcpy(&h, bytes.data(), sizeof(h));
  const char* payload = bytes.data() + sizeof(Header);
  if (std::memcmp(h.magic, kMagic, sizeof(kMagic)) != 0 || h.length == 0 ||
      bytes.size() != sizeof(Header) + h.length || XXH3_64bits(payload, h.length) != h.checksum)
    return reject();
  // An unknown format is a GL_INVALID_ENUM error in glProgramBinary: check before calling it.
  if (!formatSupported(h.format))
    return reject();
  glProgramBinary(program, h.format, payload, static_cast<GLsizei>(h.length));
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok)
    return reject(); // the driver refused it (e.g. a rebuilt driver with the same version string)
  ++stats_.hits;
  return true;
}

void ProgramCache::store(const std::string& key, GLuint program) {
  if (!enabled())
    return;
  GLint len = 0;
  glGetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &len);
  if (len <= 0)
    return;
  std::string bytes(sizeof(Header) + static_cast<std::size_t>(len), '\0');
  GLenum format = 0;
  GLsizei got = 0;
  glGetProgramBinary(program, len, &got, &format, bytes.data() + sizeof(Header));
  if (got <= 0)
    return;
  bytes.resize(sizeof(Header) + static_cast<std::size_t>(got));
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof(kMagic));
  h.format = format;
  h.length = static_cast<std::uint32_t>(got);
  h.checksum = XXH3_64bits(bytes.data() + sizeof(Header), h.length);
  std::memcpy(bytes.data(), &h, sizeof(h));

  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  const auto path = fileFor(key);
  auto tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out || !out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())) || !out.flush()) {
      std::filesystem::remove(tmp, ec);
      return; // a read-only or full cache directory only costs the next start its compile
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return;
  }
  ++stats_.stored;
}

void setActiveProgramCache(ProgramCache* cache) {
  g_active = cache;
}
ProgramCache* activeProgramCache() {
  return g_active;
}

} // namespace terranaut::gl
