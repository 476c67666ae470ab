# The `cocotte` command line.
add_executable(cocotte
  main.cpp
  learn_command.cpp
  predict_command.cpp
  evaluate_command.cpp
  progress.cpp
)
target_link_libraries(cocotte PRIVATE cocotte_core CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS cocotte)
