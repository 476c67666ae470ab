// The model file: JSON with a format and a version, everything needed to predict.
#pragma once

#include <filesystem>
#include <string>

#include <cocotte/model.hpp>

namespace cocotte {

inline constexpr const char* kModelFormat = "cocotte-model";
// Version 3 keeps each output group's classifier as its trees ("trees", arrays of numbers).
// Versions 1 and 2 kept OpenCV's text of one forest ("forest") or of sub-forests ("forests"),
// and are still read: they predict as OpenCV predicted.
inline constexpr int kModelVersion = 3;
inline constexpr int kOldestModelVersion = 1;

// Always the current version.
std::string model_to_json(const Model& model);
// Reads versions kOldestModelVersion to kModelVersion. Throws InputError naming `file_name` for
// malformed JSON, another format or version, missing or mistyped fields.
Model model_from_json(const std::string& text, const std::string& file_name);

void save_model(const Model& model, const std::filesystem::path& path);
Model load_model(const std::filesystem::path& path);

}  // namespace cocotte
