# Data sources for the learner: Box2D scenes, analytic figures and imported datasets.
find_package(box2d REQUIRED)

# An OBJECT library: every scene registers itself from a static initialiser that nothing
# references, which a static archive would let the linker drop.
add_library(cocotte_scenes OBJECT
  src/registry.cpp
  src/pusher_experiment.cpp
  src/pusher_table_scene.cpp
  src/pusher_table_1d_scene.cpp
  src/step_scene.cpp
  src/planar_arm_scene.cpp
  src/dataset_scene.cpp
)
target_include_directories(cocotte_scenes PUBLIC include)
target_link_libraries(cocotte_scenes PUBLIC cocotte_core PRIVATE box2d::box2d)
