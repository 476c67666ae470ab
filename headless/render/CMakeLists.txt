# cocotte_render: the offscreen GL context, frame capture and the `cocotte render` command.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(cocotte_render
  osmesa_context.cpp
  frame_renderer.cpp
  render_frames.cpp
  gif_writer.cpp
  render_command.cpp
  curves_picture.cpp
)
target_include_directories(cocotte_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OSMesa also provides the gl* entry points the opengl2 backend in libimgui.a calls.
target_link_libraries(cocotte_render PUBLIC cocotte_run cocotte_views cocotte_core CLI11::CLI11
                      PRIVATE cocotte_gl2 PkgConfig::OSMESA GIF::GIF)
