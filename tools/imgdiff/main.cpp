// imgdiff: compare two PNGs, print the metrics (text lines and one JSON line), optionally write a
// diff picture; exit 0 within limits, 1 a limit broken, 2 usage error, 3 unreadable file or size mismatch.
#include "app/image_diff.h"
#include "app/image_io.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

using namespace terranaut::app;

namespace {

constexpr const char* kUsage =
    "usage: imgdiff A.png B.png [--diff out.png] [--max-abs N] [--min-psnr X] [--threshold T] "
    "[--max-fraction F]\n"
    "  --diff out.png     write the amplified absolute difference\n"
    "  --max-abs N        fail when any channel differs by more than N (0..255)\n"
    "  --min-psnr X       fail when PSNR (dB, over RGBA) is below X\n"
    "  --threshold T      per-channel difference that makes a pixel count as over (default 5)\n"
    "  --max-fraction F   fail when the fraction of pixels over the threshold exceeds F (0..1)\n"
    "exit: 0 ok, 1 a limit broken, 2 usage error, 3 missing/unreadable file or size mismatch\n";

struct Args {
  std::string a, b, diff;
  std::optional<int> maxAbs;
  std::optional<double> minPsnr;
  std::optional<double> maxFraction;
  int threshold = 5;
};

bool parseIntIn(std::string_view s, int lo, int hi, int& out) {
  int v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || v < lo || v > hi)
    return false;
  out = v;
  return true;
}

bool parseDouble(std::string_view s, double& out) {
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || std::isnan(v))
    return false;
  out = v;
  return true;
}

int usage(const std::string& msg) {
  std::fprintf(stderr, "imgdiff: %s\n%s", msg.c_str(), kUsage);
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  Args args;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (arg.rfind("--", 0) != 0) {
      positional.push_back(arg);
      continue;
    }
    std::string name = arg, value;
    bool haveValue = false;
    if (size_t eq = arg.find('='); eq != std::string::npos) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      haveValue = true;
    }
    if (name != "--diff" && name != "--max-abs" && name != "--min-psnr" && name != "--threshold" &&
        name != "--max-fraction")
      return usage("unknown flag '" + name + "'");
    if (!haveValue) {
      if (i + 1 >= argc)
        return usage(name + ": missing value");
      value = argv[++i];
    }
    if (name == "--diff") {
      if (value.empty())
        return usage("--diff: expected a file name");
      args.diff = value;
    } else if (name == "--max-abs") {
      int v;
      if (!parseIntIn(value, 0, 255, v))
        return usage("--max-abs: expected an integer 0..255, got '" + value + "'");
      args.maxAbs = v;
    } else if (name == "--threshold") {
      if (!parseIntIn(value, 0, 255, args.threshold))
        return usage("--threshold: expected an integer 0..255, got '" + value + "'");
    } else if (name == "--min-psnr") {
      double v;
      if (!parseDouble(value, v))
        return usage("--min-psnr: expected a number, got '" + value + "'");
      args.minPsnr = v;
    } else {
      double v;
      if (!parseDouble(value, v) || v < 0.0 || v > 1.0)
        return usage("--max-fraction: expected a number in 0..1, got '" + value + "'");
      args.maxFraction = v;
    }
  }
  if (positional.size() != 2)
    return usage("expected two images, got " + std::to_string(positional.size()));
  args.a = positional[0];
  args.b = positional[1];

  std::string error;
  auto a = readPng(args.a, &error);
  if (!a) {
    std::fprintf(stderr, "imgdiff: %s\n", error.c_str());
    return 3;
  }
  auto b = readPng(args.b, &error);
  if (!b) {
    std::fprintf(stderr, "imgdiff: %s\n", error.c_str());
    return 3;
  }
  DiffOptions opts;
  opts.threshold = args.threshold;
  auto m = compareImages(*a, *b, opts, &error);
  if (!m) {
    std::fprintf(stderr, "imgdiff: %s and %s: %s\n", args.a.c_str(), args.b.c_str(), error.c_str());
    return 3;
  }

  std::printf("size: %dx%d\n", m->width, m->height);
  std::printf("max_abs: %d\n", m->maxAbs);
  std::printf("mean_abs: %.6f\n", m->meanAbs);
  if (std::isinf(m->psnr))
    std::printf("psnr: inf\n");
  else
    std::printf("psnr: %.4f dB\n", m->psnr);
  std::printf("fraction_over: %.8f (%zu pixels differ by more than %d)\n", m->fractionOver, m->pixelsOver,
              m->threshold);
  std::printf("%s\n", metricsJson(*m).c_str());

  if (!args.diff.empty() && !writePng(args.diff, makeDiffImage(*a, *b, 10, args.threshold), &error)) {
    std::fprintf(stderr, "imgdiff: %s\n", error.c_str());
    return 3;
  }

  bool broken = false;
  if (args.maxAbs && m->maxAbs > *args.maxAbs) {
    std::fprintf(stderr, "imgdiff: FAIL max_abs %d > %d\n", m->maxAbs, *args.maxAbs);
    broken = true;
  }
  if (args.minPsnr && m->psnr < *args.minPsnr) {
    std::fprintf(stderr, "imgdiff: FAIL psnr %.4f < %.4f\n", m->psnr, *args.minPsnr);
    broken = true;
  }
  if (args.maxFraction && m->fractionOver > *args.maxFraction) {
    std::fprintf(stderr, "imgdiff: FAIL fraction_over %.8f > %.8f\n", m->fractionOver, *args.maxFraction);
    broken = true;
  }
  return broken ? 1 : 0;
}
