// The theme's font, loaded by the caller before the first frame (the views never touch files).
#include <cocotte/views/fonts.hpp>

#include <filesystem>
#include <stdexcept>

namespace cocotte::views {

std::vector<std::filesystem::path> theme_font_dirs() {
    std::vector<std::filesystem::path> dirs;
    std::error_code error;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) dirs.push_back((exe.parent_path() / COCOTTE_FONTS_FROM_BINARY).lexically_normal());
    dirs.emplace_back(COCOTTE_SOURCE_FONTS_DIR);
    return dirs;
}

std::filesystem::path find_theme_fonts_dir(const std::vector<std::filesystem::path>& dirs) {
    std::string tried;
    for (const std::filesystem::path& dir : dirs) {
        std::error_code error;
        if (std::filesystem::is_regular_file(dir / kThemeFontFile, error)) return dir;
        tried += (tried.empty() ? "" : ", ") + dir.string();
    }
    throw std::runtime_error(std::string("the font ") + kThemeFontFile +
                             " is in none of: " + (tried.empty() ? "(no folder to try)" : tried));
}

const ImWchar* glyph_ranges() {
    // Latin-1 plus the dash, middle dot and comparison signs the explanation line uses.
    static const ImWchar ranges[] = {0x0020, 0x00FF, 0x2013, 0x2014, 0x2022,
                                     0x2022, 0x2264, 0x2265, 0};
    return ranges;
}

bool add_theme_font(ImGuiIO& io, const std::string& fonts_dir, float ui_scale) {
    const std::filesystem::path file = std::filesystem::path(fonts_dir) / kThemeFontFile;
    std::error_code error;
    if (std::filesystem::exists(file, error)) {
        ImFontConfig config;
        // Whole-pixel glyph placement keeps frames identical across drivers.
        config.PixelSnapH = true;
        if (io.Fonts->AddFontFromFileTTF(file.string().c_str(), kThemeFontSize * ui_scale, &config,
                                         glyph_ranges()))
            return true;
    }
    // What AddFontDefault() sets without a config, at the scaled size.
    ImFontConfig fallback;
    fallback.OversampleH = fallback.OversampleV = 1;
    fallback.PixelSnapH = true;
    fallback.SizePixels = 13.0f * ui_scale;
    io.Fonts->AddFontDefault(&fallback);
    return false;
}

}  // namespace cocotte::views
