# The `cocotte` command line.
add_executable(cocotte
  main.cpp
  learn_command.cpp
  predict_command.cpp
  evaluate_command.cpp
  scenes_command.cpp
  generate_command.cpp
  sweep_command.cpp
)
target_link_libraries(cocotte PRIVATE cocotte_run cocotte_core cocotte_scenes CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# `cocotte render`: offscreen frames of the studio's views.
add_subdirectory(render)
target_link_libraries(cocotte PRIVATE cocotte_render)
install(TARGETS cocotte)
