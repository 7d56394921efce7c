// Shader source loader over glsl/: resolves `#include "lib/x.glsl"` (once per compiled shader; only
// files below the root: no `../`, absolute paths or links out, reported as file:line),
// injects defines after #version, and keeps a source-string table so driver errors can be
// reported as the original file:line (both Mesa "0:12(3)" and NVIDIA "0(12)" log formats).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace terranaut::gl {

struct ShaderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ShaderSource {
  std::string text;               // what goes to glShaderSource
  std::vector<std::string> files; // files[i] = path (relative to the root) of source string i
};

class ShaderLoader {
public:
  explicit ShaderLoader(std::filesystem::path root); // throws ShaderError when root is unreadable
  // defines: "NAME" or "NAME VALUE"; each becomes `#define NAME VALUE` right after #version.
  ShaderSource load(const std::string& relPath, const std::vector<std::string>& defines = {}) const;
  const std::filesystem::path& root() const { return root_; }

private:
  void append(const std::string& relPath, const std::string& includedFrom, int includeLine, ShaderSource& out,
              std::vector<std::string>& stack) const;
  // Reads relPath below the root into out; the problem (notFound: the file does not exist) or empty.
  std::string read(const std::string& relPath, std::string& out, bool& notFound) const;
  std::filesystem::path root_;
  std::filesystem::path realRoot_; // root_ with links resolved: includes must stay below it
};

// Rewrites "<src>:<line>(<col>)" and "<src>(<line>)" prefixes in a driver log to "<file>:<line>".
std::string remapShaderLog(const std::string& log, const std::vector<std::string>& files);

} // namespace terranaut::gl
