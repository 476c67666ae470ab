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
  src/inspector_view.cpp
  src/timeline_view.cpp
  src/explanation.cpp
  src/layout.cpp
  src/run_frame.cpp
)
target_include_directories(cocotte_views PUBLIC include)
# Only the scene headers (Replay, BodyPose): cocotte_scenes is an OBJECT library whose objects
# (and registrations) belong to the executables that link it directly.
target_include_directories(cocotte_views PUBLIC
  $<TARGET_PROPERTY:cocotte_scenes,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(cocotte_views PUBLIC cocotte_run cocotte_core PkgConfig::IMGUI)
