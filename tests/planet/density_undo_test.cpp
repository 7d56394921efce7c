// DensityUndo: byte-exact undo/redo over 500 seeded strokes of every brush kind, redo cleared by a new
// stroke, the memory budget dropping the oldest strokes, and the dirty box after an undo.
#include "planet/brushes.h"
#include "planet/density_undo.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

using namespace terranaut::planet;

namespace {

bool sameBytes(const PlanetDensity& a, const std::vector<float>& b) {
  return a.data().size() == b.size() && std::memcmp(a.data().data(), b.data(), b.size() * 4) == 0;
}

// One seeded stroke of 1..3 frames: a random kind at a random spot near the surface.
void randomStroke(PlanetDensity& d, DensityUndo& u, std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), r01(0.0f, 1.0f);
  glm::vec3 dir(unit(rng), unit(rng), unit(rng));
  if (glm::length(dir) < 0.1f)
    dir = {0, 0, 1};
  dir = glm::normalize(dir);
  const float radius = 1.0f + 4.0f * r01(rng);
  const int kind = static_cast<int>(rng() % 5);
  const int frames = 1 + static_cast<int>(rng() % 3);
  u.beginStroke(d);
  for (int f = 0; f < frames; ++f) {
    const glm::vec3 c = dir * (kPlanetRadius + 2.0f * unit(rng));
    u.capture(d, interiorBox(d, c, radius * 1.8f + d.cellSize()));
    switch (kind) {
    case 0:
      d.edit(c, radius, 3.0f * unit(rng));
      break;
    case 1:
      smoothSphere(d, c, radius, r01(rng));
      break;
    case 2:
      flattenSphere(d, c, radius, dir * kPlanetRadius, dir, r01(rng));
      break;
    case 3:
      stamp(d, StampShape::Cube, c, dir, glm::vec3(dir.y, -dir.x, 0.3f), radius * 0.6f, true);
      break;
    default:
      stamp(d, StampShape::Cylinder, c, dir, glm::vec3(-dir.z, 0.2f, dir.x), radius * 0.6f, false);
      break;
    }
  }
  u.endStroke();
}

} // namespace

TEST(DensityUndo, FiveHundredStrokesUndoAndRedoByteExact) {
  PlanetDensity d(64);
  d.generate(9);
  const std::vector<float> original = d.data();
  DensityUndo u;
  std::mt19937 rng(1234);
  for (int i = 0; i < 500; ++i)
    randomStroke(d, u, rng);
  ASSERT_EQ(u.undoDepth(), 500u);
  ASSERT_FALSE(sameBytes(d, original));
  const std::vector<float> edited = d.data();
  for (int i = 0; i < 500; ++i)
    ASSERT_TRUE(u.undo(d)) << i;
  EXPECT_FALSE(u.undo(d));
  EXPECT_TRUE(sameBytes(d, original));
  EXPECT_EQ(u.redoDepth(), 500u);
  for (int i = 0; i < 500; ++i)
    ASSERT_TRUE(u.redo(d)) << i;
  EXPECT_FALSE(u.redo(d));
  EXPECT_TRUE(sameBytes(d, edited));
  EXPECT_LT(u.bytes(), u.budget());
}

TEST(DensityUndo, UndoRestoresEachIntermediateStateAndMarksItDirty) {
  PlanetDensity d(48);
  d.generate(2);
  DensityUndo u;
  std::mt19937 rng(77);
  std::vector<std::vector<float>> states{d.data()};
  for (int i = 0; i < 20; ++i) {
    randomStroke(d, u, rng);
    states.push_back(d.data());
  }
  for (int i = 19; i >= 0; --i) {
    d.clearDirty();
    ASSERT_TRUE(u.undo(d));
    ASSERT_TRUE(sameBytes(d, states[static_cast<std::size_t>(i)])) << i;
    EXPECT_TRUE(d.isDirty());
    // Every sample that changed lies inside the dirty box the GPU mirror will upload.
    const auto& after = states[static_cast<std::size_t>(i) + 1];
    for (int z = 0; z < 48; ++z)
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
          const std::size_t k = static_cast<std::size_t>(x + 48 * (y + 48 * z));
          if (after[k] == d.data()[k])
            continue;
          const glm::ivec3 p(x, y, z);
          ASSERT_TRUE(glm::all(glm::greaterThanEqual(p, d.dirty().min)) &&
                      glm::all(glm::lessThan(p, d.dirty().max)));
        }
  }
}

TEST(DensityUndo, ANewStrokeClearsRedoAndEmptyStrokesPushNothing) {
  PlanetDensity d(32);
  d.generate(1);
  DensityUndo u;
  std::mt19937 rng(5);
  randomStroke(d, u, rng);
  randomStroke(d, u, rng);
  ASSERT_TRUE(u.undo(d));
  EXPECT_EQ(u.redoDepth(), 1u);
  randomStroke(d, u, rng);
  EXPECT_EQ(u.redoDepth(), 0u);
  EXPECT_EQ(u.undoDepth(), 2u);
  u.beginStroke(d);
  EXPECT_FALSE(u.endStroke()); // a click that hit nothing
  EXPECT_EQ(u.undoDepth(), 2u);
  u.clear();
  EXPECT_EQ(u.undoDepth(), 0u);
  EXPECT_EQ(u.bytes(), 0u);
}

TEST(DensityUndo, BudgetDropsTheOldestStrokes) {
  PlanetDensity d(64);
  d.generate(3);
  DensityUndo probe;
  std::mt19937 rng(8);
  std::vector<std::vector<float>> states{d.data()};
  // Size the budget to a few strokes' worth.
  randomStroke(d, probe, rng);
  const std::size_t one = probe.bytes();
  d.mutableData() = states[0];
  rng.seed(8);
  DensityUndo u(one * 4);
  for (int i = 0; i < 30; ++i) {
    randomStroke(d, u, rng);
    states.push_back(d.data());
    ASSERT_LE(u.bytes(), u.budget());
  }
  EXPECT_LT(u.undoDepth(), 30u);
  EXPECT_GT(u.undoDepth(), 0u);
  EXPECT_EQ(u.droppedStrokes() + u.undoDepth(), 30u);
  const std::size_t depth = u.undoDepth();
  for (std::size_t i = 0; i < depth; ++i)
    ASSERT_TRUE(u.undo(d));
  EXPECT_FALSE(u.undo(d));
  // Undo stops at the oldest stroke still held: the state after the dropped ones.
  EXPECT_TRUE(sameBytes(d, states[30 - depth]));
}
