// Accessor validation and decoding for the glTF loader: all sizes in 64-bit arithmetic so that
// hostile counts, offsets and strides cannot overflow past the checks.
#include "astronaut/gltf_accessor.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "astronaut/model.h"

namespace terranaut::astronaut::detail {
namespace {

// Accessors without a buffer view are zero-filled; cap them so a hostile count cannot exhaust memory.
constexpr std::uint64_t kMaxElements = 1u << 24;

struct View {
  const std::uint8_t* base = nullptr; // nullptr: zero-filled accessor
  std::uint64_t stride = 0;
  std::uint64_t count = 0;
  int componentType = 0;
  int components = 0;
  bool normalized = false;
};

int componentSize(int type) {
  switch (type) {
  case TINYGLTF_COMPONENT_TYPE_BYTE:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    return 1;
  case TINYGLTF_COMPONENT_TYPE_SHORT:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
    return 2;
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
  case TINYGLTF_COMPONENT_TYPE_FLOAT:
    return 4;
  default:
    return 0;
  }
}

int typeComponents(int type) {
  switch (type) {
  case TINYGLTF_TYPE_SCALAR:
    return 1;
  case TINYGLTF_TYPE_VEC2:
    return 2;
  case TINYGLTF_TYPE_VEC3:
    return 3;
  case TINYGLTF_TYPE_VEC4:
    return 4;
  case TINYGLTF_TYPE_MAT2:
    return 4;
  case TINYGLTF_TYPE_MAT3:
    return 9;
  case TINYGLTF_TYPE_MAT4:
    return 16;
  default:
    return 0;
  }
}

View resolve(const AccessorContext& ctx, int index, int components, const char* what) {
  const std::string where = std::string(what) + " (accessor " + std::to_string(index) + ")";
  if (index < 0 || std::size_t(index) >= ctx.gltf.accessors.size())
    fail(ctx.file, std::string(what) + " refers to missing accessor " + std::to_string(index));
  const tinygltf::Accessor& acc = ctx.gltf.accessors[std::size_t(index)];
  if (acc.sparse.isSparse)
    fail(ctx.file, where + ": sparse accessors are not supported");
  const int csize = componentSize(acc.componentType);
  if (csize == 0)
    fail(ctx.file, where + ": invalid component type " + std::to_string(acc.componentType));
  const int ncomp = typeComponents(acc.type);
  if (ncomp == 0)
    fail(ctx.file, where + ": invalid accessor type");
  if (ncomp != components)
    fail(ctx.file,
         where + ": expected " + std::to_string(components) + " components, found " + std::to_string(ncomp));
  if (acc.count == 0)
    fail(ctx.file, where + ": count is 0");
  View v;
  v.count = acc.count;
  v.componentType = acc.componentType;
  v.components = ncomp;
  v.normalized = acc.normalized;
  const std::uint64_t elementSize = std::uint64_t(csize) * std::uint64_t(ncomp);
  if (acc.bufferView < 0) {
    if (v.count > kMaxElements)
      fail(ctx.file, where + ": count " + std::to_string(v.count) + " is too large");
    return v;
  }
  if (std::size_t(acc.bufferView) >= ctx.gltf.bufferViews.size())
    fail(ctx.file, where + ": missing buffer view " + std::to_string(acc.bufferView));
  const tinygltf::BufferView& bv = ctx.gltf.bufferViews[std::size_t(acc.bufferView)];
  if (bv.buffer < 0 || std::size_t(bv.buffer) >= ctx.gltf.buffers.size())
    fail(ctx.file, where + ": buffer view " + std::to_string(acc.bufferView) + " refers to missing buffer " +
                       std::to_string(bv.buffer));
  const std::vector<unsigned char>& data = ctx.gltf.buffers[std::size_t(bv.buffer)].data;
  const std::uint64_t viewOffset = bv.byteOffset, viewLength = bv.byteLength;
  if (viewOffset > data.size() || viewLength > data.size() - viewOffset)
    fail(ctx.file, where + ": buffer view " + std::to_string(acc.bufferView) + " (offset " +
                       std::to_string(viewOffset) + ", length " + std::to_string(viewLength) +
                       ") exceeds its buffer of " + std::to_string(data.size()) + " bytes");
  if (bv.byteStride > 252)
    fail(ctx.file, where + ": byte stride " + std::to_string(bv.byteStride) + " exceeds 252");
  v.stride = bv.byteStride ? std::uint64_t(bv.byteStride) : elementSize;
  if (v.stride < elementSize)
    fail(ctx.file, where + ": byte stride " + std::to_string(v.stride) + " is smaller than the element size");
  const std::uint64_t offset = acc.byteOffset;
  // Overflow-free: count <= 2^32 and stride <= 252 keep the product far below 2^64.
  if (v.count > (std::uint64_t(1) << 32) || offset > viewLength ||
      (v.count - 1) * v.stride + elementSize > viewLength - offset)
    fail(ctx.file, where + ": " + std::to_string(v.count) + " elements at offset " + std::to_string(offset) +
                       " exceed buffer view " + std::to_string(acc.bufferView) + " of " +
                       std::to_string(viewLength) + " bytes");
  v.base = data.data() + viewOffset + offset;
  return v;
}

double component(const View& v, std::uint64_t element, int c) {
  if (!v.base)
    return 0.0;
  const std::uint8_t* p =
      v.base + element * v.stride + std::uint64_t(c) * std::uint64_t(componentSize(v.componentType));
  switch (v.componentType) {
  case TINYGLTF_COMPONENT_TYPE_BYTE: {
    std::int8_t x;
    std::memcpy(&x, p, 1);
    return x;
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    return *p;
  case TINYGLTF_COMPONENT_TYPE_SHORT: {
    std::int16_t x;
    std::memcpy(&x, p, 2);
    return x;
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
    std::uint16_t x;
    std::memcpy(&x, p, 2);
    return x;
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
    std::uint32_t x;
    std::memcpy(&x, p, 4);
    return x;
  }
  default: {
    float x;
    std::memcpy(&x, p, 4);
    return x;
  }
  }
}

double normalise(int type, double x) {
  switch (type) {
  case TINYGLTF_COMPONENT_TYPE_BYTE:
    return std::max(x / 127.0, -1.0);
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    return x / 255.0;
  case TINYGLTF_COMPONENT_TYPE_SHORT:
    return std::max(x / 32767.0, -1.0);
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
    return x / 65535.0;
  default:
    return x;
  }
}

} // namespace

void fail(const std::string& file, const std::string& problem) {
  throw LoadError(file + ": " + problem);
}

std::size_t accessorCount(const AccessorContext& ctx, int index, const char* what) {
  if (index < 0 || std::size_t(index) >= ctx.gltf.accessors.size())
    fail(ctx.file, std::string(what) + " refers to missing accessor " + std::to_string(index));
  return ctx.gltf.accessors[std::size_t(index)].count;
}

std::vector<float> readFloats(const AccessorContext& ctx, int index, int components, const char* what,
                              bool allowUnnormalisedInts) {
  const View v = resolve(ctx, index, components, what);
  const bool isFloat = v.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  if (!isFloat && !v.normalized && !allowUnnormalisedInts)
    fail(ctx.file, std::string(what) + " (accessor " + std::to_string(index) +
                       "): integer components must be normalized");
  if (!isFloat && v.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(ctx.file,
         std::string(what) + " (accessor " + std::to_string(index) + "): unsigned int is not allowed here");
  std::vector<float> out(std::size_t(v.count) * std::size_t(components));
  for (std::uint64_t e = 0; e < v.count; ++e) {
    for (int c = 0; c < components; ++c) {
      double x = component(v, e, c);
      if (!isFloat && v.normalized)
        x = normalise(v.componentType, x);
      if (!std::isfinite(x))
        fail(ctx.file, std::string(what) + " (accessor " + std::to_string(index) +
                           ") holds a non-finite value at element " + std::to_string(e));
      out[std::size_t(e) * std::size_t(components) + std::size_t(c)] = float(x);
    }
  }
  return out;
}

std::vector<std::uint32_t> readUints(const AccessorContext& ctx, int index, int components,
                                     const char* what) {
  const View v = resolve(ctx, index, components, what);
  if (v.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      v.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      v.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(ctx.file, std::string(what) + " (accessor " + std::to_string(index) +
                       "): must be unsigned byte, short or int");
  std::vector<std::uint32_t> out(std::size_t(v.count) * std::size_t(components));
  for (std::uint64_t e = 0; e < v.count; ++e)
    for (int c = 0; c < components; ++c)
      out[std::size_t(e) * std::size_t(components) + std::size_t(c)] = std::uint32_t(component(v, e, c));
  return out;
}

} // namespace terranaut::astronaut::detail
