# The OpenGL 2 draw-data renderer shared by the studio's window and the headless renderer, so
# both give the same pixels and neither is limited to 65 536 vertices per draw list.
find_package(OpenGL REQUIRED)
add_library(cocotte_gl2 STATIC src/gl2_renderer.cpp)
target_include_directories(cocotte_gl2 PUBLIC include)
# OpenGL::GL for the window; under OSMesa the same gl* entry points come from libOSMesa.
target_link_libraries(cocotte_gl2 PUBLIC PkgConfig::IMGUI)
