// libFuzzer target: the studio's settings file (app/studio/settings.cpp) on arbitrary bytes.
// settings_from_json either gives settings whose every value is within the range the studio
// clamps to, which read the same once written again, or throws a message naming the field (or,
// for text that is not JSON, the line). load_settings on the same bytes in a file agrees: the
// same settings, or the defaults and a notice naming the file, with the file moved aside as .bad.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

#include <cocotte/neighbour_rule.hpp>
#include <cocotte/run/options.hpp>

#include "fuzz_check.hpp"
#include "settings.hpp"

namespace {

namespace fs = std::filesystem;
using cocotte::studio::StudioSettings;

// The ranges settings.cpp's clamp_ranges and read_learner keep values in.
void check_ranges(const StudioSettings& s) {
    FUZZ_CHECK(s.window_width >= 320 && s.window_width <= 16384);
    FUZZ_CHECK(s.window_height >= 240 && s.window_height <= 16384);
    FUZZ_CHECK(s.ui_scale >= 0.5f && s.ui_scale <= 3.0f);
    FUZZ_CHECK(s.panel_width >= 200.0f && s.panel_width <= 1200.0f);
    FUZZ_CHECK(s.speed >= 0.25 && s.speed <= 500.0);
    FUZZ_CHECK(cocotte::views::is_replay_speed(s.replay_speed));
    FUZZ_CHECK(s.input_x >= 0 && s.input_x <= 1000 && s.input_y >= 0 && s.input_y <= 1000);
    const cocotte::LearnOptions& o = s.learner;
    FUZZ_CHECK(o.trees >= 1 && o.trees <= cocotte::run::kMaxTrees);
    FUZZ_CHECK(o.forest_depth >= 0 && o.forest_depth <= cocotte::kMaxForestDepth);
    FUZZ_CHECK(o.precision_scale >= cocotte::kMinPrecisionScale &&
               o.precision_scale <= cocotte::kMaxPrecisionScale);
    FUZZ_CHECK(o.neighbour_margin >= cocotte::run::kMinNeighbourMargin &&
               o.neighbour_margin <= cocotte::run::kMaxNeighbourMargin);
    FUZZ_CHECK(o.neighbours <= cocotte::kMaxNeighbours);
    FUZZ_CHECK(o.batches.count >= 1 && o.batches.count <= cocotte::run::kMaxRows);
    FUZZ_CHECK(o.batches.every <= cocotte::run::kMaxRows);
    FUZZ_CHECK(o.outlier_max_points >= 1 &&
               o.outlier_max_points <= cocotte::run::kMaxOutlierSetPoints);
}

// A message names what is wrong: the line of a JSON syntax error, else a field ("window.width:")
// or the whole document.
bool names_the_place(const std::string& message, bool is_json) {
    if (!is_json) return message.find("line ") != std::string::npos;
    if (message == "the settings are not a JSON object") return true;
    const std::size_t colon = message.find(": ");
    if (colon == std::string::npos || colon == 0) return false;
    for (std::size_t i = 0; i < colon; ++i) {
        const char c = message[i];
        if (!(c == '_' || c == '.' || (c >= 'a' && c <= 'z'))) return false;
    }
    return true;
}

// One folder per fuzzing process, removed when it exits (libFuzzer ends with exit()).
class ScratchFolder {
  public:
    ScratchFolder()
        : path_(fs::temp_directory_path() / ("fuzz-settings-" + std::to_string(::getpid()))) {
        fs::create_directories(path_);
    }
    ~ScratchFolder() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

fs::path scratch_file() {
    static const ScratchFolder folder;
    return folder.path() / "settings.json";
}

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = cocotte::fuzz::as_text(data, size);
    StudioSettings settings;
    std::string error;
    std::string skipped;
    try {
        settings = cocotte::studio::settings_from_json(text, &skipped);
    } catch (const std::exception& thrown) {
        error = thrown.what();
    }
    if (!error.empty()) {
        FUZZ_CHECK(names_the_place(error, nlohmann::json::accept(text)));
    } else {
        check_ranges(settings);
        // Written and read again: the same file, and nothing skipped the second time.
        const std::string written = cocotte::studio::settings_to_json(settings);
        std::string skipped_again;
        const StudioSettings again = cocotte::studio::settings_from_json(written, &skipped_again);
        FUZZ_CHECK(skipped_again.empty());
        FUZZ_CHECK(cocotte::studio::settings_to_json(again) == written);
    }

    // The same bytes as the studio reads them at start.
    const fs::path file = scratch_file();
    fs::path aside = file;
    aside += ".bad";
    fs::remove(aside);
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out << text;
    }
    const auto loaded = cocotte::studio::load_settings(file);
    if (error.empty()) {
        FUZZ_CHECK(cocotte::studio::settings_to_json(loaded.settings) ==
                   cocotte::studio::settings_to_json(settings));
        FUZZ_CHECK(skipped.empty() == loaded.notice.empty());
        FUZZ_CHECK(fs::exists(file) && !fs::exists(aside));
    } else {
        FUZZ_CHECK(loaded.notice.find(file.string()) != std::string::npos);
        FUZZ_CHECK(loaded.notice.find(error) != std::string::npos);
        FUZZ_CHECK(cocotte::studio::settings_to_json(loaded.settings) ==
                   cocotte::studio::settings_to_json(StudioSettings{}));
        FUZZ_CHECK(loaded.writable && !fs::exists(file) && read_bytes(aside) == text);
    }
    fs::remove(file);
    return 0;
}
