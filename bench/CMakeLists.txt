# Benchmarks (Google Benchmark). Both executables force llvmpipe themselves (setenv with
# overwrite = 0 in main), so a caller's explicit GALLIUM_DRIVER still wins.

# Whole-process cold renders: spawns the real `eclat render`, so it must be built first.
add_executable(eclat_bench_cold cold_render_bench.cpp)
target_link_libraries(eclat_bench_cold PRIVATE eclat_render benchmark::benchmark)
target_compile_definitions(eclat_bench_cold PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    ECLAT_BINARY="$<TARGET_FILE:eclat>")
add_dependencies(eclat_bench_cold eclat)
eclat_warnings(eclat_bench_cold)

# Steady-state frames in one process: the engine's Renderer and a plain-GL baseline drawing
# the same image with the same shaders, so their ratio is the engine's per-frame overhead.
add_executable(eclat_bench_frame frame_bench.cpp baseline_gl.cpp gltf_load_bench.cpp maps_bench.cpp pipeline_bench.cpp)
# OpenImageIO directly too: gltf_load_bench times its decode against ours.
target_link_libraries(eclat_bench_frame PRIVATE eclat_render PkgConfig::OIIO benchmark::benchmark)
target_compile_definitions(eclat_bench_frame PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     ECLAT_BINARY="$<TARGET_FILE:eclat>")
eclat_warnings(eclat_bench_frame)

# The pass-graph compiler alone (no GL): parse + compile + alias plan of a generated 50-pass graph.
add_executable(eclat_bench_graph graph_compile_bench.cpp)
target_link_libraries(eclat_bench_graph PRIVATE eclat_graph benchmark::benchmark)
eclat_warnings(eclat_bench_graph)

# glTF animation (issue 11): crowd evaluation per character on one core, skinned vs rest frame.
add_executable(eclat_bench_animation animation_bench.cpp)
target_link_libraries(eclat_bench_animation PRIVATE eclat_render benchmark::benchmark)
target_compile_definitions(eclat_bench_animation PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eclat_warnings(eclat_bench_animation)
# `eclat check` in process (no GL): scene load in check mode + pipeline compile of showcase.json.
add_executable(eclat_bench_check check_bench.cpp)
target_link_libraries(eclat_bench_check PRIVATE eclat_scene eclat_graph benchmark::benchmark)
target_compile_definitions(eclat_bench_check PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eclat_warnings(eclat_bench_check)
# Live reload: save-to-new-frame latency and memory over 1000 reloads, through the viewer's own
# reload code (apps/cli_support/live_scene.cpp, in eclat_cli_support) on a headless context.
add_executable(eclat_bench_reload reload_bench.cpp)
target_link_libraries(eclat_bench_reload PRIVATE eclat_cli_support eclat_render benchmark::benchmark)
target_compile_definitions(eclat_bench_reload PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eclat_warnings(eclat_bench_reload)
# Scale (issue 15 item 4): transform + cull + draw list per entity at 10k/100k/1M (no GL), and
# the generated 100k-rock field (bench/scenes/gen_rocks.py, written into the build folder on
# first use) rendered with the draw-list stages on and off, its load time and memory.
add_executable(eclat_bench_scale scale_bench.cpp)
target_link_libraries(eclat_bench_scale PRIVATE eclat_render benchmark::benchmark)
target_compile_definitions(eclat_bench_scale PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     ECLAT_BINARY_DIR="${PROJECT_BINARY_DIR}")
eclat_warnings(eclat_bench_scale)
# Multi-draw indirect on llvmpipe (issue 15 item 4): N distinct meshes in one buffer drawn as N
# glDrawElementsBaseVertex or one glMultiDrawElementsIndirect, at 1280×720 and 8×8 (plain GL);
# and the draw calls per frame of real scenes, which says where that could matter.
add_executable(eclat_bench_mdi mdi_bench.cpp)
target_link_libraries(eclat_bench_mdi PRIVATE eclat_render benchmark::benchmark)
target_compile_definitions(eclat_bench_mdi PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eclat_warnings(eclat_bench_mdi)
# Mip chains (issue 15 item 2): build_mip_chain of a 2048² RGBA8 image against its generic reference.
add_executable(eclat_bench_mipmap mipmap_bench.cpp)
target_link_libraries(eclat_bench_mipmap PRIVATE eclat_assets benchmark::benchmark)
eclat_warnings(eclat_bench_mipmap)
# A snapshot's golden comparison (issue 14): a 1280×720 render against its PNG golden, decoded
# row by row as compare_rgba8 does it, and decoded whole as it did before; and a 2048² PNG
# texture's decode and unfilter (png_decode_bench.cpp).
add_executable(eclat_bench_golden golden_compare_bench.cpp png_decode_bench.cpp)
target_link_libraries(eclat_bench_golden PRIVATE eclat_assets benchmark::benchmark)
target_compile_definitions(eclat_bench_golden PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eclat_warnings(eclat_bench_golden)
