cmake_minimum_required(VERSION 3.25)
project(cocotte_studio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(COCOTTE_WERROR "Treat warnings as errors" ON)
add_compile_options(-Wall -Wextra)
if(COCOTTE_WERROR)
  add_compile_options(-Werror)
endif()

# `make test-sanitize` builds everything in build-sanitize with this on.
option(COCOTTE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(COCOTTE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# System packages only (Debian 12); `.ci/deps.sh` installs them.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
# giflib (libgif-dev): `cocotte render --gif` writes with it, its tests read back with it.
find_package(GIF REQUIRED)

find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(glpk::glpk UNKNOWN IMPORTED)
set_target_properties(glpk::glpk PROPERTIES IMPORTED_LOCATION "${GLPK_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${GLPK_INCLUDE_DIR}")

enable_testing()
# Tests find ../shared relative to the repository root.
set(COCOTTE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared")

add_subdirectory(core)
add_subdirectory(scenes)
add_subdirectory(run)
add_subdirectory(app)
add_subdirectory(headless)
add_subdirectory(tests)
