# The libFuzzer targets, a project of their own: they need clang (-fsanitize=fuzzer) while the
# main build uses g++. The main build drives this project (register.cmake); to work on the
# fuzzers alone:
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#   build-fuzz/fuzz_csv -max_total_time=600 <scratch copy of tests/fuzz/corpus/csv>
cmake_minimum_required(VERSION 3.25)
project(cocotte_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang++ (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++")
endif()

get_filename_component(COCOTTE_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(CORE "${COCOTTE_SOURCE_DIR}/core")

# Optimised but with assertions (Eigen's index checks included): no NDEBUG here.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g")
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
               -fno-omit-frame-pointer)
add_compile_options(-Wall -Wextra)

find_package(Eigen3 REQUIRED NO_MODULE)

# The readers (the io.hpp sources and dataset.cpp) need only Eigen. Compiled with the fuzzer's
# coverage instrumentation (-fsanitize=fuzzer-no-link), linked into each target.
add_library(fuzz_readers OBJECT
  "${CORE}/src/errors.cpp" "${CORE}/src/text_scan.cpp" "${CORE}/src/files.cpp"
  "${CORE}/src/structure_reader.cpp" "${CORE}/src/csv_reader.cpp"
  "${CORE}/src/dataset_reader.cpp" "${CORE}/src/dataset_writer.cpp" "${CORE}/src/dataset.cpp")
target_include_directories(fuzz_readers PUBLIC "${CORE}/include")
target_link_libraries(fuzz_readers PUBLIC Eigen3::Eigen)
target_compile_options(fuzz_readers PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer)

function(cocotte_fuzz_target name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE fuzz_readers)
  target_compile_options(${name} PRIVATE ${FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${FUZZ_FLAGS})
endfunction()

cocotte_fuzz_target(fuzz_csv)
cocotte_fuzz_target(fuzz_structure)
# The dataset target also queues small datasets for linkage, which reads their values.
cocotte_fuzz_target(fuzz_dataset "${CORE}/src/linkage.cpp" "${CORE}/src/distance_options.cpp")

# The model loader needs the JSON field readers (json_io.cpp), the forms (polynomial.cpp), the
# classifier and its forests (ours, and the reader of OpenCV's old text) and nlohmann_json.
find_package(nlohmann_json REQUIRED)
cocotte_fuzz_target(fuzz_model
  "${CORE}/src/model_file.cpp" "${CORE}/src/json_io.cpp" "${CORE}/src/polynomial.cpp" "${CORE}/src/classifier.cpp"
  "${CORE}/src/random_forest.cpp" "${CORE}/src/opencv_forest.cpp"
  "${CORE}/src/model.cpp" "${CORE}/src/learn_record.cpp" "${CORE}/src/learn_options.cpp"
  "${CORE}/src/distance_options.cpp"
  "${CORE}/src/neighbour_rule.cpp" "${CORE}/src/neighbour_rule_file.cpp"
  "${CORE}/src/nearest_points.cpp")
target_link_libraries(fuzz_model PRIVATE nlohmann_json::nlohmann_json)

# The trace loader: the same JSON field readers and forms, no classifier.
cocotte_fuzz_target(fuzz_trace
  "${CORE}/src/trace.cpp" "${CORE}/src/json_io.cpp" "${CORE}/src/polynomial.cpp"
  "${CORE}/src/learn_record.cpp" "${CORE}/src/learn_options.cpp" "${CORE}/src/distance_options.cpp")
target_link_libraries(fuzz_trace PRIVATE nlohmann_json::nlohmann_json)

# A sweep folder's runs file (run/src/runs_file.cpp): core's error type and number format only.
cocotte_fuzz_target(fuzz_runs "${COCOTTE_SOURCE_DIR}/run/src/runs_file.cpp")
target_include_directories(fuzz_runs PRIVATE "${COCOTTE_SOURCE_DIR}/run/include")

# A sweep folder's options file (run/src/sweep_manifest.cpp): core's error type only.
cocotte_fuzz_target(fuzz_manifest "${COCOTTE_SOURCE_DIR}/run/src/sweep_manifest.cpp")
target_include_directories(fuzz_manifest PRIVATE "${COCOTTE_SOURCE_DIR}/run/include")

# The studio's own files: its settings (app/studio/settings.cpp) and its --script files
# (app/studio/script.cpp). Their sources, the run library's option schema and the few views
# functions the settings use (replay speeds, explanation names) go into a static library, so
# that each target links only the objects it reaches; the views' draw calls then need ImGui's
# library, though no ImGui context is ever made.
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# The frame data the views' objects reach fit forms (fit.cpp), with GLPK's linear programs.
find_library(GLPK_LIBRARY glpk REQUIRED)
set(STUDIO "${COCOTTE_SOURCE_DIR}/app/studio")
set(VIEWS "${COCOTTE_SOURCE_DIR}/app/views")
add_library(fuzz_studio STATIC
  "${STUDIO}/settings.cpp" "${STUDIO}/script.cpp"
  "${COCOTTE_SOURCE_DIR}/run/src/options.cpp" "${COCOTTE_SOURCE_DIR}/run/src/option_set.cpp"
  "${COCOTTE_SOURCE_DIR}/run/src/usage.cpp" "${COCOTTE_SOURCE_DIR}/run/src/skills.cpp"
  "${VIEWS}/src/scene_view.cpp" "${VIEWS}/src/explanation.cpp" "${VIEWS}/src/plot.cpp"
  "${VIEWS}/src/theme.cpp" "${VIEWS}/src/data_geometry.cpp" "${VIEWS}/src/sets.cpp"
  "${VIEWS}/src/frame_data.cpp" "${CORE}/src/timeline.cpp"
  "${COCOTTE_SOURCE_DIR}/scenes/src/registry.cpp" "${CORE}/src/complexity.cpp" "${CORE}/src/fit.cpp"
  "${CORE}/src/learn_options.cpp" "${CORE}/src/distance_options.cpp"
  "${CORE}/src/neighbour_rule.cpp" "${CORE}/src/trace.cpp" "${CORE}/src/json_io.cpp"
  "${CORE}/src/polynomial.cpp" "${CORE}/src/learn_record.cpp")
target_include_directories(fuzz_studio PUBLIC "${STUDIO}" "${VIEWS}/include"
  "${COCOTTE_SOURCE_DIR}/run/include" "${COCOTTE_SOURCE_DIR}/scenes/include")
target_link_libraries(fuzz_studio PUBLIC fuzz_readers nlohmann_json::nlohmann_json CLI11::CLI11
                      PkgConfig::IMGUI "${GLPK_LIBRARY}")
target_compile_options(fuzz_studio PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer)
cocotte_fuzz_target(fuzz_settings)
target_link_libraries(fuzz_settings PRIVATE fuzz_studio)
cocotte_fuzz_target(fuzz_script)
target_link_libraries(fuzz_script PRIVATE fuzz_studio)
# Not a fuzz target: writes settings files with the studio's writer for make_seeds.py. The
# objects it links carry the fuzzer's coverage hooks and sanitizers, hence the same sanitizers.
add_executable(settings_seeds settings_seeds.cpp)
target_link_libraries(settings_seeds PRIVATE fuzz_studio)
target_compile_options(settings_seeds PRIVATE -fsanitize=address,undefined)
target_link_options(settings_seeds PRIVATE -fsanitize=address,undefined)
