# Frame sizes, without GL: the `cocotte` program checks a sweep's --curves-size with it.
add_library(cocotte_frame_size STATIC frame_size.cpp)
target_include_directories(cocotte_frame_size PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cocotte_frame_size PUBLIC CLI11::CLI11)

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
target_link_libraries(cocotte_render PUBLIC cocotte_frame_size cocotte_cli cocotte_run
                      cocotte_views cocotte_core CLI11::CLI11
                      PRIVATE cocotte_gl2 PkgConfig::OSMESA GIF::GIF)

# The renderer program, beside `cocotte` in the build tree as once installed: `cocotte` looks
# for it there (renderer_process.cpp), and it finds the fonts as `cocotte` would.
add_executable(cocotte-render renderer_main.cpp)
target_link_libraries(cocotte-render PRIVATE cocotte_render cocotte_cli cocotte_scenes)
set_target_properties(cocotte-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${CMAKE_CURRENT_BINARY_DIR}/..)
