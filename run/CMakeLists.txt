# The learned run and what every entry point shares around it: the data source, the options
# schema (parsed once, with CLI11) and the usage messages. Depends on core/ and scenes/ only.
file(GLOB RUN_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(cocotte_run STATIC ${RUN_SOURCES})
target_include_directories(cocotte_run PUBLIC include)
target_link_libraries(cocotte_run PUBLIC cocotte_core CLI11::CLI11)
target_include_directories(cocotte_run PUBLIC
  $<TARGET_PROPERTY:cocotte_scenes,INTERFACE_INCLUDE_DIRECTORIES>)
