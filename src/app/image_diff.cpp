// Image metrics (max/mean abs, PSNR, fraction over threshold) and the difference visualisation.
#include "app/image_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace terranaut::app {

std::optional<DiffMetrics> compareImages(const Image& a, const Image& b, const DiffOptions& options,
                                         std::string* error) {
  auto fail = [&](std::string msg) -> std::optional<DiffMetrics> {
    if (error)
      *error = std::move(msg);
    return std::nullopt;
  };
  if (a.width != b.width || a.height != b.height)
    return fail("size mismatch: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
                std::to_string(b.width) + "x" + std::to_string(b.height));
  if (a.rgba.size() != a.pixelCount() * 4 || b.rgba.size() != b.pixelCount() * 4)
    return fail("pixel buffer does not match the image size");

  DiffMetrics m;
  m.width = a.width;
  m.height = a.height;
  m.channels = options.ignoreAlpha ? 3 : 4;
  m.threshold = options.threshold;
  // Integer sums are exact: 16384^2 pixels * 4 * 255^2 fits easily in 64 bits.
  std::uint64_t sumAbs = 0, sumSq = 0;
  const size_t n = a.pixelCount();
  for (size_t p = 0; p < n; ++p) {
    bool over = false;
    for (int c = 0; c < m.channels; ++c) {
      int d = std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]));
      sumAbs += static_cast<std::uint64_t>(d);
      sumSq += static_cast<std::uint64_t>(d * d);
      m.maxAbsPerChannel[c] = std::max(m.maxAbsPerChannel[c], d);
      over = over || d > options.threshold;
    }
    if (over)
      ++m.pixelsOver;
  }
  for (int c = 0; c < m.channels; ++c)
    m.maxAbs = std::max(m.maxAbs, m.maxAbsPerChannel[c]);
  const double samples = static_cast<double>(n) * m.channels;
  if (n > 0) {
    m.meanAbs = static_cast<double>(sumAbs) / samples;
    m.mse = static_cast<double>(sumSq) / samples;
    m.fractionOver = static_cast<double>(m.pixelsOver) / static_cast<double>(n);
  }
  m.psnr = sumSq == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / m.mse);
  return m;
}

Image makeDiffImage(const Image& a, const Image& b, int amplify, int threshold) {
  if (a.width != b.width || a.height != b.height || !a.valid() || !b.valid())
    return {};
  Image out(a.width, a.height);
  const size_t n = a.pixelCount();
  for (size_t p = 0; p < n; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c)
      worst = std::max(worst, std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c])));
    for (int c = 0; c < 3; ++c) {
      int d = std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]));
      int v = std::min(255, d * amplify);
      if (worst > threshold)
        v = std::max(v, 64);
      out.rgba[p * 4 + c] = static_cast<std::uint8_t>(v);
    }
    out.rgba[p * 4 + 3] = 255;
  }
  return out;
}

std::string metricsJson(const DiffMetrics& m) {
  char psnr[32];
  if (std::isinf(m.psnr))
    std::snprintf(psnr, sizeof psnr, "null");
  else
    std::snprintf(psnr, sizeof psnr, "%.6f", m.psnr);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"width\":%d,\"height\":%d,\"channels\":%d,\"max_abs\":%d,\"mean_abs\":%.6f,\"psnr\":%s,"
                "\"threshold\":%d,\"pixels_over\":%zu,\"fraction_over\":%.8f}",
                m.width, m.height, m.channels, m.maxAbs, m.meanAbs, psnr, m.threshold, m.pixelsOver,
                m.fractionOver);
  return buf;
}

namespace {
// Separable 11-tap Gaussian over a float plane, "valid" region only: (w-10) x (h-10).
std::vector<double> blurValid(const std::vector<double>& in, int w, int h, const double (&k)[11]) {
  const int ow = w - 10, oh = h - 10;
  std::vector<double> rows(static_cast<size_t>(ow) * h), out(static_cast<size_t>(ow) * oh);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0.0;
      for (int i = 0; i < 11; ++i)
        s += k[i] * in[static_cast<size_t>(y) * w + x + i];
      rows[static_cast<size_t>(y) * ow + x] = s;
    }
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0.0;
      for (int i = 0; i < 11; ++i)
        s += k[i] * rows[static_cast<size_t>(y + i) * ow + x];
      out[static_cast<size_t>(y) * ow + x] = s;
    }
  return out;
}
} // namespace

std::optional<double> ssim(const Image& a, const Image& b, std::string* error) {
  if (a.width != b.width || a.height != b.height || !a.valid() || !b.valid() || a.width < 11 ||
      a.height < 11) {
    if (error)
      *error = "ssim needs two valid images of the same size, at least 11x11";
    return std::nullopt;
  }
  const int w = a.width, h = a.height;
  double k[11], sum = 0.0;
  for (int i = 0; i < 11; ++i)
    sum += k[i] = std::exp(-0.5 * (i - 5) * (i - 5) / (1.5 * 1.5));
  for (double& v : k)
    v /= sum;
  const size_t n = a.pixelCount();
  std::vector<double> x(n), y(n), xx(n), yy(n), xy(n);
  for (size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &a.rgba[i * 4];
    const std::uint8_t* q = &b.rgba[i * 4];
    x[i] = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    y[i] = 0.299 * q[0] + 0.587 * q[1] + 0.114 * q[2];
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  const auto mx = blurValid(x, w, h, k), my = blurValid(y, w, h, k);
  const auto sxx = blurValid(xx, w, h, k), syy = blurValid(yy, w, h, k), sxy = blurValid(xy, w, h, k);
  const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  double total = 0.0;
  for (size_t i = 0; i < mx.size(); ++i) {
    const double vx = sxx[i] - mx[i] * mx[i], vy = syy[i] - my[i] * my[i], cov = sxy[i] - mx[i] * my[i];
    total +=
        ((2 * mx[i] * my[i] + c1) * (2 * cov + c2)) / ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
  }
  return total / static_cast<double>(mx.size());
}

} // namespace terranaut::app
