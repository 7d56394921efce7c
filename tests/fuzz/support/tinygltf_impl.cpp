// tinygltf's implementation compiled into the fuzz build (instrumented for coverage and ASan); the
// game itself links Debian's libtinygltf.so built from the same header. stb_image comes from libstb.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
