// PNG encode/decode through stb (implementations live in the system libstb).
#include "app/image_io.h"

#include "io/atomic_write.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <unistd.h>

namespace terranaut::app {
namespace {

bool fail(std::string* error, std::string msg) {
  if (error)
    *error = std::move(msg);
  return false;
}

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

} // namespace

bool writePng(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba,
              std::string* error) {
  const std::string name = path.string();
  if (width <= 0 || height <= 0 || width > (1 << 16) || height > (1 << 16))
    return fail(error, name + ": bad image size " + std::to_string(width) + "x" + std::to_string(height));
  if (rgba.size() != static_cast<size_t>(width) * height * 4)
    return fail(error, name + ": pixel buffer holds " + std::to_string(rgba.size()) + " bytes, expected " +
                           std::to_string(static_cast<size_t>(width) * height * 4));

  std::vector<std::uint8_t> encoded;
  if (!stbi_write_png_to_func(appendBytes, &encoded, width, height, 4, rgba.data(), width * 4) ||
      encoded.empty())
    return fail(error, name + ": PNG encoding failed");

  return io::writeFileAtomic(
      path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()), error);
}

bool writePng(const std::filesystem::path& path, const Image& image, std::string* error) {
  return writePng(path, image.width, image.height, image.rgba, error);
}

std::optional<Image> readPng(const std::filesystem::path& path, std::string* error) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    fail(error, name + ": no such file");
    return std::nullopt;
  }
  int w = 0, h = 0, channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(name.c_str(), &w, &h, &channels, 4),
                                                 stbi_image_free);
  if (!data) {
    const char* why = stbi_failure_reason();
    fail(error, name + ": cannot decode image (" + std::string(why ? why : "unknown error") + ")");
    return std::nullopt;
  }
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data.get(), data.get() + static_cast<size_t>(w) * h * 4);
  return img;
}

} // namespace terranaut::app
