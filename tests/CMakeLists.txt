# GoogleTest suites, one executable per folder, each test registered with CTest.
include(GoogleTest)

# What the suites share: scratch folders, running a program, the ImGui frame the views draw in,
# and the step and arm-2016 datasets.
add_library(cocotte_test_support STATIC
  support/scratch.cpp
  support/process.cpp
  support/datasets.cpp
  support/imgui_frame.cpp
)
target_link_libraries(cocotte_test_support PUBLIC cocotte_core GTest::gtest
                      PRIVATE cocotte_views)
target_compile_definitions(cocotte_test_support PRIVATE
  COCOTTE_SHARED_DIR="${COCOTTE_SHARED_DIR}"
  COCOTTE_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")

file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_executable(core_tests ${CORE_TEST_SOURCES})
target_link_libraries(core_tests PRIVATE cocotte_test_support cocotte_core GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(core_tests PRIVATE
  COCOTTE_SHARED_DIR="${COCOTTE_SHARED_DIR}"
  COCOTTE_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
  COCOTTE_CORE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/core/data")
# Tests that only run the same learning again to compare its bytes (run to run, thread counts):
# under the sanitizers their first run is checked already by the test that learns the same data
# once (one go and batches: Batches.EveryBatchModelIsAPartitionOfTheRowsSoFar; the forest's
# threads: every learn), learners running at once are checked by
# SweepRunner.RowsAreInTaskOrderWhateverTheThreadCount, and the repeats cost about 8 minutes of
# CI for no check a sanitizer can add. The Release suite runs them.
string(CONCAT release_only_core_tests
    "CocottePlus.ArmModelBytesAreTheSameRunToRun"
    ":Learner.ModelAndTraceBytesAreTheSameWithOneTwoOrFourThreadsLearning"
    ":Learner.SameInputsGiveTheSameModelOnAnyThread"
    ":Batches.ModelBytesAreTheSameRunToRunInBothModes:Batches.OneBatchIsOneGoExactly"
    ":ModelFileTest.TheSameFileOnAnyThreadCount"
    ":TraceV2.ArmTraceBytesAreTheSameRunToRunInEveryMode"
    # The reference fit's LPs on all points (2.6x the default's time) on the arm: the sanitizers
    # check the reference fit on the step and piecewise data of ReferenceFitGivesTheSamePartition.
    ":Learner.ReferenceFitGivesTheSamePartitionOnTheArm"
    # Every stored model of ten batches checked against an LP on all points (about 2 500 of
    # them): the sanitizers check the same lazy fits in batches on the three pieces.
    ":StoredFits.EveryModelOfTheArmDataInBatchesIsItsFamilysChebyshevFit")
set(release_only_headless_tests
    "CliOutputs.TraceFilesAreByteIdenticalAcrossRuns:CliOutputs.LearnIsDeterministicOnTheArmData")
if(COCOTTE_SANITIZE)
  gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${release_only_core_tests}")
else()
  gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
endif()

file(GLOB HEADLESS_TEST_SOURCES CONFIGURE_DEPENDS headless/*.cpp)
add_executable(headless_tests ${HEADLESS_TEST_SOURCES})
target_link_libraries(headless_tests PRIVATE cocotte_test_support cocotte_run cocotte_scenes
  cocotte_core GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(headless_tests PRIVATE
  COCOTTE_SHARED_DIR="${COCOTTE_SHARED_DIR}"
  COCOTTE_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
  COCOTTE_CLI="$<TARGET_FILE:cocotte>"
  COCOTTE_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")
add_dependencies(headless_tests cocotte)
if(COCOTTE_SANITIZE)
  gtest_discover_tests(headless_tests DISCOVERY_TIMEOUT 60
                       TEST_FILTER "-${release_only_headless_tests}")
else()
  gtest_discover_tests(headless_tests DISCOVERY_TIMEOUT 60)
endif()

file(GLOB SCENES_TEST_SOURCES CONFIGURE_DEPENDS scenes/*.cpp)
add_executable(scenes_tests ${SCENES_TEST_SOURCES})
target_link_libraries(scenes_tests PRIVATE cocotte_test_support cocotte_scenes cocotte_core GTest::gtest_main)
target_compile_definitions(scenes_tests PRIVATE
  COCOTTE_SHARED_DIR="${COCOTTE_SHARED_DIR}"
  COCOTTE_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
  COCOTTE_CLI="$<TARGET_FILE:cocotte>")
add_dependencies(scenes_tests cocotte)
if(COCOTTE_SANITIZE)
  # PlanarArmLearning learns the issue's 400 planar-arm points three times (once in process,
  # twice through the CLI to compare the model's bytes): about a second in Release, C++ the
  # other learning tests already cover under the sanitizers.
  gtest_discover_tests(scenes_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-PlanarArmLearning.*")
else()
  gtest_discover_tests(scenes_tests DISCOVERY_TIMEOUT 60)
endif()

# Bounded libFuzzer runs (fuzz.csv, fuzz.structure, fuzz.dataset, fuzz.model), built with clang.
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/register.cmake)

file(GLOB STUDIO_TEST_SOURCES CONFIGURE_DEPENDS studio/*.cpp)
add_executable(studio_tests ${STUDIO_TEST_SOURCES})
target_link_libraries(studio_tests PRIVATE cocotte_test_support cocotte_studio_state cocotte_scenes cocotte_core
  GTest::gtest_main)
target_compile_definitions(studio_tests PRIVATE
  COCOTTE_SHARED_DIR="${COCOTTE_SHARED_DIR}"
  COCOTTE_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
  COCOTTE_STUDIO="$<TARGET_FILE:cocotte-studio>"
  COCOTTE_CLI="$<TARGET_FILE:cocotte>")
# The window tests run the studio, and compare its pixels with the `cocotte render` beside it.
add_dependencies(studio_tests cocotte-studio cocotte)
# xvfb-run -a can race for a display number: the studio's tests take turns.
if(COCOTTE_SANITIZE)
  # The window tests run the studio under xvfb-run, where Mesa's swrast_dri.so, unloaded before
  # the studio exits, leaves 2 x 56 bytes that LeakSanitizer reports without a module or
  # function name, so no suppression can match them. Those tests check memory errors and
  # undefined behaviour only; every other test checks leaks too (tests/lsan.supp).
  string(CONCAT studio_window_tests
      "StudioRun.*:StudioScript.*:StudioOneRun.*:StudioCompare.*:StudioAnalysis.*"
      ":StudioExplore.*:StudioVariants.*")
  # Two studios learning the arm data only to read their default axis and output (about 100 s
  # under the sanitizers); the other StudioScript tests open the same studio on the arm data.
  set(release_only_studio_window_tests "StudioScript.OutputFlagAndDefaultAxisShowTheStory")
  gtest_discover_tests(studio_tests DISCOVERY_TIMEOUT 60
    TEST_FILTER "${studio_window_tests}-${release_only_studio_window_tests}"
    PROPERTIES RESOURCE_LOCK xvfb
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:check_initialization_order=1")
  gtest_discover_tests(studio_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${studio_window_tests}"
    PROPERTIES RESOURCE_LOCK xvfb)
else()
  gtest_discover_tests(studio_tests DISCOVERY_TIMEOUT 60 PROPERTIES RESOURCE_LOCK xvfb)
endif()

file(GLOB VIEWS_TEST_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(views_tests ${VIEWS_TEST_SOURCES})
# cocotte_render for its GIF palette and CSV quoting; giflib to read the GIFs back.
target_link_libraries(views_tests PRIVATE cocotte_test_support cocotte_render cocotte_views
  cocotte_scenes cocotte_core GIF::GIF GTest::gtest_main)
target_compile_definitions(views_tests PRIVATE
  COCOTTE_SHARED_DIR="${COCOTTE_SHARED_DIR}"
  COCOTTE_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
  COCOTTE_CLI="$<TARGET_FILE:cocotte>")
add_dependencies(views_tests cocotte)
# The arm compares learn the arm data twice per test (about 75 s each under the sanitizers, 190 s
# for the rendered one), to check what the halves draw: the sanitizers run the same compare code
# on pusher-table (RenderCompare.FramesRepeatExactlyAndFollowBothRunsInStep) and on the arm
# (CompareArm.RealRunsStayInStepByPhase, whose set-up is theirs).
string(CONCAT release_only_views_tests
    "RenderCompare.EachHalfDrawsItsOwnRun"
    ":CompareArm.EachHalfSummarisesItsOwnRun:CompareArm.BothHalvesDrawTheirViewsApartAndOnTheSameAxes")
if(COCOTTE_SANITIZE)
  gtest_discover_tests(views_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${release_only_views_tests}")
else()
  gtest_discover_tests(views_tests DISCOVERY_TIMEOUT 60)
endif()
add_subdirectory(bench)

# Reference outputs (tests/golden/*.sha256): models, traces and frames must not change unless a
# commit says why. Exit 77 (the arm data absent) counts as skipped.
foreach(golden_case arm-default arm-paper arm-euclidean pusher-table step render-pusher-table)
  add_test(NAME golden.${golden_case}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_golden.sh $<TARGET_FILE:cocotte>
            ${COCOTTE_SHARED_DIR} ${CMAKE_SOURCE_DIR}/assets ${golden_case})
  set_tests_properties(golden.${golden_case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# The variants' references relearn the arm only to compare bytes (COCOTTE+ pops 44 850 pairs):
# Release only, as the release_only_* lists above.
if(NOT COCOTTE_SANITIZE)
  foreach(golden_case arm-plus arm-batches-10 arm-plus-batches-3)
    add_test(NAME golden.${golden_case}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_golden.sh $<TARGET_FILE:cocotte>
              ${COCOTTE_SHARED_DIR} ${CMAKE_SOURCE_DIR}/assets ${golden_case})
    set_tests_properties(golden.${golden_case} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()

# The mutation run (tests/mutants, not in CI: it takes hours) plants each mutant by its text; a
# source edit that moves a text makes that mutant silently stop applying. This checks the texts
# only, without building anything.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME mutants.every_planted_text_is_found_once
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutants/run_mutants.py --check-texts)
endif()

# An installed `cocotte render`, run away from the build and source trees, finds the theme font
# installed beside it (needs cocotte and cocotte-studio built: it runs `cmake --install`).
add_test(NAME install.render_finds_installed_fonts
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${CMAKE_BINARY_DIR})

# tools/slurm-sweep.sh on a real, private one-node Slurm (slurm-wlm and munge, as root): the
# array's runs.csv and summary.csv equal the in-process sweep's, in about 10 s. Exit 77 (not root,
# Slurm not installed or unable to start here, the arm data absent) counts as skipped. Not in the
# sanitizer build: there one arm run takes about 30 s under load, and the C++ the jobs run
# (sweep-run, sweep --collect) is checked under the sanitizers by the SweepJobs tests.
if(NOT COCOTTE_SANITIZE)
  add_test(NAME slurm.sweep_array_on_a_private_one_node_slurm
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/headless/check_slurm_sweep.sh $<TARGET_FILE:cocotte>
            ${COCOTTE_SHARED_DIR} ${CMAKE_SOURCE_DIR}/tools)
  set_tests_properties(slurm.sweep_array_on_a_private_one_node_slurm PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
