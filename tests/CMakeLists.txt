# One GoogleTest binary per module folder (tests/<module>/*.cpp), all sharing tests/common/.
# Benchmarks (tests/bench/*.cpp, Google Benchmark) build into terranaut_benchmarks; they never run in ctest.
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

file(GLOB COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(terranaut_testing STATIC ${COMMON_SOURCES})
target_include_directories(terranaut_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(terranaut_testing PRIVATE ${TERRANAUT_WARNINGS})
target_link_libraries(terranaut_testing PUBLIC terranaut_core GTest::gtest)

foreach(module io platform gl render_graph passes planet astronaut game app tools)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(srcs)
    add_executable(test_${module} ${srcs})
    target_compile_options(test_${module} PRIVATE ${TERRANAUT_WARNINGS})
    target_link_libraries(test_${module} PRIVATE terranaut_testing GTest::gtest_main)
    gtest_discover_tests(test_${module} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
      # XDG_DATA_HOME: windowed runs autosave by default (app/save_slots.h); tests never write to $HOME.
      PROPERTIES ENVIRONMENT "TERRANAUT_BIN=$<TARGET_FILE:terranaut>"
      ENVIRONMENT_MODIFICATION "XDG_DATA_HOME=set:${CMAKE_BINARY_DIR}/test_output/xdg" TIMEOUT 600 LABELS ${module}
      DISCOVERY_TIMEOUT 60)
    # End-to-end tests run the game and the tools binaries.
    add_dependencies(test_${module} terranaut imgdiff make_astronaut contact_sheet)
  endif()
endforeach()

# The soak alone, for tools/sanitized-e2e.sh's ASan + LSan build (building all of test_app under ASan
# would double that build's time for tests the normal build already runs).
if(TERRANAUT_SANITIZE)
  add_executable(soak_sanitized ${CMAKE_CURRENT_SOURCE_DIR}/app/soak_test.cpp)
  target_compile_options(soak_sanitized PRIVATE ${TERRANAUT_WARNINGS})
  target_link_libraries(soak_sanitized PRIVATE terranaut_testing GTest::gtest_main)
endif()

file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
if(BENCH_SOURCES)
  add_executable(terranaut_benchmarks ${BENCH_SOURCES})
  target_compile_options(terranaut_benchmarks PRIVATE ${TERRANAUT_WARNINGS})
  target_include_directories(terranaut_benchmarks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(terranaut_benchmarks PRIVATE terranaut_core benchmark::benchmark benchmark::benchmark_main)
endif()

# --- astronaut: glTF loader over the broken-file corpus under ASan + UBSan (owner: astronaut) ----
file(GLOB ASTRONAUT_LOADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/astronaut/*.cpp ${CMAKE_SOURCE_DIR}/src/io/*.cpp)
add_executable(gltf_corpus_sanitized ${ASTRONAUT_LOADER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/astronaut/corpus/corpus_main.cpp)
target_include_directories(gltf_corpus_sanitized PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(gltf_corpus_sanitized PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_ENABLE_EXPERIMENTAL)
target_compile_options(gltf_corpus_sanitized PRIVATE ${TERRANAUT_WARNINGS})
terranaut_sanitize(gltf_corpus_sanitized PRIVATE)
target_link_libraries(gltf_corpus_sanitized PRIVATE TinyGLTF::TinyGLTF glm::glm PkgConfig::STB)
file(GLOB ASTRONAUT_GOOD_MODELS ${CMAKE_SOURCE_DIR}/tests/data/gltf/*.gltf)
add_test(NAME gltf_corpus_sanitized
  COMMAND gltf_corpus_sanitized ${CMAKE_SOURCE_DIR}/tests/data/gltf_broken ${ASTRONAUT_GOOD_MODELS} ${CMAKE_SOURCE_DIR}/assets/astronaut.glb
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# --- end astronaut block ----------------------------------------------------------------------------

# --- game feel: scripted playtest sessions over seeds 1-20, goal thresholds (owner: issue 16) -------
# No GL: the sessions run on the engine-free Simulation (~15 s CPU). --check fails on stuck time, spawn
# aim, astronaut screen coverage, the camera closer than 1.5 to the helmet or inside terrain, and the
# spawn camera above the cloud base.
add_test(NAME playtest_ci COMMAND playtest --seeds 1-20 --quick --check)
set_tests_properties(playtest_ci PROPERTIES TIMEOUT 300 LABELS game)
# The head-distance check can fail: fully zoomed in (2.5) is closer than a floor of 3.
add_test(NAME playtest_check_fails COMMAND playtest --seeds 1 --quick --session zoom --check --min-head-distance 3)
set_tests_properties(playtest_check_fails PROPERTIES TIMEOUT 120 LABELS game
  PASS_REGULAR_EXPRESSION "seed 1: zoom camera [0-9.]+ from the head \\(want >= 3")
# --- end game feel block -----------------------------------------------------------------------------

# The driver table of the real scenes (tools/smoke-scenes) on egl: every CLI-rendered golden scene
# (game presets, each --view, the view-model clips, the pattern) against tests/golden/.
add_test(NAME smoke_scenes_egl
         COMMAND ${CMAKE_SOURCE_DIR}/tools/smoke-scenes --backends egl --bin $<TARGET_FILE:terranaut>
                 --imgdiff $<TARGET_FILE:imgdiff>)
# COST: the longest test (~50 s) starts first, so ctest -j on a clean build (no timing data yet, CI)
# does not leave it running alone at the end.
set_tests_properties(smoke_scenes_egl PROPERTIES TIMEOUT 600 LABELS tools COST 50)

# Binding slots are named (glsl/lib/slots.glsl + src/passes/slots.h): no literal unit in src/passes/
# or a pass shader; the fixture proves the check can fail.
add_test(NAME check_slots COMMAND ${CMAKE_SOURCE_DIR}/tools/check-slots.sh)
add_test(NAME check_slots_finds_literals
         COMMAND ${CMAKE_SOURCE_DIR}/tools/check-slots.sh ${CMAKE_CURRENT_SOURCE_DIR}/data/check_slots)
set_tests_properties(check_slots PROPERTIES LABELS passes)
set_tests_properties(check_slots_finds_literals PROPERTIES LABELS passes
  PASS_REGULAR_EXPRESSION "literal_unit.cpp:[0-9]+:.*literal.comp.glsl:2:")

# glMemoryBarrier outside src/render_graph/ only with a `barrier-outside-graph:` reason; the fixture
# (a commented call, an uncommented one, a mention in a comment, a src/render_graph/ call) proves
# the check fails on exactly the uncommented call.
add_test(NAME check_barriers COMMAND ${CMAKE_SOURCE_DIR}/tools/check-barriers.sh)
add_test(NAME check_barriers_finds_uncommented
         COMMAND ${CMAKE_SOURCE_DIR}/tools/check-barriers.sh ${CMAKE_CURRENT_SOURCE_DIR}/data/check_barriers)
set_tests_properties(check_barriers PROPERTIES LABELS passes)
set_tests_properties(check_barriers_finds_uncommented PROPERTIES LABELS passes
  PASS_REGULAR_EXPRESSION "uncommented_barrier.cpp:8:"
  FAIL_REGULAR_EXPRESSION "uncommented_barrier.cpp:5:|render_graph/backend.cpp")
