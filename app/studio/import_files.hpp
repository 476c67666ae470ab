// Opening a dataset from dropped files, as plain functions over state so tests can drive them:
// GLFW's drop callback hands the paths here (so does a script's `drop` line).
#pragma once

#include <string>
#include <vector>

#include "session.hpp"

namespace cocotte::studio {

// The CSV and structure file a drop names: a `.csv` among the dropped paths and, when another
// file was dropped with it, that file as its structure; a CSV dropped alone takes the
// `structure.txt` beside it. Empty `csv` with a message saying what to drop otherwise.
struct DroppedDataset {
    std::string csv;
    std::string structure;
    std::string problem;  // why the drop names no dataset; empty when it does
};
DroppedDataset dataset_of_drop(const std::vector<std::string>& paths);

// Imports what the drop names and learns it. On failure (not a CSV, no structure file, a file
// that does not parse, a binary file) the session shows the error and keeps what it had.
bool open_dropped_files(Session& session, const std::vector<std::string>& paths);

}  // namespace cocotte::studio
