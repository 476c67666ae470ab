# The `cocotte` command line. `render` is a separate program (render/, `cocotte-render`) that
# `cocotte render` hands its command line to: only it links OSMesa and LLVM, so learn, predict
# and evaluate start like a small tool.
add_library(cocotte_cli STATIC dispatch.cpp file_roles.cpp)
target_include_directories(cocotte_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cocotte_cli PUBLIC cocotte_run cocotte_core CLI11::CLI11)

add_subdirectory(render)

add_executable(cocotte
  main.cpp
  learn_command.cpp
  predict_command.cpp
  evaluate_command.cpp
  scenes_command.cpp
  generate_command.cpp
  sweep_command.cpp
  explore_command.cpp
  interrupt.cpp
  renderer_process.cpp
)
target_link_libraries(cocotte PRIVATE cocotte_cli cocotte_frame_size cocotte_run cocotte_core
                      cocotte_scenes CLI11::CLI11 nlohmann_json::nlohmann_json)
# Building `cocotte` builds the program its `render` runs.
add_dependencies(cocotte cocotte-render)
install(TARGETS cocotte cocotte-render)
