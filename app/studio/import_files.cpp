// Dropped files: which paths make a dataset, and importing it without losing the session.
#include "import_files.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace cocotte::studio {
namespace {

namespace fs = std::filesystem;

bool has_csv_extension(const std::string& path) {
    std::string extension = fs::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".csv";
}

}  // namespace

DroppedDataset dataset_of_drop(const std::vector<std::string>& paths) {
    DroppedDataset dropped;
    std::vector<std::string> csvs;
    std::vector<std::string> others;
    for (const std::string& path : paths) (has_csv_extension(path) ? csvs : others).push_back(path);
    if (csvs.size() != 1 || others.size() > 1) {
        dropped.problem =
            csvs.empty()
                ? "Drop a .csv file (with its structure file, or with structure.txt beside it)."
                : "Drop one .csv file and at most one structure file (" +
                      std::to_string(paths.size()) + " files were dropped).";
        return dropped;
    }
    dropped.csv = csvs.front();
    if (!others.empty()) {
        dropped.structure = others.front();
        return dropped;
    }
    const fs::path beside = fs::path(dropped.csv).parent_path() / "structure.txt";
    std::error_code error;
    if (!fs::is_regular_file(beside, error)) {
        dropped.problem = "No structure file: drop it together with " +
                          fs::path(dropped.csv).filename().string() + ", or put it beside as " +
                          beside.string() + ".";
        dropped.csv.clear();
        return dropped;
    }
    dropped.structure = beside.string();
    return dropped;
}

bool open_dropped_files(Session& session, const std::vector<std::string>& paths) {
    const DroppedDataset dropped = dataset_of_drop(paths);
    if (!dropped.problem.empty()) {
        session.error = "Cannot import the dropped files: " + dropped.problem;
        return false;
    }
    if (!session.import_dataset(dropped.csv, dropped.structure)) return false;
    session.learn();
    return true;
}

}  // namespace cocotte::studio
