// The model file: JSON with a format and a version, everything needed to predict.
#pragma once

#include <filesystem>
#include <string>

#include <cocotte/model.hpp>

namespace cocotte {

inline constexpr const char* kModelFormat = "cocotte-model";
// Version 2 keeps each output group's classifier as a list of sub-forests ("forests"); version 1
// kept one forest ("forest"), and is still read: a one-forest classifier, predicting as it did.
inline constexpr int kModelVersion = 2;
inline constexpr int kOldestModelVersion = 1;

// Always the current version.
std::string model_to_json(const Model& model);
// Reads versions kOldestModelVersion to kModelVersion. Throws InputError naming `file_name` for
// malformed JSON, another format or version, missing or mistyped fields.
Model model_from_json(const std::string& text, const std::string& file_name);

void save_model(const Model& model, const std::filesystem::path& path);
Model load_model(const std::filesystem::path& path);

}  // namespace cocotte
