// The shader #include sandbox (issue 17): an include that resolves outside the shader root (`../`,
// an absolute path, a link pointing out) or names a FIFO is refused with includer:line, and nothing
// outside the root is read. Links that stay inside the root still work. GL-free.
#include "common/test_paths.h"
#include "gl/shader_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>

using namespace terranaut;
namespace tt = terranaut::testing;
namespace fs = std::filesystem;

namespace {
// <out>/shader_sandbox/<test>/{root/..., outside.glsl}: a fresh tree per test, one folder per test
// because ctest runs the tests of this file as parallel processes.
struct Tree {
  fs::path base =
      tt::outputDir() / "shader_sandbox" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::path root = base / "root";
  Tree() {
    fs::remove_all(base);
    fs::create_directories(root / "inc");
    write(base / "outside.glsl", "const int SECRET_OUTSIDE = 1;\n");
    write(root / "inc/ok.glsl", "const int OK_VALUE = 2;\n");
  }
  static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  // A main shader whose line 3 includes `inc`.
  void mainIncluding(const std::string& inc) const {
    write(root / "main.comp.glsl",
          "#version 450 core\n// line 2\n#include \"" + inc + "\"\nvoid main() {}\n");
  }
  std::string loadError() const {
    try {
      gl::ShaderLoader(root).load("main.comp.glsl");
    } catch (const gl::ShaderError& e) {
      return e.what();
    }
    return "";
  }
};
} // namespace

TEST(ShaderSandbox, DotDotIncludeIsRefusedWithFileAndLine) {
  Tree t;
  t.mainIncluding("../outside.glsl");
  const std::string e = t.loadError();
  EXPECT_NE(e.find("main.comp.glsl:3: include \"../outside.glsl\" refused: '..' leaves the shader directory"),
            std::string::npos)
      << e;
  // Also deeper, and hidden behind a real directory: inc/../../outside.glsl.
  t.mainIncluding("inc/../../outside.glsl");
  EXPECT_NE(t.loadError().find("main.comp.glsl:3: include"), std::string::npos);
  t.mainIncluding("../../../../../../../etc/passwd");
  EXPECT_NE(t.loadError().find("refused"), std::string::npos);
}

TEST(ShaderSandbox, AbsoluteIncludeIsRefused) {
  Tree t;
  t.mainIncluding((t.base / "outside.glsl").string());
  const std::string e = t.loadError();
  EXPECT_NE(e.find("main.comp.glsl:3: include"), std::string::npos) << e;
  EXPECT_NE(e.find("absolute path"), std::string::npos) << e;
  t.mainIncluding("/etc/passwd");
  EXPECT_NE(t.loadError().find("absolute path"), std::string::npos);
}

TEST(ShaderSandbox, LinkOutOfTheRootIsRefused) {
  Tree t;
  fs::create_symlink(t.base / "outside.glsl", t.root / "inc/link_out.glsl");
  fs::create_directory_symlink(t.base, t.root / "dir_out");
  t.mainIncluding("inc/link_out.glsl");
  std::string e = t.loadError();
  EXPECT_NE(e.find("main.comp.glsl:3: include \"inc/link_out.glsl\" refused: links to"), std::string::npos)
      << e;
  EXPECT_NE(e.find("outside the shader directory"), std::string::npos) << e;
  t.mainIncluding("dir_out/outside.glsl");
  e = t.loadError();
  EXPECT_NE(e.find("refused: links to"), std::string::npos) << e;
}

TEST(ShaderSandbox, IncludeDeepInTheChainNamesItsOwnFileAndLine) {
  Tree t;
  Tree::write(t.root / "inc/middle.glsl", "// first\n// second\n\n#include \"../outside.glsl\"\n");
  t.mainIncluding("inc/middle.glsl");
  const std::string e = t.loadError();
  EXPECT_NE(e.find("inc/middle.glsl:4: include \"../outside.glsl\" refused"), std::string::npos) << e;
}

TEST(ShaderSandbox, FifoIncludeIsRefusedWithoutBlocking) {
  Tree t;
  ASSERT_EQ(::mkfifo((t.root / "inc/pipe.glsl").c_str(), 0600), 0);
  t.mainIncluding("inc/pipe.glsl");
  const std::string e = t.loadError(); // used to block forever in the open
  EXPECT_NE(e.find("main.comp.glsl:3: include \"inc/pipe.glsl\" refused: is a FIFO"), std::string::npos) << e;
}

TEST(ShaderSandbox, IncludesInsideTheRootStillResolve) {
  Tree t;
  fs::create_symlink("ok.glsl", t.root / "inc/link_in.glsl"); // a link that stays inside is fine
  t.mainIncluding("inc/link_in.glsl");
  const gl::ShaderSource src = gl::ShaderLoader(t.root).load("main.comp.glsl");
  EXPECT_NE(src.text.find("OK_VALUE"), std::string::npos) << src.text;
  EXPECT_EQ(src.text.find("SECRET_OUTSIDE"), std::string::npos);
  // The root itself reached through a link is still its own root.
  fs::create_directory_symlink(t.root, t.base / "root_link");
  t.mainIncluding("inc/ok.glsl");
  EXPECT_NE(gl::ShaderLoader(t.base / "root_link").load("main.comp.glsl").text.find("OK_VALUE"),
            std::string::npos);
}

TEST(ShaderSandbox, TopLevelShaderOutsideTheRootIsRefused) {
  Tree t;
  EXPECT_THROW(gl::ShaderLoader(t.root).load("../outside.glsl"), gl::ShaderError);
  fs::create_symlink(t.base / "outside.glsl", t.root / "top_out.comp.glsl");
  try {
    gl::ShaderLoader(t.root).load("top_out.comp.glsl");
    FAIL() << "a top-level shader linking out of the root was read";
  } catch (const gl::ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find("top_out.comp.glsl: links to"), std::string::npos) << e.what();
  }
}
