# Terranaut: top-level build. Every module under src/ is globbed into one core library so that
# adding a file never means editing this file; tests/<module>/ become one test binary each.
cmake_minimum_required(VERSION 3.25)
project(terranaut LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
option(TERRANAUT_WERROR "Treat warnings as errors (CI)" OFF)
option(TERRANAUT_TESTS "Build tests and benchmarks" ON)
# Everything (game, tools, tests) under AddressSanitizer + UndefinedBehaviorSanitizer, in a build dir of
# its own: tools/sanitized-e2e.sh configures build-asan/ with it and runs the game's scripted sessions.
option(TERRANAUT_SANITIZE "Build with -fsanitize=address,undefined (see tools/sanitized-e2e.sh)" OFF)
include(cmake/sanitizers.cmake)
if(TERRANAUT_SANITIZE)
  # -Wno-maybe-uninitialized: GCC 12 reports false positives inside libstdc++ (std::regex's
  # std::function) once ASan instruments it; the normal build keeps the warning.
  add_compile_options(${TERRANAUT_SANITIZER_FLAGS} -Wno-maybe-uninitialized)
  add_link_options(${TERRANAUT_SANITIZER_FLAGS})
endif()

# ccache when the machine has it (developer machines); a bare machine builds without it.
find_program(TERRANAUT_CCACHE ccache)
if(TERRANAUT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${TERRANAUT_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${TERRANAUT_CCACHE})
endif()

# Absolute source/build paths live in one generated header, not in every compile line, so the
# command lines (and ccache keys) are the same in every checkout.
configure_file(${CMAKE_SOURCE_DIR}/src/terranaut_paths.h.in ${CMAKE_BINARY_DIR}/generated/terranaut_paths.h @ONLY)

find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Saves and undo: zstd compression, xxHash checksums (game/save_file.h, planet/word_codec.h).
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

# Fuzz build: a separate build dir configured with clang++-14 and -DTERRANAUT_FUZZ=ON builds only the
# libFuzzer harnesses (tests/fuzz/CMakeLists.txt; tools/fuzz.sh drives it), none of the game.
option(TERRANAUT_FUZZ "Build only the libFuzzer harnesses (needs clang++-14)" OFF)
if(TERRANAUT_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

# --- glad 2: GL 4.6 core loader generated into the build tree (offline, reproducible) -------------
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
set(GLAD_EXTENSIONS
    GL_ARB_gl_spirv,GL_ARB_texture_filter_anisotropic,GL_EXT_texture_filter_anisotropic,GL_ARB_polygon_offset_clamp,GL_ARB_indirect_parameters,GL_KHR_debug,GL_ARB_shader_draw_parameters,GL_NV_mesh_shader,GL_ARB_bindless_texture)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND glad --quiet --api gl:core=4.6 --extensions ${GLAD_EXTENSIONS} --out-path ${GLAD_DIR} --reproducible c
  COMMENT "Generating glad 2 GL 4.6 core loader"
  VERBATIM)
add_library(glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(glad SYSTEM PUBLIC ${GLAD_DIR}/include)
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- Dear ImGui backends (shipped as sources by libimgui-dev) over glad -------------------------
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(imgui_backends STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_compile_definitions(imgui_backends PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(imgui_backends PRIVATE -include glad/gl.h -w)
target_include_directories(imgui_backends SYSTEM PUBLIC /usr/include/imgui /usr/include/imgui/backends)
target_link_libraries(imgui_backends PUBLIC glad glfw PkgConfig::IMGUI)

# --- warnings --------------------------------------------------------------------------------------
set(TERRANAUT_WARNINGS -Wall -Wextra)
if(TERRANAUT_WERROR)
  list(APPEND TERRANAUT_WARNINGS -Werror)
endif()

# --- core library: everything under src/ except the program entry point --------------------------
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(terranaut_core STATIC ${CORE_SOURCES})
target_include_directories(terranaut_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_compile_options(terranaut_core PRIVATE ${TERRANAUT_WARNINGS} -ffp-contract=off)
# -ffp-contract=off: no fused multiply-adds, so seeded generation gives the same bytes on every machine.
target_compile_definitions(terranaut_core PUBLIC
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_ENABLE_EXPERIMENTAL GLFW_INCLUDE_NONE)
target_link_libraries(terranaut_core PUBLIC glad glm::glm glfw PkgConfig::EGL imgui_backends TinyGLTF::TinyGLTF PkgConfig::STB
  PkgConfig::ZSTD PkgConfig::XXHASH ${CMAKE_DL_LIBS})

# Build version for recordings' headers: git describe, refreshed every build (cmake/build_version.cmake).
add_custom_target(terranaut_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/terranaut_version.h
          -P ${CMAKE_SOURCE_DIR}/cmake/build_version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/terranaut_version.h)
add_dependencies(terranaut_core terranaut_version)

add_executable(terranaut ${CMAKE_SOURCE_DIR}/src/app/main.cpp)
target_compile_options(terranaut PRIVATE ${TERRANAUT_WARNINGS})
target_link_libraries(terranaut PRIVATE terranaut_core)

# --- tools -----------------------------------------------------------------------------------------
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*/main.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  file(GLOB extra CONFIGURE_DEPENDS ${dir}/*.cpp)
  add_executable(${name} ${extra})
  target_compile_options(${name} PRIVATE ${TERRANAUT_WARNINGS})
  target_link_libraries(${name} PRIVATE terranaut_core)
endforeach()

if(TERRANAUT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
