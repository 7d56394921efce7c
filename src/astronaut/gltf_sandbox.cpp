// tinygltf resolves an external URI as JoinPath(baseDir, uri) and asks FileExists first; FileExists
// answers yes for everything so that ReadWholeFile (which sees the whole path) is where each URI is
// checked and its refusal explained. tinygltf adds that message to its error text.
#include "astronaut/gltf_sandbox.h"

#include <filesystem>

#include <stb_image.h>

#include "astronaut/gltf_limits.h"
#include "io/message_text.h"
#include "io/safe_read.h"

namespace terranaut::astronaut::detail {
namespace {

namespace fs = std::filesystem;

bool anyFileExists(const std::string&, void*) {
  return true;
}
std::string noExpansion(const std::string& path, void*) {
  return path;
}
bool neverWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err)
    *err += "the loader never writes files";
  return false;
}

bool inside(const fs::path& dir, const fs::path& p) {
  std::error_code ec;
  const fs::path d = fs::canonical(dir.empty() ? fs::path(".") : dir, ec);
  if (ec)
    return false;
  const fs::path f = fs::weakly_canonical(p, ec);
  if (ec)
    return false;
  auto [di, fi] = std::mismatch(d.begin(), d.end(), f.begin(), f.end());
  return di == d.end() && fi != f.end();
}

bool readSandboxed(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto& box = *static_cast<LoadSandbox*>(user);
  std::string rel = path;
  if (!box.baseDir.empty() && path.rfind(box.baseDir, 0) == 0) {
    rel = path.substr(box.baseDir.size());
    if (!rel.empty() && rel.front() == '/' && box.baseDir.back() != '/')
      rel.erase(0, 1);
  }
  auto refuse = [&](const std::string& why) {
    if (err)
      *err += io::quoteToken(rel, 200) + " " + why;
    return false;
  };
  if (std::string p = uriProblem(rel); !p.empty())
    return refuse(p);
  if (!inside(box.baseDir, path))
    return refuse("resolves outside the model's directory (through a link)");
  const io::ReadOutcome r = io::readRegularFile(path, kMaxBufferBytes - box.bufferBytes, *out);
  if (!r.ok()) {
    if (r.error == io::ReadError::TooLarge)
      return refuse(r.problem + " (buffers are limited to " + io::byteSize(kMaxBufferBytes) + " in all)");
    return refuse(r.problem);
  }
  box.bufferBytes += out->size();
  return true;
}

bool loadImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
               const unsigned char* bytes, int size, void* user) {
  auto& box = *static_cast<LoadSandbox*>(user);
  if (!box.decodeImages)
    return true;
  const std::string where = "images[" + std::to_string(index) + "]";
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, size, &w, &h, &channels)) {
    const char* why = stbi_failure_reason();
    if (err)
      *err += where + " is not a decodable image (" + std::string(why ? why : "unknown format") + ")";
    return false;
  }
  if (w > kMaxImageSide || h > kMaxImageSide) {
    if (err)
      *err += where + " is " + std::to_string(w) + "x" + std::to_string(h) + ", larger than the limit of " +
              std::to_string(kMaxImageSide) + "x" + std::to_string(kMaxImageSide);
    return false;
  }
  box.texels += std::uint64_t(w) * std::uint64_t(h);
  if (box.texels > kMaxImageTexels) {
    if (err)
      *err += where + ": the images hold more than the limit of " + std::to_string(kMaxImageTexels) +
              " texels in all";
    return false;
  }
  stbi_uc* data = stbi_load_from_memory(bytes, size, &w, &h, &channels, 4);
  if (!data) {
    const char* why = stbi_failure_reason();
    if (err)
      *err += where + " cannot be decoded (" + std::string(why ? why : "unknown error") + ")";
    return false;
  }
  image->width = w;
  image->height = h;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image.assign(data, data + std::size_t(w) * std::size_t(h) * 4);
  stbi_image_free(data);
  return true;
}

} // namespace

void installSandbox(tinygltf::TinyGLTF& parser, LoadSandbox& sandbox) {
  tinygltf::FsCallbacks fsc{};
  fsc.FileExists = &anyFileExists;
  fsc.ExpandFilePath = &noExpansion;
  fsc.ReadWholeFile = &readSandboxed;
  fsc.WriteWholeFile = &neverWrite;
  fsc.user_data = &sandbox;
  parser.SetFsCallbacks(fsc);
  parser.SetImageLoader(&loadImage, &sandbox);
}

} // namespace terranaut::astronaut::detail
