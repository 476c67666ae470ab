# cocotte_views: the views as ImDrawList builders, shared by the studio and `cocotte render`.
add_library(cocotte_views
  src/theme.cpp
  src/fonts.cpp
  src/plot.cpp
  src/sets.cpp
  src/frame_data.cpp
  src/data_geometry.cpp
  src/data_view.cpp
  src/scene_view.cpp
  src/complexity_view.cpp
  src/curves_view.cpp
  src/inspector_view.cpp
  src/submodel_tree.cpp
  src/timeline_view.cpp
  src/explanation.cpp
  src/skills_view.cpp
  src/layout.cpp
  src/run_frame.cpp
  src/compare_view.cpp
)
target_include_directories(cocotte_views PUBLIC include)
# Only the scene headers (Replay, BodyPose): cocotte_scenes is an OBJECT library whose objects
# (and registrations) belong to the executables that link it directly.
target_include_directories(cocotte_views PUBLIC
  $<TARGET_PROPERTY:cocotte_scenes,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(cocotte_views PUBLIC cocotte_run cocotte_core PkgConfig::IMGUI)

# The theme font: installed beside the binaries, and found first there (then in the source tree)
# by views::theme_font_dirs(), through a path relative to the binary's folder.
include(GNUInstallDirs)
set(COCOTTE_FONTS_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/cocotte-studio/fonts")
cmake_path(RELATIVE_PATH COCOTTE_FONTS_INSTALL_DIR BASE_DIRECTORY "${CMAKE_INSTALL_BINDIR}"
           OUTPUT_VARIABLE fonts_from_binary)
target_compile_definitions(cocotte_views PRIVATE
  COCOTTE_FONTS_FROM_BINARY="${fonts_from_binary}"
  COCOTTE_SOURCE_FONTS_DIR="${CMAKE_SOURCE_DIR}/assets/fonts")
install(DIRECTORY "${CMAKE_SOURCE_DIR}/assets/fonts/" DESTINATION "${COCOTTE_FONTS_INSTALL_DIR}")
