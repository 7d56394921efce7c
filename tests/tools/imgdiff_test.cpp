// Image tools: PNG round trip and failure cleanliness, diff metrics against closed-form values,
// the imgdiff binary's output and exit codes, and the golden helper's artefacts.
#include "app/image_diff.h"
#include "app/image_io.h"

#include "common/golden.h"
#include "common/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace app = terranaut::app;
namespace tt = terranaut::testing;
using app::Image;
namespace fs = std::filesystem;

namespace {

// Deterministic pattern with every channel in 20..219, so +-10 never saturates.
Image pattern(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(20 + (x * 7 + y * 3) % 200);
      p[1] = static_cast<std::uint8_t>(20 + (x * 13 + y * 5) % 200);
      p[2] = static_cast<std::uint8_t>(20 + (x * y) % 200);
      p[3] = 255;
    }
  return img;
}

// kBig pixels get R += 10 (over the default threshold), kSmall pixels get G += 3 (under it).
constexpr int kW = 64, kH = 32, kBig = 7, kSmall = 3;
Image perturbed(const Image& base) {
  Image img = base;
  for (int i = 0; i < kBig; ++i)
    img.pixel(i * 5, i * 2)[0] += 10;
  for (int i = 0; i < kSmall; ++i)
    img.pixel(60 - i, 31)[1] += 3;
  return img;
}

fs::path scratch(const std::string& name) {
  fs::path dir = tt::outputDir() / "tools_test";
  fs::create_directories(dir);
  return dir / name;
}

std::string imgdiffBinary() {
  return (fs::path(tt::terranautBinary()).parent_path() / "imgdiff").string();
}

int runImgdiff(const std::string& args, std::string* out = nullptr) {
  return tt::runCommand(imgdiffBinary() + " " + args, out);
}

} // namespace

TEST(ImageIo, PngRoundTripIsExactAndDeterministic) {
  Image img = pattern(kW, kH);
  img.pixel(3, 4)[3] = 17; // a translucent pixel survives too
  const fs::path a = scratch("roundtrip_a.png"), b = scratch("roundtrip_b.png");
  std::string err;
  ASSERT_TRUE(app::writePng(a, img, &err)) << err;
  ASSERT_TRUE(app::writePng(b, img, &err)) << err;
  auto back = app::readPng(a, &err);
  ASSERT_TRUE(back) << err;
  EXPECT_EQ(back->width, kW);
  EXPECT_EQ(back->height, kH);
  EXPECT_EQ(back->rgba, img.rgba);
  // Top row first: the first bytes are pixel (0,0).
  EXPECT_EQ(back->rgba[0], img.pixel(0, 0)[0]);
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(sa.substr(1, 3), "PNG");
  for (const auto& e : fs::directory_iterator(a.parent_path()))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(ImageIo, FailedWritesLeaveNoFile) {
  std::string err;
  const fs::path noDir = scratch("no_such_dir") / "x.png";
  EXPECT_FALSE(app::writePng(noDir, pattern(4, 4), &err));
  EXPECT_NE(err.find("x.png"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(noDir));

  // Target is an existing directory: the rename fails, and the temporary must be gone.
  const fs::path dirTarget = scratch("a_directory.png");
  fs::create_directories(dirTarget);
  EXPECT_FALSE(app::writePng(dirTarget, pattern(4, 4), &err));
  for (const auto& e : fs::directory_iterator(dirTarget.parent_path()))
    EXPECT_EQ(e.path().filename().string().find("a_directory.png.tmp"), std::string::npos) << e.path();

  const fs::path badSize = scratch("bad_size.png");
  std::vector<std::uint8_t> tooFew(10);
  EXPECT_FALSE(app::writePng(badSize, 4, 4, tooFew, &err));
  EXPECT_FALSE(app::writePng(badSize, 0, 4, tooFew, &err));
  EXPECT_FALSE(fs::exists(badSize));
}

TEST(ImageIo, ReadErrorsNameTheFile) {
  std::string err;
  EXPECT_FALSE(app::readPng(scratch("missing.png"), &err));
  EXPECT_NE(err.find("missing.png"), std::string::npos);
  const fs::path junk = scratch("junk.png");
  std::ofstream(junk) << "not a png";
  EXPECT_FALSE(app::readPng(junk, &err));
  EXPECT_NE(err.find("junk.png: cannot decode"), std::string::npos) << err;
}

TEST(ImageDiff, IdenticalImages) {
  Image a = pattern(kW, kH);
  auto m = app::compareImages(a, a);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->maxAbs, 0);
  EXPECT_EQ(m->meanAbs, 0.0);
  EXPECT_TRUE(std::isinf(m->psnr) && m->psnr > 0);
  EXPECT_EQ(m->pixelsOver, 0u);
  EXPECT_EQ(m->fractionOver, 0.0);
  EXPECT_NE(app::metricsJson(*m).find("\"psnr\":null"), std::string::npos);
}

TEST(ImageDiff, KnownPerturbationGivesClosedFormMetrics) {
  Image a = pattern(kW, kH), b = perturbed(a);
  auto m = app::compareImages(a, b);
  ASSERT_TRUE(m);
  const double samples = double(kW) * kH * 4;
  EXPECT_EQ(m->maxAbs, 10);
  EXPECT_EQ(m->maxAbsPerChannel[0], 10);
  EXPECT_EQ(m->maxAbsPerChannel[1], 3);
  EXPECT_EQ(m->maxAbsPerChannel[2], 0);
  EXPECT_DOUBLE_EQ(m->meanAbs, (kBig * 10 + kSmall * 3) / samples);
  const double mse = (kBig * 100 + kSmall * 9) / samples;
  EXPECT_DOUBLE_EQ(m->mse, mse);
  EXPECT_NEAR(m->psnr, 10.0 * std::log10(255.0 * 255.0 / mse), 1e-9);
  EXPECT_EQ(m->pixelsOver, size_t(kBig));
  EXPECT_DOUBLE_EQ(m->fractionOver, double(kBig) / (kW * kH));

  // Threshold 2 also counts the small ones; RGB-only divides by 3 channels.
  app::DiffOptions opts;
  opts.threshold = 2;
  opts.ignoreAlpha = true;
  auto m2 = app::compareImages(a, b, opts);
  ASSERT_TRUE(m2);
  EXPECT_EQ(m2->pixelsOver, size_t(kBig + kSmall));
  EXPECT_DOUBLE_EQ(m2->meanAbs, (kBig * 10 + kSmall * 3) / (double(kW) * kH * 3));

  // Alpha differences count unless ignored.
  Image c = a;
  c.pixel(0, 0)[3] = 0;
  EXPECT_EQ(app::compareImages(a, c)->maxAbs, 255);
  EXPECT_EQ(app::compareImages(a, c, opts)->maxAbs, 0);
}

TEST(ImageDiff, SizeMismatchAndDiffImage) {
  std::string err;
  EXPECT_FALSE(app::compareImages(pattern(4, 4), pattern(4, 5), {}, &err));
  EXPECT_EQ(err, "size mismatch: 4x4 vs 4x5");
  Image a = pattern(kW, kH), b = perturbed(a);
  Image d = app::makeDiffImage(a, b, 10, 5);
  ASSERT_EQ(d.width, kW);
  EXPECT_EQ(d.pixel(5, 2)[0], 100);  // |10| * 10
  EXPECT_EQ(d.pixel(5, 2)[1], 64);   // lifted: the pixel is over the threshold
  EXPECT_EQ(d.pixel(60, 31)[1], 30); // 3 * 10, under the threshold: not lifted
  EXPECT_EQ(d.pixel(60, 31)[0], 0);
  EXPECT_EQ(d.pixel(1, 1)[0], 0);
  EXPECT_EQ(d.pixel(1, 1)[3], 255);
}

TEST(Imgdiff, OutputAndExitCodes) {
  const fs::path a = scratch("cli_a.png"), b = scratch("cli_b.png"), small = scratch("cli_small.png"),
                 diff = scratch("cli_diff.png");
  Image base = pattern(kW, kH);
  ASSERT_TRUE(app::writePng(a, base));
  ASSERT_TRUE(app::writePng(b, perturbed(base)));
  ASSERT_TRUE(app::writePng(small, pattern(8, 8)));
  fs::remove(diff);
  const std::string A = a.string(), B = b.string();

  std::string out;
  EXPECT_EQ(runImgdiff(A + " " + A, &out), 0) << out;
  EXPECT_NE(out.find("max_abs: 0\n"), std::string::npos) << out;
  EXPECT_NE(out.find("psnr: inf\n"), std::string::npos) << out;

  EXPECT_EQ(runImgdiff(A + " " + B + " --diff " + diff.string(), &out), 0) << out;
  EXPECT_NE(out.find("max_abs: 10\n"), std::string::npos) << out;
  EXPECT_NE(out.find("\"pixels_over\":7"), std::string::npos) << out;
  auto d = app::readPng(diff);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->rgba, app::makeDiffImage(base, perturbed(base), 10, 5).rgba);

  EXPECT_EQ(runImgdiff(A + " " + B + " --max-abs 10"), 0);
  EXPECT_EQ(runImgdiff(A + " " + B + " --max-abs 9", &out), 1) << out;
  EXPECT_NE(out.find("FAIL max_abs 10 > 9"), std::string::npos) << out;
  EXPECT_EQ(runImgdiff(A + " " + B + " --max-abs=9"), 1);
  EXPECT_EQ(runImgdiff(A + " " + B + " --min-psnr 40"), 0);
  EXPECT_EQ(runImgdiff(A + " " + B + " --min-psnr 80"), 1);
  EXPECT_EQ(runImgdiff(A + " " + B + " --max-fraction 0.01"), 0);
  EXPECT_EQ(runImgdiff(A + " " + B + " --max-fraction 0.001"), 1);
  EXPECT_EQ(runImgdiff(A + " " + B + " --threshold 10 --max-fraction 0"), 0);
  EXPECT_EQ(runImgdiff(A + " " + B + " --threshold 9 --max-fraction 0"), 1);

  EXPECT_EQ(runImgdiff(A + " " + scratch("nope.png").string(), &out), 3) << out;
  EXPECT_EQ(runImgdiff(A + " " + small.string(), &out), 3) << out;
  EXPECT_NE(out.find("size mismatch"), std::string::npos) << out;

  EXPECT_EQ(runImgdiff(""), 2);
  EXPECT_EQ(runImgdiff(A), 2);
  EXPECT_EQ(runImgdiff(A + " " + B + " " + A), 2);
  EXPECT_EQ(runImgdiff(A + " " + B + " --bogus 1", &out), 2);
  EXPECT_NE(out.find("unknown flag '--bogus'"), std::string::npos) << out;
  EXPECT_EQ(runImgdiff(A + " " + B + " --max-abs"), 2);
  EXPECT_EQ(runImgdiff(A + " " + B + " --max-abs x"), 2);
  EXPECT_EQ(runImgdiff(A + " " + B + " --max-fraction 2"), 2);
  EXPECT_EQ(runImgdiff("--help"), 0);
}

class GoldenHelper : public ::testing::Test {
protected:
  void SetUp() override {
    // One folder per test: ctest runs these in parallel processes, which must not share (or wipe) it.
    root_ = tt::outputDir() / (std::string("golden_selftest_") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "golden");
    tt::overrideGoldenDirs(root_ / "golden", root_ / "out");
  }
  void TearDown() override { tt::overrideGoldenDirs({}, {}); }
  fs::path root_;
};

TEST_F(GoldenHelper, MissingGoldenWritesActual) {
  Image img = pattern(kW, kH);
  auto r = tt::matchesGolden("sample", img, {}, "TestRenderer 1.0");
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("missing"), std::string::npos) << r.message();
  auto actual = app::readPng(root_ / "out" / "sample.actual.png");
  ASSERT_TRUE(actual);
  EXPECT_EQ(actual->rgba, img.rgba);
  std::ifstream rt(root_ / "out" / "sample.renderer.txt");
  std::string line;
  std::getline(rt, line);
  EXPECT_EQ(line, "renderer: TestRenderer 1.0");
}

TEST_F(GoldenHelper, MismatchWritesActualAndDiffAndPassClearsThem) {
  Image golden = pattern(kW, kH);
  ASSERT_TRUE(app::writePng(root_ / "golden" / "g.png", golden));
  Image bad = perturbed(golden); // 7 of 2048 pixels over 5 = 0.34% > 0.1%
  auto r = tt::matchesGolden("g", bad);
  EXPECT_FALSE(r);
  const std::string msg = r.message();
  EXPECT_NE(msg.find("7 of 2048 pixels over 5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("max_abs 10"), std::string::npos) << msg;
  auto actual = app::readPng(root_ / "out" / "g.actual.png");
  auto diff = app::readPng(root_ / "out" / "g.diff.png");
  ASSERT_TRUE(actual && diff);
  EXPECT_EQ(actual->rgba, bad.rgba);
  EXPECT_EQ(diff->rgba, app::makeDiffImage(golden, bad, 10, 5).rgba);
  EXPECT_TRUE(fs::exists(root_ / "out" / "g.renderer.txt"));

  // Loosened tolerance passes, and a pass removes the stale artefacts so promotion cannot pick them up.
  tt::GoldenTolerance loose;
  loose.maxFraction = 0.01;
  EXPECT_TRUE(tt::matchesGolden("g", bad, loose));
  EXPECT_FALSE(fs::exists(root_ / "out" / "g.actual.png"));
  EXPECT_FALSE(fs::exists(root_ / "out" / "g.diff.png"));
  // The hard cap still applies within the fraction.
  loose.maxAbs = 9;
  EXPECT_FALSE(tt::matchesGolden("g", bad, loose));
}

TEST_F(GoldenHelper, ExactAndWithinDefaultTolerance) {
  Image golden(100, 100);
  for (size_t i = 0; i < golden.rgba.size(); ++i)
    golden.rgba[i] = static_cast<std::uint8_t>(i * 31 % 251);
  ASSERT_TRUE(app::writePng(root_ / "golden" / "h.png", golden));
  EXPECT_TRUE(tt::matchesGolden("h", golden));
  Image near = golden;
  near.pixel(50, 50)[0] ^= 0x80; // 1 of 10000 pixels far off = 0.01%: allowed
  for (int x = 0; x < 100; ++x)
    near.pixel(x, 7)[2] = static_cast<std::uint8_t>(std::min(255, near.pixel(x, 7)[2] + 5));
  EXPECT_TRUE(tt::matchesGolden("h", near));
  Image far = golden;
  for (int x = 0; x < 11; ++x)
    far.pixel(x, 0)[1] ^= 0x80; // 11 pixels = 0.11%: not allowed
  EXPECT_FALSE(tt::matchesGolden("h", far));
  EXPECT_FALSE(tt::matchesGolden("h", pattern(10, 10))); // size differs
}

TEST_F(GoldenHelper, PromoteScriptTurnsActualsIntoGoldens) {
  Image img = pattern(kW, kH);
  EXPECT_FALSE(tt::matchesGolden("promo", img, {}, "Mesa llvmpipe | 4.5 Mesa 22.3.6"));
  const fs::path dest = root_ / "promoted";
  std::string out;
  const std::string cmd = "GOLDEN_DIR='" + dest.string() + "' '" +
                          (tt::sourceDir() / "tools" / "promote-goldens.sh").string() + "' '" +
                          (root_ / "out").string() + "'";
  ASSERT_EQ(tt::runCommand(cmd, &out), 0) << out;
  auto promoted = app::readPng(dest / "promo.png");
  ASSERT_TRUE(promoted) << out;
  EXPECT_EQ(promoted->rgba, img.rgba);
  std::ifstream sidecar(dest / "promo.txt");
  std::string l1, l2;
  std::getline(sidecar, l1);
  std::getline(sidecar, l2);
  EXPECT_EQ(l1, "renderer: Mesa llvmpipe | 4.5 Mesa 22.3.6");
  EXPECT_EQ(l2.rfind("cpu_vendor: ", 0), 0u) << l2;
  EXPECT_GT(l2.size(), std::string("cpu_vendor: ").size());
  // Nothing to promote is an error, not a silent success.
  EXPECT_EQ(tt::runCommand("GOLDEN_DIR='" + dest.string() + "' '" +
                           (tt::sourceDir() / "tools" / "promote-goldens.sh").string() + "' '" +
                           dest.string() + "'"),
            1);
  tt::overrideGoldenDirs(dest, root_ / "out");
  EXPECT_TRUE(tt::matchesGolden("promo", img));
}
