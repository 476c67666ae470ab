# The COCOTTE algorithm and its data types: no GUI, no physics, files only in files.cpp.
add_library(cocotte_core
  src/dataset.cpp
  src/partition.cpp
  src/errors.cpp
  src/text_scan.cpp
  src/files.cpp
  src/structure_reader.cpp
  src/csv_reader.cpp
  src/dataset_reader.cpp
  src/dataset_writer.cpp
  src/polynomial.cpp
  src/fit.cpp
  src/complexity.cpp
  src/distance_options.cpp
  src/learn_options.cpp
  src/linkage.cpp
  src/merge.cpp
  src/artifacts.cpp
  src/plus.cpp
  src/batches.cpp
  src/outliers.cpp
  src/random_forest.cpp
  src/opencv_forest.cpp
  src/classifier.cpp
  src/learner.cpp
  src/observer.cpp
  src/model.cpp
  src/nearest_points.cpp
  src/neighbour_rule.cpp
  src/neighbour_rule_file.cpp
  src/json_io.cpp
  src/learn_record.cpp
  src/model_file.cpp
  src/trace.cpp
  src/timeline.cpp
)
target_include_directories(cocotte_core PUBLIC include)
target_link_libraries(cocotte_core
  PUBLIC Eigen3::Eigen
  PRIVATE glpk::glpk nlohmann_json::nlohmann_json)
