# libFuzzer harnesses (configure a separate build dir with -DTERRANAUT_FUZZ=ON and clang++-14; see
# tools/fuzz.sh). Each tests/fuzz/<name>_fuzz.cpp becomes fuzz_<name>, linked against the parsers it
# needs, built with -fsanitize=fuzzer,address,undefined. ctest runs each for FUZZ_SECONDS_<name>
# seconds over its seeds (tests/fuzz/corpus/<name>/ holds seeds and every crash found, as regression
# files, plus the seed dirs seeds.txt lists for <name>); tools/fuzz.sh --seconds N runs them long.
#
# To add a harness: write <name>_fuzz.cpp, create corpus/<name>/ (at least one seed), optionally
# dict/<name>.dict, and add the sources it needs to FUZZ_CORE_SOURCES.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TERRANAUT_FUZZ needs clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 ...")
endif()
enable_testing()

# CPU-only parsers the harnesses exercise (no GL). tinygltf is compiled from its header here so
# that libFuzzer sees its coverage and ASan checks it (the game links Debian's libtinygltf.so).
file(GLOB FUZZ_ASTRONAUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/astronaut/*.cpp)
file(GLOB FUZZ_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/io/*.cpp)
set(FUZZ_CORE_SOURCES
  ${FUZZ_ASTRONAUT_SOURCES}
  ${FUZZ_IO_SOURCES}
  ${CMAKE_SOURCE_DIR}/src/platform/input_script.cpp
  ${CMAKE_SOURCE_DIR}/src/platform/key_names.cpp
  ${CMAKE_SOURCE_DIR}/src/app/options.cpp
  ${CMAKE_SOURCE_DIR}/src/app/flag_rules.cpp
  ${CMAKE_SOURCE_DIR}/src/game/save_file.cpp
  ${CMAKE_SOURCE_DIR}/src/planet/word_codec.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/tinygltf_impl.cpp)
add_library(fuzz_core STATIC ${FUZZ_CORE_SOURCES})
target_include_directories(fuzz_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(fuzz_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_ENABLE_EXPERIMENTAL GLFW_INCLUDE_NONE)
terranaut_sanitize(fuzz_core PUBLIC) # cmake/sanitizers.cmake
target_compile_options(fuzz_core PUBLIC -g PRIVATE -fsanitize=fuzzer-no-link -Wall -Wextra)
target_link_libraries(fuzz_core PUBLIC glm::glm PkgConfig::STB PkgConfig::ZSTD PkgConfig::XXHASH)

# Seconds each harness fuzzes in ctest (about 60 s in all).
set(FUZZ_SECONDS_gltf 30)
set(FUZZ_SECONDS_input_script 15)
set(FUZZ_SECONDS_options 15)
set(FUZZ_SECONDS_save_file 10)
# The seed folders come from seeds.txt (the one list, shared with tools/fuzz.sh and tools/gpu/fuzz-many.sh).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/seeds.txt seed_lines REGEX "^[A-Za-z0-9_]+ ")
foreach(line ${seed_lines})
  separate_arguments(words UNIX_COMMAND "${line}")
  list(POP_FRONT words name)
  list(TRANSFORM words PREPEND ${CMAKE_SOURCE_DIR}/)
  set(FUZZ_SEEDS_${name} ${words})
endforeach()

file(GLOB HARNESSES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${HARNESSES})
  get_filename_component(file ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${file})
  add_executable(fuzz_${name} ${src})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE fuzz_core)
  set(dict ${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
  set(dict_arg)
  if(EXISTS ${dict})
    set(dict_arg -dict=${dict})
  endif()
  if(NOT DEFINED FUZZ_SECONDS_${name})
    set(FUZZ_SECONDS_${name} 10)
  endif()
  # New inputs go to the scratch dir (first corpus argument); the committed dirs are only read.
  set(scratch ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
  add_test(NAME fuzz_${name}_setup COMMAND ${CMAKE_COMMAND} -E make_directory ${scratch} ${CMAKE_BINARY_DIR}/fuzz-artifacts)
  set_tests_properties(fuzz_${name}_setup PROPERTIES FIXTURES_SETUP fuzz_${name}_dirs)
  # -timeout / -rss_limit_mb / -malloc_limit_mb: a slow input, a big RSS or one huge allocation is a
  # finding (the budgets are 1 s and 512 MB unsanitized; ASan and the instrumentation need headroom).
  add_test(NAME fuzz_${name}
    COMMAND fuzz_${name} -seed=1 -max_total_time=${FUZZ_SECONDS_${name}} -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=768
            -print_final_stats=1 -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz-artifacts/${name}- ${dict_arg}
            ${scratch} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${FUZZ_SEEDS_${name}}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(fuzz_${name} PROPERTIES FIXTURES_REQUIRED fuzz_${name}_dirs LABELS fuzz
    TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
