// contact_sheet: lays PNGs out on a grid (e.g. the numbered frames of --screenshot-every N DIR), in
// name order, each shrunk to a thumbnail width by box filtering, 4 px apart on a dark background.
//   contact_sheet OUT.png DIR|A.png... [--columns C] [--width W]
// exit: 0 ok, 2 usage error, 3 unreadable input or unwritable output.
#include "app/image_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fs = std::filesystem;
using terranaut::app::Image;

namespace {

constexpr int kPad = 4;
constexpr const char* kUsage =
    "usage: contact_sheet OUT.png DIR|A.png... [--columns C] [--width W]\n"
    "  --columns C  thumbnails per row (default: about a square sheet)\n"
    "  --width W    thumbnail width in pixels (default: the input width, at most 320)\n";

bool parsePositive(std::string_view s, int& out) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && out > 0 && out <= 16384;
}

// Box-filtered shrink (or nearest-neighbour growth) to w x h.
Image resize(const Image& src, int w, int h) {
  Image dst(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int x0 = x * src.width / w, x1 = std::max(x0 + 1, (x + 1) * src.width / w);
      const int y0 = y * src.height / h, y1 = std::max(y0 + 1, (y + 1) * src.height / h);
      unsigned sum[4] = {0, 0, 0, 0};
      for (int sy = y0; sy < y1; ++sy)
        for (int sx = x0; sx < x1; ++sx)
          for (int c = 0; c < 4; ++c)
            sum[c] += src.pixel(sx, sy)[c];
      const unsigned n = static_cast<unsigned>((x1 - x0) * (y1 - y0));
      for (int c = 0; c < 4; ++c)
        dst.pixel(x, y)[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  return dst;
}

} // namespace

int main(int argc, char** argv) {
  std::string outPath;
  std::vector<fs::path> inputs;
  int columns = 0, width = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (a == "--columns" || a == "--width") {
      if (i + 1 >= argc || !parsePositive(argv[i + 1], a == "--columns" ? columns : width)) {
        std::fprintf(stderr, "contact_sheet: %s needs a positive integer\n%s", argv[i], kUsage);
        return 2;
      }
      ++i;
    } else if (outPath.empty()) {
      outPath = a;
    } else if (fs::is_directory(argv[i])) {
      std::vector<fs::path> pngs;
      for (const auto& e : fs::directory_iterator(argv[i]))
        if (e.path().extension() == ".png")
          pngs.push_back(e.path());
      std::sort(pngs.begin(), pngs.end()); // frame_000010 after frame_000005: zero-padded names
      inputs.insert(inputs.end(), pngs.begin(), pngs.end());
    } else {
      inputs.emplace_back(argv[i]);
    }
  }
  if (outPath.empty() || inputs.empty()) {
    std::fprintf(stderr, "contact_sheet: %s\n%s", outPath.empty() ? "missing OUT.png" : "no input PNGs",
                 kUsage);
    return 2;
  }
  std::vector<Image> images;
  for (const fs::path& p : inputs) {
    std::string err;
    auto img = terranaut::app::readPng(p, &err);
    if (!img) {
      std::fprintf(stderr, "contact_sheet: %s\n", err.c_str());
      return 3;
    }
    images.push_back(std::move(*img));
  }
  const int n = static_cast<int>(images.size());
  if (columns == 0)
    columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
  columns = std::min(columns, n);
  const int tw = width ? width : std::min(images[0].width, 320);
  const int th = std::max(1, images[0].height * tw / images[0].width);
  const int rows = (n + columns - 1) / columns;
  Image sheet(columns * tw + (columns + 1) * kPad, rows * th + (rows + 1) * kPad);
  for (std::size_t i = 0; i < sheet.pixelCount(); ++i) {
    std::uint8_t* p = sheet.rgba.data() + i * 4;
    p[0] = 24, p[1] = 26, p[2] = 32, p[3] = 255;
  }
  for (int i = 0; i < n; ++i) {
    const Image t = resize(images[static_cast<std::size_t>(i)], tw, th);
    const int ox = kPad + (i % columns) * (tw + kPad), oy = kPad + (i / columns) * (th + kPad);
    for (int y = 0; y < th; ++y)
      std::copy_n(t.pixel(0, y), tw * 4, sheet.pixel(ox, oy + y));
  }
  std::string err;
  if (!terranaut::app::writePng(outPath, sheet, &err)) {
    std::fprintf(stderr, "contact_sheet: %s\n", err.c_str());
    return 3;
  }
  std::printf("contact_sheet: %d images, %dx%d grid, %dx%d pixels -> %s\n", n, columns, rows, sheet.width,
              sheet.height, outPath.c_str());
  return 0;
}
