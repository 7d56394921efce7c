// Per-mip usages over a bloom-shaped pyramid (NullBackend): a downsample chain writes one level per
// pass from the level before, an upsample chain accumulates back up, and the graph derives exactly a
// texture-fetch barrier between levels; no image-access bit, because no stored level was touched
// before (whole-texture tracking would add one). Each barrier comes from its pass's declared per-mip
// read: drop that read and the pass gets none.
#include "graph_fixture.h"
#include "render_graph/barriers.h"

#include <optional>
#include <string>

using namespace terranaut::render_graph;
using namespace terranaut::render_graph::graph_testing;

namespace {

constexpr int kLevels = 4;
const TextureDesc kHdr{GL_TEXTURE_2D, GL_RGBA16F, 64, 64, 1, 1};
const TextureDesc kDown{GL_TEXTURE_2D, GL_RGBA16F, 32, 32, 1, kLevels};
const TextureDesc kUp{GL_TEXTURE_2D, GL_RGBA16F, 32, 32, 1, kLevels - 1};

// Passes "down0".."down3", "up2".."up0", "mix". `dropLowRead`: the pass whose read of the level it
// filters from (the one stored just before) is left undeclared.
void addChain(RenderGraph& g, const std::string& dropLowRead = "") {
  const TextureHandle hdr = g.importTexture("hdr", kHdr, 1);
  TextureHandle down = g.createTexture("down", kDown);
  for (int level = 0; level < kLevels; ++level) {
    const std::string name = "down" + std::to_string(level);
    g.addPass<Empty>(
        name,
        [&](PassBuilder& b, Empty&) {
          if (name != dropLowRead) {
            if (level == 0)
              b.read(hdr, Usage::Sampled);
            else
              b.read(down, Usage::Sampled, Subresource::mip(level - 1));
          }
          down = b.write(down, Usage::StorageWrite, Subresource::mip(level));
        },
        noop);
  }
  TextureHandle up = g.createTexture("up", kUp);
  for (int level = kLevels - 2; level >= 0; --level) {
    const std::string name = "up" + std::to_string(level);
    g.addPass<Empty>(
        name,
        [&](PassBuilder& b, Empty&) {
          if (name != dropLowRead)
            b.read(level == kLevels - 2 ? down : up, Usage::Sampled, Subresource::mip(level + 1));
          b.read(down, Usage::Sampled, Subresource::mip(level));
          up = b.write(up, Usage::StorageWrite, Subresource::mip(level));
        },
        noop);
  }
  g.addPass<Empty>(
      "mix",
      [&](PassBuilder& b, Empty&) {
        if (dropLowRead != "mix")
          b.read(up, Usage::Sampled, Subresource::mip(0));
        b.read(hdr, Usage::Sampled);
        (void)b.write(b.create("out", kHdr), Usage::StorageWrite);
        b.sideEffect();
      },
      noop);
}

const char* const kPasses[] = {"down0", "down1", "down2", "down3", "up2", "up1", "up0", "mix"};

struct MipChainTest : GraphFixture {};

} // namespace

TEST_F(MipChainTest, EachLevelWaitsForTheLevelItFiltersFromOnly) {
  RenderGraph g(runtime);
  addChain(g);
  g.execute();
  std::vector<std::string> order(std::begin(kPasses), std::end(kPasses));
  EXPECT_EQ(g.executionOrder(), order);
  EXPECT_EQ(g.barriersBefore("down0"), 0u); // the imported HDR has no store outstanding
  // Exactly the fetch bit: a level is stored for the first time (no image-access bit), and the down
  // level an up pass adds was covered by the fetch barrier of a later down pass.
  for (const char* pass : {"down1", "down2", "down3", "up2", "up1", "up0", "mix"}) {
    EXPECT_EQ(g.barriersBefore(pass), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT))
        << pass << ": " << barrierBitsToString(g.barriersBefore(pass));
    EXPECT_EQ(barrierEventBefore(pass), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT)) << pass;
  }
}

TEST_F(MipChainTest, EachBarrierComesFromThePassesDeclaredMipRead) {
  for (const char* pass : {"down1", "down2", "down3", "up2", "up1", "up0"}) {
    RenderGraph g(runtime);
    addChain(g, pass);
    g.compile();
    EXPECT_EQ(g.barriersBefore(pass), 0u)
        << "without its low-level read, " << pass << " got " << barrierBitsToString(g.barriersBefore(pass));
    // The next pass is unaffected: it reads what the dropped pass stored.
    for (const char* other : kPasses) {
      if (std::string(other) == pass || std::string(other) == "down0")
        continue;
      EXPECT_EQ(g.barriersBefore(other), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT)) << pass << " / " << other;
    }
  }
}

TEST_F(MipChainTest, RewritingALevelAfterItWasSampledIsWriteAfterReadOfThatLevelOnly) {
  // Level 1 is stored, sampled and stored again: the second store waits for the sampling (image
  // access), while a store to level 2 in between, untouched so far, needs nothing.
  RenderGraph g(runtime);
  TextureHandle chain = g.importTexture("chain", kDown, 9);
  g.addPass<Empty>(
      "store1",
      [&](PassBuilder& b, Empty&) { chain = b.write(chain, Usage::StorageWrite, Subresource::mip(1)); },
      noop);
  g.addPass<Empty>(
      "sample1",
      [&](PassBuilder& b, Empty&) {
        b.read(chain, Usage::Sampled, Subresource::mip(1));
        b.sideEffect();
      },
      noop);
  g.addPass<Empty>(
      "store2",
      [&](PassBuilder& b, Empty&) { chain = b.write(chain, Usage::StorageWrite, Subresource::mip(2)); },
      noop);
  g.addPass<Empty>(
      "restore1",
      [&](PassBuilder& b, Empty&) { chain = b.write(chain, Usage::StorageWrite, Subresource::mip(1)); },
      noop);
  g.compile();
  EXPECT_EQ(g.barriersBefore("sample1"), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT));
  EXPECT_EQ(g.barriersBefore("store2"), 0u); // level 2: untouched
  EXPECT_EQ(g.barriersBefore("restore1"), GLbitfield(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT));
}

TEST_F(MipChainTest, WithoutTheMixsReadTheChainFeedsNothingAndIsCulled) {
  RenderGraph g(runtime);
  addChain(g, "mix");
  g.compile();
  EXPECT_EQ(g.executionOrder(), std::vector<std::string>{"mix"});
  EXPECT_EQ(g.barriersBefore("mix"), 0u);
}
