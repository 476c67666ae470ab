# cocotte-studio: the GLFW window over the shared views, with ImGui's GLFW + OpenGL 2 backends
# from libimgui-dev (the same renderer `cocotte render` uses under OSMesa).
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)

# The studio without its window: state that unit tests link (settings, playback, learning).
add_library(cocotte_studio_state STATIC
  settings.cpp
  playback.cpp
  learning_job.cpp
  session.cpp
  interaction.cpp
  script.cpp
  import_files.cpp
  file_browser.cpp
  analysis.cpp
  compare.cpp
  explore.cpp
)
target_include_directories(cocotte_studio_state PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cocotte_studio_state
  PUBLIC cocotte_views cocotte_run cocotte_core Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(cocotte_studio_state PUBLIC
  $<TARGET_PROPERTY:cocotte_scenes,INTERFACE_INCLUDE_DIRECTORIES>)

add_executable(cocotte-studio
  main.cpp
  options.cpp
  startup.cpp
  window.cpp
  screenshot.cpp
  canvas.cpp
  panels.cpp
  keys.cpp
  frame_stats.cpp
  analysis_panel.cpp
  compare_panel.cpp
  explore_panel.cpp
)
# The scene objects (and their registrations) belong to the executable that links them.
target_link_libraries(cocotte-studio PRIVATE
  cocotte_studio_state cocotte_run cocotte_scenes cocotte_views cocotte_gl2
  glfw OpenGL::GL CLI11::CLI11 PkgConfig::IMGUI)
install(TARGETS cocotte-studio)
