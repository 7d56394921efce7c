// Program binary cache: a stored binary is loaded and runs; corrupt, truncated, foreign-format and
// stale files are ignored without GL errors and rewritten; keys change with source and stage; the
// ProgramBatch defers status checks and still reports compile errors as file:line.
#include "common/gl_test_context.h"
#include "common/test_paths.h"
#include "gl/buffer.h"
#include "gl/debug_output.h"
#include "gl/program.h"
#include "gl/program_cache.h"

#include <gtest/gtest.h>
#include <xxhash.h>

#include <cstring>
#include <fstream>
#include <iterator>

using namespace terranaut;
namespace tt = terranaut::testing;
namespace fs = std::filesystem;

namespace {
gl::ShaderLoader testLoader() {
  return gl::ShaderLoader(tt::sourceDir() / "tests/data/shaders");
}

fs::path freshDir(const char* name) {
  const fs::path d = tt::outputDir() / "program_cache" / name;
  fs::remove_all(d);
  return d; // ProgramCache creates it on the first store
}

// Runs the triple shader over 8 invocations and returns what it wrote.
std::vector<std::uint32_t> run(const gl::Program& p) {
  gl::Buffer out({.size = 8 * 4, .flags = GL_DYNAMIC_STORAGE_BIT, .label = "t.cacheOut"});
  out.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
  p.use();
  p.dispatchCovering(8);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glUseProgram(0);
  return out.readAll<std::uint32_t>();
}

const std::vector<std::uint32_t> kTriple{0, 3, 6, 9, 12, 15, 18, 21};

std::vector<fs::path> files(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      out.push_back(e.path());
  return out;
}

std::string readAll(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}
void writeAll(const fs::path& p, const std::string& s) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(s.data(), static_cast<std::streamsize>(s.size()));
}
} // namespace

TEST(ProgramCache, StoresThenLoadsAWorkingProgram) {
  REQUIRE_GL();
  gl::ProgramCache cache(freshDir("store_load"));
  if (!cache.enabled())
    GTEST_SKIP() << "driver offers no program binary formats";
  gl::ScopedActiveProgramCache active(cache);
  {
    const gl::Program p = gl::Program::compute(testLoader(), "triple.comp.glsl");
    EXPECT_EQ(run(p), kTriple);
  }
  EXPECT_EQ(cache.stats().misses, 1);
  EXPECT_EQ(cache.stats().stored, 1);
  const auto written = files(cache.directory());
  ASSERT_EQ(written.size(), 1u); // no temporary left beside it
  EXPECT_EQ(written[0].extension(), ".bin");
  {
    const gl::Program p = gl::Program::compute(testLoader(), "triple.comp.glsl");
    EXPECT_EQ(cache.stats().hits, 1);
    EXPECT_EQ(run(p), kTriple); // the work-group size survives the binary path too
  }
  {
    // Another define is another source text: a miss, not the old binary.
    const gl::Program p = gl::Program::compute(testLoader(), "triple.comp.glsl", {"OFFSET 1"});
    EXPECT_EQ(cache.stats().misses, 2);
    EXPECT_EQ(run(p)[1], 4u);
  }
  EXPECT_NO_GL_ERRORS();
}

TEST(ProgramCache, CorruptTruncatedAndForeignFilesAreIgnored) {
  REQUIRE_GL();
  gl::ProgramCache cache(freshDir("corrupt"));
  if (!cache.enabled())
    GTEST_SKIP() << "driver offers no program binary formats";
  gl::ScopedActiveProgramCache active(cache);
  { gl::Program::compute(testLoader(), "triple.comp.glsl"); }
  const auto written = files(cache.directory());
  ASSERT_EQ(written.size(), 1u);
  const fs::path file = written[0];
  const std::string good = readAll(file);
  ASSERT_GT(good.size(), 24u);

  std::string flipped = good;
  flipped[good.size() / 2] =
      static_cast<char>(flipped[good.size() / 2] ^ 0x5a); // payload byte: checksum fails
  std::string foreign = good;
  const std::uint32_t bogusFormat = 0x1234;
  std::memcpy(foreign.data() + 8, &bogusFormat, 4); // header format no driver offers: must not reach GL
  const std::vector<std::string> bad{flipped, good.substr(0, good.size() - 7), good.substr(0, 10), "",
                                     foreign};
  int rejected = 0;
  for (const auto& contents : bad) {
    writeAll(file, contents);
    const gl::Program p = gl::Program::compute(testLoader(), "triple.comp.glsl");
    EXPECT_EQ(cache.stats().rejected, ++rejected);
    EXPECT_EQ(run(p), kTriple);
    EXPECT_EQ(readAll(file).size(), good.size()) << "rewritten after the compile";
  }
  EXPECT_NO_GL_ERRORS();
}

TEST(ProgramCache, BinaryTheDriverRefusesFallsBackToCompiling) {
  REQUIRE_GL();
  gl::ProgramCache cache(freshDir("refused"));
  if (!cache.enabled())
    GTEST_SKIP() << "driver offers no program binary formats";
  gl::ScopedActiveProgramCache active(cache);
  { gl::Program::compute(testLoader(), "triple.comp.glsl"); }
  const fs::path file = files(cache.directory()).at(0);
  // Garbage in the driver's blob behind a header whose checksum matches (a stale or foreign binary
  // looks like this): only glProgramBinary's link status can catch it.
  std::string bytes = readAll(file);
  for (std::size_t i = 24 + 16; i < bytes.size(); i += 7)
    bytes[i] = static_cast<char>(bytes[i] ^ 0xa5);
  const std::uint64_t sum = XXH3_64bits(bytes.data() + 24, bytes.size() - 24);
  std::memcpy(bytes.data() + 16, &sum, sizeof(sum));
  writeAll(file, bytes);
  const gl::Program p = gl::Program::compute(testLoader(), "triple.comp.glsl");
  EXPECT_EQ(cache.stats().hits + cache.stats().rejected, 1);
  EXPECT_EQ(cache.stats().rejected, 1) << "the driver accepted a scrambled binary";
  EXPECT_EQ(run(p), kTriple);
  EXPECT_NO_GL_ERRORS();
}

TEST(ProgramCache, KeyCoversSourceStageAndDriver) {
  REQUIRE_GL();
  const auto a = gl::ProgramCache::key({{GL_COMPUTE_SHADER, "void main(){}"}});
  EXPECT_EQ(a, gl::ProgramCache::key({{GL_COMPUTE_SHADER, "void main(){}"}}));
  EXPECT_NE(a, gl::ProgramCache::key({{GL_COMPUTE_SHADER, "void main(){ }"}}));
  EXPECT_NE(a, gl::ProgramCache::key({{GL_VERTEX_SHADER, "void main(){}"}}));
  EXPECT_NE(gl::ProgramCache::key({{GL_VERTEX_SHADER, "ab"}, {GL_FRAGMENT_SHADER, "c"}}),
            gl::ProgramCache::key({{GL_VERTEX_SHADER, "a"}, {GL_FRAGMENT_SHADER, "bc"}}));
  EXPECT_EQ(a.size(), 32u);
}

TEST(ProgramCache, EmptyDirectoryDisablesIt) {
  REQUIRE_GL();
  gl::ProgramCache cache{fs::path()};
  EXPECT_FALSE(cache.enabled());
  gl::ScopedActiveProgramCache active(cache);
  const gl::Program p = gl::Program::compute(testLoader(), "triple.comp.glsl");
  EXPECT_EQ(run(p), kTriple);
  EXPECT_EQ(cache.stats().stored + cache.stats().misses + cache.stats().hits, 0);
  EXPECT_NO_GL_ERRORS();
}

TEST(ProgramBatch, DefersChecksAndStillReportsFileAndLine) {
  REQUIRE_GL();
  gl::ProgramBatch batch;
  const gl::Program good = gl::Program::compute(testLoader(), "triple.comp.glsl");
  if (batch.parallel()) {
    gl::Program bad = gl::Program::compute(testLoader(), "broken.comp.glsl"); // does not throw yet
    EXPECT_EQ(batch.deferred(), 2);
    try {
      batch.finish();
      FAIL() << "expected ShaderError";
    } catch (const gl::ShaderError& e) {
      EXPECT_NE(std::string(e.what()).find("broken.comp.glsl:6"), std::string::npos) << e.what();
    }
    EXPECT_THROW(bad.id(), gl::ShaderError); // and again on use
  } else {
    EXPECT_THROW(gl::Program::compute(testLoader(), "broken.comp.glsl"), gl::ShaderError);
  }
  glFinish();
  gl::resetDebugCounts(); // Mesa reports the deliberate compile error through KHR_debug too
  EXPECT_EQ(run(good), kTriple);
  EXPECT_NO_GL_ERRORS();
}
