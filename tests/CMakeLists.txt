include(GoogleTest)

# Every test that renders forces llvmpipe so results never depend on the machine's GPU.
set(ECLAT_TEST_ENV "GALLIUM_DRIVER=llvmpipe;LIBGL_ALWAYS_SOFTWARE=1;MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-cache")

# Unit tests: no GL context needed.
file(GLOB unit_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(eclat_unit_tests ${unit_sources})
# OpenImageIO directly too: the image tests write their inputs with it and use it as the reference.
target_link_libraries(eclat_unit_tests PRIVATE eclat_render_frame eclat_scene eclat_graph PkgConfig::OIIO GTest::gtest_main)
target_compile_definitions(eclat_unit_tests PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eclat_warnings(eclat_unit_tests)
gtest_discover_tests(eclat_unit_tests TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt")
  add_subdirectory(render)
endif()

# Snapshot tests: every scene under scenes/ against its reviewed golden (eclat snapshot is the
# same command users run on their own scenes).
add_test(NAME snapshot.scenes
         COMMAND eclat snapshot "${PROJECT_SOURCE_DIR}/scenes" --goldens "${CMAKE_CURRENT_SOURCE_DIR}/snapshots"
                 --out "${CMAKE_BINARY_DIR}/snapshot-out")
set_tests_properties(snapshot.scenes PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 600)

# Windowed mode under Xvfb: `eclat view` read back after one frame equals the headless render.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME window.view_matches_headless
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/window/view_matches_headless.sh" $<TARGET_FILE:eclat>
                   "${PROJECT_SOURCE_DIR}/scenes/lab/phong.json" "${CMAKE_BINARY_DIR}/window-test")
  set_tests_properties(window.view_matches_headless PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 120)
  # glTF animation in the viewer: --frames N advances 1/60 s per frame from --time (issue 11).
  add_test(NAME window.view_animation_steps
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/window/view_animation.sh" $<TARGET_FILE:eclat>
                   "${CMAKE_CURRENT_SOURCE_DIR}/data/animation/turn_scene.json" "${CMAKE_BINARY_DIR}/window-animation-test")
  set_tests_properties(window.view_animation_steps PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 120)
else()
  message(WARNING "xvfb-run not found: the windowed test is not registered (scripts/install-deps.sh installs it)")
endif()

# Bad input through the CLI: exit code 2, file and place in a one-line error, no output file.
add_test(NAME cli.bad_input
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh" $<TARGET_FILE:eclat>
                 "${CMAKE_CURRENT_SOURCE_DIR}/data/bad-scenes" "${CMAKE_BINARY_DIR}/bad-input-out")
set_tests_properties(cli.bad_input PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300)

# Reviewed goldens of real glTF samples (skipped when ../shared/gltf-samples is absent).
add_test(NAME snapshot.gltf_samples
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/snapshot_gltf_samples.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/snapshot-out/gltf-samples")
set_tests_properties(snapshot.gltf_samples PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 600 SKIP_RETURN_CODE 77)
# Animated samples posed at chosen times against reviewed goldens (tests/snapshots/animation).
add_test(NAME snapshot.animation
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/snapshot_animation.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/snapshot-out/animation")
set_tests_properties(snapshot.animation PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 600 SKIP_RETURN_CODE 77)

# eclat render --frames N --timings: the last frame is the image, and the frame-time line.
add_test(NAME cli.render_frames
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/render_frames.sh" $<TARGET_FILE:eclat>
                 "${PROJECT_SOURCE_DIR}/scenes/lab/phong.json" "${CMAKE_BINARY_DIR}/render-frames-out")
set_tests_properties(cli.render_frames PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 120)

add_test(NAME cli.contact_sheet
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/contact_sheet.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/contact-sheet-out")
set_tests_properties(cli.contact_sheet PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300)

# The deferred pipeline against the same reviewed goldens: forward and deferred must agree
# (tests/render/forward_deferred_test.cpp holds the tighter per-pixel bar).
add_test(NAME snapshot.scenes_deferred
         COMMAND eclat snapshot "${PROJECT_SOURCE_DIR}/scenes" --goldens "${CMAKE_CURRENT_SOURCE_DIR}/snapshots"
                 --pipeline "${PROJECT_SOURCE_DIR}/scenes/pipelines/deferred.json" --out "${CMAKE_BINARY_DIR}/snapshot-out-deferred")
set_tests_properties(snapshot.scenes_deferred PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 600)
add_test(NAME snapshot.gltf_samples_deferred
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/snapshot_gltf_samples.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/snapshot-out-deferred/gltf-samples" --pipeline "${PROJECT_SOURCE_DIR}/scenes/pipelines/deferred.json")
set_tests_properties(snapshot.gltf_samples_deferred PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 600 SKIP_RETURN_CODE 77)

# FXAA changes edges, so it has goldens of its own; forward and deferred FXAA share them.
foreach(variant forward-fxaa deferred-fxaa)
  add_test(NAME snapshot.${variant}
           COMMAND eclat snapshot "${PROJECT_SOURCE_DIR}/scenes/showcase.json" "${PROJECT_SOURCE_DIR}/scenes/lab/shadows.json"
                   --goldens "${CMAKE_CURRENT_SOURCE_DIR}/snapshots/fxaa" --tolerance "${CMAKE_CURRENT_SOURCE_DIR}/snapshots/tolerance.json"
                   --pipeline "${PROJECT_SOURCE_DIR}/scenes/pipelines/${variant}.json" --out "${CMAKE_BINARY_DIR}/snapshot-out-${variant}")
  set_tests_properties(snapshot.${variant} PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300)
endforeach()

# Graph-only rules through the CLI: `eclat graph` and `eclat render` refuse each broken pipeline
# with the same one-line error (the compiler's), exit 2, and no image.
add_test(NAME cli.graph_rules
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/graph_rules.sh" $<TARGET_FILE:eclat>
                 "${CMAKE_CURRENT_SOURCE_DIR}/data/bad-pipelines" "${PROJECT_SOURCE_DIR}/scenes/lab/phong.json"
                 "${CMAKE_BINARY_DIR}/graph-rules-out")
set_tests_properties(cli.graph_rules PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300)

# The layering check every build runs (cmake/check_layers.cmake), on fixture trees: it must refuse
# each bad include (upward, sideways, through "../", between a nested layer and its parent, a
# mutual pair, a three-file cycle) with its file:line and rule, and pass a well-layered tree.
set(layer_fixtures "${CMAKE_CURRENT_SOURCE_DIR}/data/layer-check")
foreach(fixture bad good)
  set(expected "")
  if(fixture STREQUAL "bad")
    set(expected "-DEXPECTED=${layer_fixtures}/bad/expected-errors.txt")
  endif()
  add_test(NAME build.layer_check_${fixture}
           COMMAND "${CMAKE_COMMAND}" "-DCHECKER=${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake"
                   "-DFIXTURE=${layer_fixtures}/${fixture}" "-DFIXTURE_NAME=${fixture}" "-DLAYERS=${layer_fixtures}/layers.txt"
                   ${expected} "-DWORK=${CMAKE_CURRENT_BINARY_DIR}" -P "${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers_test.cmake")
endforeach()

# Scene composition through the CLI: includes, prefabs and overrides render as the hand-written
# scene, --camera, and `eclat check` (every error, one line each, exit codes).
add_test(NAME cli.compose
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/compose.sh" $<TARGET_FILE:eclat> "${CMAKE_CURRENT_SOURCE_DIR}/data/compose"
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/compose-out")
set_tests_properties(cli.compose PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300)

# Every shipped scene and pipeline validates against scenes/schema/ (python3-jsonschema), and
# the loader agrees with the schema on tests/data/schema-corpus. Skipped without jsonschema.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME schema.validate
           COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_schemas.py" $<TARGET_FILE:eclat>
                   "${PROJECT_SOURCE_DIR}")
  set_tests_properties(schema.validate PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
# Issue 10's CLI options: --size WIDTH keeps the camera's aspect, --tonemap/--exposure/--no-shadows.
add_test(NAME cli.display_options
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/display_options.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/display-options-out")
set_tests_properties(cli.display_options PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300)
# Path confinement (docs/security.md): every escape kind for every path a glTF, scene or pass
# graph names is refused with exit 2, and an strace audit proves the outside file is never
# opened. Skipped (77) without strace.
add_test(NAME cli.confine
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/confine.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/confine-test")
set_tests_properties(cli.confine PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 600 SKIP_RETURN_CODE 77)

# --limits FILE (docs/limits.md): a lowered limit refuses with its name and value, raised it
# passes, a bad limits file is refused with its pointer.
add_test(NAME cli.limits
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/limits.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/limits-test")
set_tests_properties(cli.limits PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300)
# The file watcher behind live reload (platform layer, no GL): save styles, bursts, other files.
add_executable(eclat_platform_tests platform/file_watcher_test.cpp)
target_link_libraries(eclat_platform_tests PRIVATE eclat_platform GTest::gtest_main)
eclat_warnings(eclat_platform_tests)
gtest_discover_tests(eclat_platform_tests TEST_PREFIX "platform." DISCOVERY_TIMEOUT 60)

# Live reload in a running `eclat view` under Xvfb, driven by --screenshot-on-signal: a colour
# edit, a bad edit, a fix saved by rename, a broken and restored shader (the script says more).
if(XVFB_RUN)
  add_test(NAME window.view_live_reload
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/window/view_live_reload.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                   "${CMAKE_BINARY_DIR}/live-reload-test")
  set_tests_properties(window.view_live_reload PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300)
endif()
# A pass-graph edit in a running `eclat view` whose scene freed its CPU copies: the new renderer
# takes the old one's upload, and the last frame equals `eclat render` of the edited files.
if(XVFB_RUN)
  add_test(NAME window.view_pass_graph_edit
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/window/view_pass_graph_edit.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                   "${CMAKE_BINARY_DIR}/view-pass-graph-edit-test")
  set_tests_properties(window.view_pass_graph_edit PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 180)
endif()
# eclat snapshot as a CI runner (issue 14): statuses, exit codes, suites, JUnit, shards, -j;
# and its HTML report opened in headless Chromium (skipped without chromium).
add_test(NAME cli.snapshot_runner
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/snapshot_runner.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/snapshot-runner-out")
set_tests_properties(cli.snapshot_runner PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 900 SKIP_RETURN_CODE 77)
add_test(NAME cli.snapshot_report
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/snapshot_report.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/snapshot-report-out")
set_tests_properties(cli.snapshot_report PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)
# The loader's verdicts against Khronos' glTF-Validator on tests/data/gltf-corpus (issue 10 item 7;
# docs/gltf.md "Agreement with Khronos' glTF-Validator"). The validator's reports are committed,
# so only the live re-check needs npm (skipped without it).
if(Python3_Interpreter_FOUND)
  add_test(NAME gltf.validator_agreement
           COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/gltf/validator_agreement.py" $<TARGET_FILE:eclat>
                   "${CMAKE_CURRENT_SOURCE_DIR}/data/gltf-corpus" "${PROJECT_SOURCE_DIR}/docs/gltf.md")
  set_tests_properties(gltf.validator_agreement PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 900)
  add_test(NAME gltf.corpus_current
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/gltf/corpus_current.sh" "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/gltf-corpus-out")
  set_tests_properties(gltf.corpus_current PROPERTIES TIMEOUT 120)
endif()
add_test(NAME gltf.validator_reports_current
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/gltf/validator_reports_current.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(gltf.validator_reports_current PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# OpenImageIO as a module (issue 15): eclat does not link it, the hot path works without it, what
# needs it names the module path when it is missing, and TIFF/EXR go through it.
add_test(NAME cli.oiio_module
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/oiio_module.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/oiio-module-out")
set_tests_properties(cli.oiio_module PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 120)
# The snapshot runner's scene cache (apps/eclat/snapshot/scene_cache.cpp, compiled in): hits,
# the bound, release() of a file no pending case draws (issue 16's long-run memory).
add_executable(eclat_snapshot_unit_tests snapshot/scene_cache_test.cpp "${PROJECT_SOURCE_DIR}/apps/eclat/snapshot/scene_cache.cpp")
target_include_directories(eclat_snapshot_unit_tests PRIVATE "${PROJECT_SOURCE_DIR}/apps/eclat")
target_link_libraries(eclat_snapshot_unit_tests PRIVATE eclat_scene GTest::gtest_main)
eclat_warnings(eclat_snapshot_unit_tests)
gtest_discover_tests(eclat_snapshot_unit_tests TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60)
# Snapshot crash isolation (issue 14): a case whose worker dies of SIGSEGV or SIGABRT is ERROR
# with the signal, every other case still runs and reports, exit 1; with -j 2 and with -j 1
# (which forks its one worker too). The crash comes from a test-only LD_PRELOAD library
# (cli/crash_on_open.cpp) that kills the process opening a file named crash-segv/crash-abort.
add_library(eclat_test_crash_on_open SHARED cli/crash_on_open.cpp)
target_link_libraries(eclat_test_crash_on_open PRIVATE ${CMAKE_DL_LIBS})
eclat_warnings(eclat_test_crash_on_open)
add_test(NAME cli.snapshot_crash
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/snapshot_crash.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 $<TARGET_FILE:eclat_test_crash_on_open> "${CMAKE_BINARY_DIR}/snapshot-crash-out")
set_tests_properties(cli.snapshot_crash PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)

# The editor's document model (issue 13, no GL): JSON Patch on the scene text, undo/redo,
# format-keeping atomic saves, scripts and the command layer (tests/editor/core/).
file(GLOB editor_core_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/editor/core/*.cpp")
add_executable(eclat_editor_core_tests ${editor_core_test_sources})
target_link_libraries(eclat_editor_core_tests PRIVATE eclat_editor_core GTest::gtest_main)
target_compile_definitions(eclat_editor_core_tests PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eclat_warnings(eclat_editor_core_tests)
gtest_discover_tests(eclat_editor_core_tests TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60)
# The editor's world updated in place (issue 13 item 1, no GL): scene/scene_patch.hpp driven by
# the editor's patches, undo and redo, compared with a full load (tests/editor/world/).
file(GLOB editor_world_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/editor/world/*.cpp")
add_executable(eclat_editor_world_tests ${editor_world_test_sources})
target_link_libraries(eclat_editor_world_tests PRIVATE eclat_editor_core eclat_scene GTest::gtest_main)
target_compile_definitions(eclat_editor_world_tests PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eclat_warnings(eclat_editor_world_tests)
gtest_discover_tests(eclat_editor_world_tests TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60)

# eclat graph --editor: the editor's picking and outline passes in the printed plan (issue 13).
add_test(NAME cli.graph_editor
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/graph_editor.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}/scenes/pipelines")
# eclat-editor under Xvfb (issue 13): scripted runs, screenshots cut into panels, saves, exit codes.
if(XVFB_RUN)
  add_subdirectory(editor/app)
endif()

# Animation agreement with three.js (issue 11 item 8): CesiumMan and RiggedFigure posed by three's
# AnimationMixer and by eclat at three times each, silhouette IoU ≥ 0.98 (bench/peers/anim.mjs).
# Needs Node, Debian's Chromium, bench/peers/node_modules (npm ci) and ../shared: skipped (77)
# when one is absent, and labelled `peer` so CI can leave it out (ctest -LE peer).
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  set(anim_samples "${PROJECT_SOURCE_DIR}/../shared/gltf-samples")
  add_test(NAME peer.animation_agreement
           COMMAND "${NODE_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/bench/peers/anim.mjs" --skip-missing --eclat $<TARGET_FILE:eclat>
                   "${anim_samples}/CesiumMan/glTF-Binary/CesiumMan.glb" "${anim_samples}/RiggedFigure/glTF-Binary/RiggedFigure.glb")
  set_tests_properties(peer.animation_agreement PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77
                                                           LABELS peer)
endif()
# PNG goldens are compared without OpenImageIO (assets/pixel_compare.hpp): a run with the
# module made unloadable still passes, fails with diffs, and updates; only the Yee metric needs it.
add_test(NAME cli.snapshot_no_oiio
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/snapshot_no_oiio.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/snapshot-no-oiio-out")
set_tests_properties(cli.snapshot_no_oiio PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)
# eclat check reads glTF images from their headers only (issue 12): a truncated PNG passes check
# and fails render; missing, non-image and over-limit images are still check errors.
add_test(NAME cli.check_images COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/check_images.sh" $<TARGET_FILE:eclat>
                                       "${CMAKE_BINARY_DIR}/check-images-test")
set_tests_properties(cli.check_images PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 120)
# A live reload keeps the animation clock: an edit mid-run of `view --frames --watch` ends at the
# same time as a run without it (issue 12).
if(XVFB_RUN)
  add_test(NAME window.view_reload_keeps_time
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/window/view_reload_keeps_time.sh" $<TARGET_FILE:eclat>
                   "${CMAKE_CURRENT_SOURCE_DIR}/data/animation" "${CMAKE_BINARY_DIR}/view-reload-time-test")
  set_tests_properties(window.view_reload_keeps_time PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 180)
endif()

# Filmic's looks through the CLI (docs/gltf.md "Filmic's looks"): --look and the scene's "look"
# agree, spellings agree, a look without filmic is exit 2 naming it. Skipped (77) without Blender's
# OCIO config.
add_test(NAME cli.filmic_look
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/filmic_look.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/filmic-look-out")
set_tests_properties(cli.filmic_look PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)

# eclat render on transparent huge pages (re-exec with glibc.malloc.hugetlb=1), off by
# ECLAT_HUGE_PAGES=0 or the user's own GLIBC_TUNABLES; the same image either way.
add_test(NAME cli.huge_pages
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/huge_pages.sh" $<TARGET_FILE:eclat>
                 "${PROJECT_SOURCE_DIR}/scenes/lab/phong.json" "${CMAKE_BINARY_DIR}/huge-pages-out")
set_tests_properties(cli.huge_pages PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)
# The snapshot worker's scene prefetch (issue 14 item 6): loading the next file ahead gives the
# same renders, statuses, numbers and errors as loading it when its case comes (--no-prefetch).
add_test(NAME cli.snapshot_prefetch
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/snapshot_prefetch.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/snapshot-prefetch-out")
set_tests_properties(cli.snapshot_prefetch PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)
# eclat snapshot re-executes itself with glibc.malloc.hugetlb=1 (huge-page heaps for its workers):
# the tunable is there, the user's other tunables kept, a user's own hugetlb setting left alone.
add_test(NAME cli.snapshot_huge_pages
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/snapshot_huge_pages.sh" $<TARGET_FILE:eclat> "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/snapshot-huge-pages-out")
set_tests_properties(cli.snapshot_huge_pages PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)
