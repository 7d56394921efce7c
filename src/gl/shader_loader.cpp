// Include resolution (inside the shader root only) and error-log remapping for GLSL sources.
#include "gl/shader_loader.h"

#include "io/message_text.h"
#include "io/safe_read.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace terranaut::gl {
namespace {

// Shader files are small (the largest in glsl/ is a few KiB): a bigger one is a mistake, not a shader.
constexpr std::uint64_t kMaxShaderBytes = 1u << 20;

bool under(const std::filesystem::path& root, const std::filesystem::path& p) {
  return std::mismatch(root.begin(), root.end(), p.begin(), p.end()).first == root.end();
}

} // namespace

// The sandbox: an include names a file below the shader root, never a path that leaves it, spelled
// (`../`, absolute) or through a link (checked on the real path, which is also the path read). A
// non-regular file (FIFO, device) is refused without blocking (io/safe_read.h).
std::string ShaderLoader::read(const std::string& relPath, std::string& out, bool& notFound) const {
  namespace fs = std::filesystem;
  notFound = false;
  const fs::path rel(relPath);
  if (rel.empty())
    return "empty path";
  if (rel.has_root_path())
    return "absolute path outside the shader directory " + root_.string();
  for (const fs::path& part : rel)
    if (part == "..")
      return "'..' leaves the shader directory " + root_.string();
  std::error_code ec;
  const fs::path real = fs::canonical(root_ / rel, ec);
  if (ec) {
    notFound = true;
    return "not found";
  }
  if (!under(realRoot_, real))
    return "links to " + real.string() + ", outside the shader directory " + root_.string();
  const io::ReadOutcome r = io::readRegularFile(real, kMaxShaderBytes, out);
  if (r.error == io::ReadError::NotFound)
    notFound = true;
  return r.ok() ? std::string() : r.problem;
}

namespace {

// Parses `#include "path"` (leading whitespace allowed); returns false for other lines.
bool parseInclude(const std::string& line, std::string& path) {
  static const std::regex re(R"(^\s*#\s*include\s*\"([^\"]+)\"\s*(//.*)?$)");
  std::smatch m;
  if (!std::regex_match(line, m, re))
    return false;
  path = m[1].str();
  return true;
}

int indexOf(const std::vector<std::string>& files, const std::string& f) {
  auto it = std::find(files.begin(), files.end(), f);
  return it == files.end() ? -1 : static_cast<int>(it - files.begin());
}

} // namespace

ShaderLoader::ShaderLoader(std::filesystem::path root) : root_(std::move(root)) {
  std::error_code ec;
  if (!std::filesystem::is_directory(root_, ec))
    throw ShaderError("shader directory not readable: " + root_.string());
  realRoot_ = std::filesystem::canonical(root_, ec);
  if (ec)
    throw ShaderError("shader directory not readable: " + root_.string() + ": " + ec.message());
}

ShaderSource ShaderLoader::load(const std::string& relPath, const std::vector<std::string>& defines) const {
  std::string text;
  bool notFound = false;
  if (std::string why = read(relPath, text, notFound); !why.empty())
    throw ShaderError(relPath + (notFound ? ": shader file not found in " + root_.string() : ": " + why));
  ShaderSource out;
  out.files.push_back(relPath);
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool versionSeen = false;
  std::vector<std::string> stack{relPath};
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    std::string inc;
    if (!versionSeen && line.find("#version") != std::string::npos) {
      versionSeen = true;
      out.text += line + "\n";
      for (const auto& d : defines) {
        auto sp = d.find(' ');
        out.text += "#define " + (sp == std::string::npos ? d + " 1" : d) + "\n";
      }
      out.text += "#line " + std::to_string(lineNo + 1) + " 0\n";
    } else if (parseInclude(line, inc)) {
      append(inc, relPath, lineNo, out, stack);
      out.text += "#line " + std::to_string(lineNo + 1) + " 0\n";
    } else {
      out.text += line + "\n";
    }
  }
  if (!versionSeen)
    throw ShaderError(relPath + ":1: missing #version directive");
  return out;
}

void ShaderLoader::append(const std::string& relPath, const std::string& includedFrom, int includeLine,
                          ShaderSource& out, std::vector<std::string>& stack) const {
  if (indexOf(out.files, relPath) >= 0)
    return; // included once per compiled shader
  std::string text;
  bool notFound = false;
  if (std::string why = read(relPath, text, notFound); !why.empty())
    throw ShaderError(
        includedFrom + ":" + std::to_string(includeLine) + ": include " +
        (notFound ? "not found: \"" + relPath + "\"" : "\"" + io::printable(relPath) + "\" refused: " + why));
  const int idx = static_cast<int>(out.files.size());
  out.files.push_back(relPath);
  stack.push_back(relPath);
  out.text += "#line 1 " + std::to_string(idx) + "\n";
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    std::string inc;
    if (line.find("#version") != std::string::npos &&
        line.find("#version") == line.find_first_not_of(" \t")) {
      out.text += "\n"; // an included file's #version is dropped (keeps line numbers)
    } else if (parseInclude(line, inc)) {
      append(inc, relPath, lineNo, out, stack);
      out.text += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(idx) + "\n";
    } else {
      out.text += line + "\n";
    }
  }
  stack.pop_back();
}

std::string remapShaderLog(const std::string& log, const std::vector<std::string>& files) {
  // Mesa: "0:12(3): error: ..."  NVIDIA: "0(12) : error C1008: ..."
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\):?\s*)");
  static const std::regex nv(R"(^(\d+)\((\d+)\)\s*:?\s*)");
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    std::smatch m;
    auto name = [&](const std::string& s) {
      size_t i = static_cast<size_t>(std::stoul(s));
      return i < files.size() ? files[i] : ("<source " + s + ">");
    };
    if (std::regex_search(line, m, mesa)) {
      line = name(m[1]) + ":" + m[2].str() + ":" + m[3].str() + ": " + m.suffix().str();
    } else if (std::regex_search(line, m, nv)) {
      line = name(m[1]) + ":" + m[2].str() + ": " + m.suffix().str();
    }
    out += line + "\n";
  }
  return out;
}

} // namespace terranaut::gl
