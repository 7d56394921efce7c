// preflightJson: a linear scan for nesting depth first (a 20,000-deep array used to overflow the
// stack inside the JSON/glTF parsers), then one nlohmann parse of the now shallow document for the
// checks tinygltf 2.7 does not make (it reads a negative byteStride as 0, ignores asset.version and
// extensionsRequired, decodes bad base64 silently and resolves "../" URIs).
#include "astronaut/gltf_limits.h"

#include <algorithm>
#include <cctype>

#include <nlohmann/json.hpp>

#include "astronaut/gltf_accessor.h"
#include "io/message_text.h"
#include "io/safe_read.h"

namespace terranaut::astronaut::detail {
namespace {

using nlohmann::json;

void checkDepth(std::string_view text, const std::string& file) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        fail(file, "JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels (at byte " +
                       std::to_string(i) + ")");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

const json* member(const json& o, const char* key) {
  if (!o.is_object())
    return nullptr;
  auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

std::uint64_t arraySize(const json& doc, const char* key) {
  const json* a = member(doc, key);
  return a && a->is_array() ? a->size() : 0;
}

// Optional non-negative integer property; a negative or fractional value is an error (tinygltf
// would read it as 0 or refuse it with a less precise message).
void checkUnsigned(const json& o, const char* key, const std::string& where, const std::string& file) {
  const json* v = member(o, key);
  if (!v)
    return;
  if (!v->is_number_integer() ||
      (v->is_number_integer() && !v->is_number_unsigned() && v->get<std::int64_t>() < 0))
    fail(file, where + "." + key + " must be a non-negative integer, got " +
                   io::quoteToken(v->dump(-1, ' ', true, json::error_handler_t::replace)));
}

bool isBase64Char(unsigned char c) {
  return std::isalnum(c) || c == '+' || c == '/';
}

std::string base64Problem(std::string_view data) {
  std::size_t n = data.size();
  std::size_t pad = 0;
  while (n > 0 && data[n - 1] == '=' && pad < 2)
    --n, ++pad;
  for (std::size_t i = 0; i < n; ++i)
    if (!isBase64Char(static_cast<unsigned char>(data[i])))
      return "invalid base64 character " + io::quoteToken(data.substr(i, 1)) + " at offset " +
             std::to_string(i);
  if (pad > 0 ? data.size() % 4 != 0 : n % 4 == 1)
    return "base64 data has a bad length (" + std::to_string(data.size()) + ")";
  return {};
}

// Same decoding as tinygltf's dlib::urldecode (%XX and '+'), so the checked path is the opened one.
std::string urlDecode(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out.push_back(static_cast<char>(std::stoi(std::string(s.substr(i + 1, 2)), nullptr, 16)));
      i += 2;
    } else if (s[i] == '+') {
      out.push_back(' ');
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

void checkUri(const json& o, const std::string& where, const std::string& file) {
  const json* u = member(o, "uri");
  if (!u)
    return;
  if (!u->is_string())
    fail(file, where + ".uri must be a string");
  const std::string& uri = u->get_ref<const std::string&>();
  if (uri.rfind("data:", 0) == 0) {
    const std::size_t comma = uri.find(',');
    if (comma == std::string::npos || comma < 12 || uri.compare(comma - 7, 7, ";base64") != 0)
      fail(file,
           where + ".uri: only base64 data URIs are supported, got " + io::quoteToken(uri.substr(0, comma)));
    if (std::string p = base64Problem(std::string_view(uri).substr(comma + 1)); !p.empty())
      fail(file, where + ".uri: data URI has " + p);
    return;
  }
  if (std::string p = uriProblem(urlDecode(uri)); !p.empty())
    fail(file, where + ".uri " + io::quoteToken(uri) + " " + p);
}

} // namespace

std::string uriProblem(std::string_view uri) {
  if (uri.empty())
    return "is empty";
  if (uri.front() == '/' || uri.front() == '\\')
    return "is an absolute path (URIs must be relative to the model's directory)";
  const std::size_t colon = uri.find(':');
  const std::size_t slash = uri.find_first_of("/\\");
  if (colon != std::string_view::npos && (slash == std::string_view::npos || colon < slash))
    return "has a scheme (" + io::quoteToken(uri.substr(0, colon + 1)) +
           "); only relative paths and data URIs are read";
  if (uri.find('\0') != std::string_view::npos)
    return "contains a NUL byte";
  std::size_t start = 0;
  while (start <= uri.size()) {
    std::size_t end = uri.find_first_of("/\\", start);
    if (end == std::string_view::npos)
      end = uri.size();
    if (uri.substr(start, end - start) == "..")
      return "leaves the model's directory ('..')";
    start = end + 1;
  }
  return {};
}

void preflightJson(std::string_view text, const std::string& file) {
  checkDepth(text, file);
  const json doc = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object())
    return; // tinygltf reports the syntax error itself
  if (const json* asset = member(doc, "asset")) {
    const json* version = member(*asset, "version");
    if (version && version->is_string()) {
      const std::string& v = version->get_ref<const std::string&>();
      if (v.rfind("2.", 0) != 0)
        fail(file, "asset.version " + io::quoteToken(v) + " is not supported (glTF 2.x only)");
    }
  }
  if (const json* req = member(doc, "extensionsRequired"); req && req->is_array())
    for (const json& e : *req)
      fail(file, "requires extension " + io::quoteToken(e.is_string() ? e.get<std::string>() : e.dump()) +
                     ", which this loader does not support");
  if (arraySize(doc, "nodes") > kMaxNodes)
    fail(file, std::to_string(arraySize(doc, "nodes")) + " nodes, more than the limit of " +
                   std::to_string(kMaxNodes));
  if (const json* skins = member(doc, "skins"); skins && skins->is_array())
    for (std::size_t i = 0; i < skins->size(); ++i)
      if (const json* j = member((*skins)[i], "joints"); j && j->is_array() && j->size() > kMaxJointsPerSkin)
        fail(file, "skins[" + std::to_string(i) + "] has " + std::to_string(j->size()) +
                       " joints, more than the limit of " + std::to_string(kMaxJointsPerSkin));
  if (const json* views = member(doc, "bufferViews"); views && views->is_array())
    for (std::size_t i = 0; i < views->size(); ++i) {
      const std::string where = "bufferViews[" + std::to_string(i) + "]";
      for (const char* key : {"byteOffset", "byteLength", "byteStride", "buffer"})
        checkUnsigned((*views)[i], key, where, file);
    }
  if (const json* accessors = member(doc, "accessors"); accessors && accessors->is_array())
    for (std::size_t i = 0; i < accessors->size(); ++i) {
      const json& a = (*accessors)[i];
      const std::string where = "accessors[" + std::to_string(i) + "]";
      for (const char* key : {"byteOffset", "count", "bufferView"})
        checkUnsigned(a, key, where, file);
      if (const json* c = member(a, "count");
          c && c->is_number_unsigned() && c->get<std::uint64_t>() > kMaxAccessorCount)
        fail(file, where + ".count " + std::to_string(c->get<std::uint64_t>()) +
                       " is more than the limit of " + std::to_string(kMaxAccessorCount));
    }
  std::uint64_t totalBytes = 0;
  if (const json* buffers = member(doc, "buffers"); buffers && buffers->is_array())
    for (std::size_t i = 0; i < buffers->size(); ++i) {
      const std::string where = "buffers[" + std::to_string(i) + "]";
      checkUnsigned((*buffers)[i], "byteLength", where, file);
      if (const json* n = member((*buffers)[i], "byteLength"); n && n->is_number_unsigned()) {
        totalBytes += std::min<std::uint64_t>(n->get<std::uint64_t>(), kMaxBufferBytes + 1);
        if (totalBytes > kMaxBufferBytes)
          fail(file, where + ": buffers declare more than the limit of " + io::byteSize(kMaxBufferBytes) +
                         " in all");
      }
      checkUri((*buffers)[i], where, file);
    }
  if (const json* images = member(doc, "images"); images && images->is_array())
    for (std::size_t i = 0; i < images->size(); ++i)
      checkUri((*images)[i], "images[" + std::to_string(i) + "]", file);
}

} // namespace terranaut::astronaut::detail
