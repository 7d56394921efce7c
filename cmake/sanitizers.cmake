# ASan + UBSan flags, named once for every sanitized build: the whole TERRANAUT_SANITIZE build
# (build-asan/, tools/sanitized-e2e.sh), gltf_corpus_sanitized (tests/CMakeLists.txt) and the libFuzzer
# harnesses (tests/fuzz/CMakeLists.txt, which adds -fsanitize=fuzzer itself). Any report aborts the
# run (-fno-sanitize-recover=all); frame pointers keep the reports' stacks whole.
set(TERRANAUT_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# terranaut_sanitize(TARGET SCOPE): compile and link TARGET with the flags above (SCOPE: PRIVATE/PUBLIC).
function(terranaut_sanitize target scope)
  target_compile_options(${target} ${scope} ${TERRANAUT_SANITIZER_FLAGS})
  target_link_options(${target} ${scope} ${TERRANAUT_SANITIZER_FLAGS})
endfunction()
