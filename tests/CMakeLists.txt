# GoogleTest suites, one executable per folder, each test registered with CTest.
include(GoogleTest)

file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_executable(core_tests ${CORE_TEST_SOURCES})
target_link_libraries(core_tests PRIVATE cocotte_core GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(core_tests PRIVATE
  COCOTTE_SHARED_DIR="${COCOTTE_SHARED_DIR}"
  COCOTTE_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

file(GLOB HEADLESS_TEST_SOURCES CONFIGURE_DEPENDS headless/*.cpp)
add_executable(headless_tests ${HEADLESS_TEST_SOURCES})
target_link_libraries(headless_tests PRIVATE cocotte_core GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(headless_tests PRIVATE
  COCOTTE_SHARED_DIR="${COCOTTE_SHARED_DIR}"
  COCOTTE_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
  COCOTTE_CLI="$<TARGET_FILE:cocotte>")
add_dependencies(headless_tests cocotte)
gtest_discover_tests(headless_tests DISCOVERY_TIMEOUT 60)
