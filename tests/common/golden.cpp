// Golden comparison helper: metrics through app::compareImages, artefacts for failed comparisons.
#include "common/golden.h"

#include "app/image_diff.h"
#include "common/test_paths.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace terranaut::testing {
namespace {

std::string& rendererSetting() {
  static std::string r;
  return r;
}
std::filesystem::path& goldenOverride() {
  static std::filesystem::path p;
  return p;
}
std::filesystem::path& outputOverride() {
  static std::filesystem::path p;
  return p;
}

std::string resolveRenderer(const std::string& arg) {
  if (!arg.empty())
    return arg;
  if (!rendererSetting().empty())
    return rendererSetting();
  if (const char* env = std::getenv("TERRANAUT_GL_RENDERER"); env && *env)
    return env;
  return "unknown";
}

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in)
    return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The machine that rendered the actual; llvmpipe output can depend on the CPU's vector units.
std::string cpuVendor() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("vendor_id", 0) != 0)
      continue;
    size_t colon = line.find(':');
    if (colon == std::string::npos)
      break;
    size_t start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? "unknown" : line.substr(start);
  }
  return "unknown";
}

void removeQuietly(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::remove(p, ec);
}

} // namespace

void setGoldenRenderer(std::string renderer) {
  rendererSetting() = std::move(renderer);
}

std::filesystem::path goldenDir() {
  return goldenOverride().empty() ? sourceDir() / "tests" / "golden" : goldenOverride();
}

std::filesystem::path goldenOutputDir() {
  return outputOverride().empty() ? outputDir() / "golden" : outputOverride();
}

void overrideGoldenDirs(std::filesystem::path golden, std::filesystem::path output) {
  goldenOverride() = std::move(golden);
  outputOverride() = std::move(output);
}

::testing::AssertionResult matchesGolden(const std::string& name, const app::Image& actual,
                                         GoldenTolerance tol, const std::string& renderer) {
  const auto goldenPath = goldenDir() / (name + ".png");
  const auto outDir = goldenOutputDir();
  const auto actualPath = outDir / (name + ".actual.png");
  const auto diffPath = outDir / (name + ".diff.png");
  const auto rendererPath = outDir / (name + ".renderer.txt");

  std::string error;
  std::optional<app::Image> golden;
  std::error_code ec;
  if (std::filesystem::exists(goldenPath, ec))
    golden = app::readPng(goldenPath, &error);

  std::optional<app::DiffMetrics> metrics;
  if (golden) {
    app::DiffOptions opts;
    opts.threshold = tol.threshold;
    opts.ignoreAlpha = tol.ignoreAlpha;
    metrics = app::compareImages(*golden, actual, opts, &error);
    if (metrics && metrics->fractionOver <= tol.maxFraction && metrics->maxAbs <= tol.maxAbs) {
      removeQuietly(actualPath);
      removeQuietly(diffPath);
      removeQuietly(rendererPath);
      return ::testing::AssertionSuccess() << name << ": " << app::metricsJson(*metrics);
    }
  }

  // Failure: leave the evidence. The output folder is created only now, so passes leave nothing.
  std::filesystem::create_directories(outDir, ec);
  std::ostringstream msg;
  msg << "golden '" << name << "' ";
  std::string writeError;
  const bool wroteActual = app::writePng(actualPath, actual, &writeError);
  {
    std::ofstream r(rendererPath);
    r << "renderer: " << resolveRenderer(renderer) << "\ncpu_vendor: " << cpuVendor() << "\n";
  }
  if (!golden) {
    msg << (error.empty() ? "missing: " + goldenPath.string() : error);
  } else if (!metrics) {
    msg << "cannot be compared: " << error;
  } else {
    const app::Image diff = app::makeDiffImage(*golden, actual, 10, tol.threshold);
    app::writePng(diffPath, diff, &writeError);
    msg << "differs: " << metrics->pixelsOver << " of " << (size_t(metrics->width) * metrics->height)
        << " pixels over " << tol.threshold << " (fraction " << metrics->fractionOver << ", allowed "
        << tol.maxFraction << "), max_abs " << metrics->maxAbs << " (allowed " << tol.maxAbs << "), mean_abs "
        << metrics->meanAbs << ", psnr " << metrics->psnr << " dB\n  " << app::metricsJson(*metrics)
        << "\n  diff:   " << diffPath.string();
    if (std::string sidecar = readText(goldenDir() / (name + ".txt")); !sidecar.empty())
      msg << "\n  golden made on: " << sidecar;
    msg << "\n  now: " << resolveRenderer(renderer);
  }
  if (wroteActual)
    msg << "\n  actual: " << actualPath.string();
  else
    msg << "\n  could not write the actual: " << writeError;
  msg << "\n  after looking at it: tools/promote-goldens.sh " << outDir.string();
  return ::testing::AssertionFailure() << msg.str();
}

} // namespace terranaut::testing
