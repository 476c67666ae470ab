// Dataset paths from the folders CMake names (COCOTTE_ASSETS_DIR, COCOTTE_SHARED_DIR).
#include "datasets.hpp"

#include <filesystem>

namespace cocotte::test_support {

std::string asset(const std::string& relative) {
    return std::string(COCOTTE_ASSETS_DIR) + "/" + relative;
}

std::string step_data_file() {
    return asset("examples/step/data.csv");
}
std::string step_structure_file() {
    return asset("examples/step/structure.txt");
}
Dataset step_dataset() {
    return read_dataset(step_data_file(), step_structure_file());
}

std::string arm_file(const std::string& name) {
    return std::string(COCOTTE_SHARED_DIR) + "/datasets/arm-2016/" + name;
}

bool arm_data_present() {
    return std::filesystem::exists(arm_file("training.csv")) &&
           std::filesystem::exists(arm_file("structure.txt"));
}

Dataset arm_dataset(std::optional<std::size_t> rows) {
    return read_dataset(arm_file("training.csv"), arm_file("structure.txt"), rows);
}

std::string arm_data_missing_message() {
    return "arm-2016 data not found at " + arm_file("") + " (COCOTTE_SHARED_DIR=\"" +
           COCOTTE_SHARED_DIR + "\", the shared folder beside the repository)";
}

}  // namespace cocotte::test_support
