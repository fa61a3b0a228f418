# Fuzzing the two readers of untrusted files: the glTF loader and the pipeline parser + graph
# compiler (fuzz/README.md).
#
# eclat_fuzz_replay is built in every configuration, with any compiler: it runs both harnesses
# over the committed corpora and the repository's bad-input files, so every input a fuzzer ever
# broke stays a CTest test. The libFuzzer binaries (eclat_fuzz_gltf, eclat_fuzz_pipeline) need
# ECLAT_BUILD_FUZZ=ON, Clang and instrumented libraries, in a build folder of their own:
#
#   CC=clang-16 CXX=clang++-16 cmake -S . -B build-fuzz -DECLAT_BUILD_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug \
#     -DECLAT_BUILD_TESTS=OFF -DECLAT_BUILD_BENCH=OFF \
#     "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1"
#   cmake --build build-fuzz --target eclat_fuzz_gltf eclat_fuzz_pipeline

add_executable(eclat_fuzz_replay replay_main.cpp gltf_fuzz.cpp pipeline_fuzz.cpp scene_fuzz.cpp)
target_link_libraries(eclat_fuzz_replay PRIVATE eclat_scene eclat_assets eclat_graph)
eclat_warnings(eclat_fuzz_replay)
set(eclat_fuzz_definitions ECLAT_FUZZ_PIPELINE_PARTS="${PROJECT_SOURCE_DIR}/scenes/pipelines/parts")
target_compile_definitions(eclat_fuzz_replay PRIVATE ${eclat_fuzz_definitions})

if(ECLAT_BUILD_TESTS)
  add_test(NAME fuzz.replay_gltf
           COMMAND eclat_fuzz_replay gltf "${CMAKE_CURRENT_SOURCE_DIR}/corpus/gltf" "${PROJECT_SOURCE_DIR}/tests/data/gltf-bad"
                   "${PROJECT_SOURCE_DIR}/tests/data/animation")
  add_test(NAME fuzz.replay_pipeline
           COMMAND eclat_fuzz_replay pipeline "${CMAKE_CURRENT_SOURCE_DIR}/corpus/pipeline"
                   "${PROJECT_SOURCE_DIR}/scenes/pipelines" "${PROJECT_SOURCE_DIR}/tests/data/pipelines")
  add_test(NAME fuzz.replay_scene
           COMMAND eclat_fuzz_replay scene "${CMAKE_CURRENT_SOURCE_DIR}/corpus/scene" "${PROJECT_SOURCE_DIR}/tests/data/bad-scenes"
                   "${PROJECT_SOURCE_DIR}/tests/data/compose" "${PROJECT_SOURCE_DIR}/tests/data/schema-corpus")
  set_tests_properties(fuzz.replay_gltf fuzz.replay_pipeline fuzz.replay_scene PROPERTIES TIMEOUT 300)
endif()

if(NOT ECLAT_BUILD_FUZZ)
  return()
endif()

# Clang 16 at least: the engine constructs aggregates with parentheses (C++20's P0960, e.g.
# World::emplace_or_replace<WorldTransform>(e, matrix) in engine/core/transform.cpp), which
# Clang implements from 16 on (Debian 12: apt-get install clang-16 libclang-rt-16-dev).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR CMAKE_CXX_COMPILER_VERSION VERSION_LESS 16)
  message(FATAL_ERROR "ECLAT_BUILD_FUZZ needs Clang 16 or later (libFuzzer; C++20 parenthesized aggregate "
                      "initialization); configure a separate build folder with CC=clang-16 CXX=clang++-16 as "
                      "fuzz/README.md shows")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(FATAL_ERROR "ECLAT_BUILD_FUZZ: the engine libraries must be instrumented too; configure with "
                      "\"-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1\" "
                      "(fuzz/README.md)")
endif()

foreach(name gltf pipeline scene)
  add_executable(eclat_fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(eclat_fuzz_${name} PRIVATE eclat_scene eclat_assets eclat_graph)
  target_compile_definitions(eclat_fuzz_${name} PRIVATE ECLAT_LIBFUZZER ${eclat_fuzz_definitions})
  target_link_options(eclat_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  eclat_warnings(eclat_fuzz_${name})
endforeach()
