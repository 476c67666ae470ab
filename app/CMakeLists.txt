# The views (draw lists shared by the studio and the headless renderer) and the studio itself.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_subdirectory(gl2)
add_subdirectory(views)
add_subdirectory(studio)
