// An animated GIF of rendered frames (giflib), with a fixed palette made from the theme.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <unordered_map>
#include <vector>

#include "offscreen_context.hpp"

struct GifFileType;

namespace cocotte::render {

struct PaletteColour {
    std::uint8_t r = 0;
    std::uint8_t g = 0;
    std::uint8_t b = 0;
    bool operator==(const PaletteColour&) const = default;
};

// The 256 colours every GIF frame is drawn with, the same every run: the theme's colours, the
// set palette with the lightened variants the views draw (fills, domains), the translucent
// bodies and refusals as they show on the white panel, the text colours'
// antialiasing ramps over the panel and the background, a 5x5x5 colour cube for the rest of
// the scene, then greys up to 256 entries. No colour appears twice.
std::array<PaletteColour, 256> gif_palette();

// The index of the palette entry nearest `colour` (squared RGB distance; ties to the lower
// index).
std::uint8_t nearest_palette_index(const std::array<PaletteColour, 256>& palette,
                                   PaletteColour colour);

// Writes the frames given to add_frame to `path` as one looping GIF: through a temporary file
// beside it, renamed into place by finish(), so a failed render leaves no partial GIF and keeps
// an earlier one. Every error (the file cannot be made, giflib fails) throws
// std::runtime_error naming `path`. One writer per thread.
class GifWriter {
  public:
    // `delay_centiseconds`: how long each frame shows (the GIF's unit is 1/100 s).
    GifWriter(std::filesystem::path path, int width, int height, int delay_centiseconds);
    ~GifWriter();  // without finish(): closes and removes the temporary file
    GifWriter(const GifWriter&) = delete;
    GifWriter& operator=(const GifWriter&) = delete;

    // `image` must have the size given to the constructor.
    void add_frame(const Image& image);
    // Ends the file and renames it into place.
    void finish();

  private:
    void write_header();  // the screen, the palette and the looping extension
    void fail(const char* what, int giflib_error) const;
    std::uint8_t index_of(std::uint32_t rgb);
    void close_quietly();

    std::filesystem::path path_;
    std::filesystem::path temporary_;
    int width_;
    int height_;
    int delay_centiseconds_;
    GifFileType* gif_ = nullptr;
    std::array<PaletteColour, 256> palette_;
    // Frames hold few distinct colours: each is searched once.
    std::unordered_map<std::uint32_t, std::uint8_t> nearest_;
    std::vector<std::uint8_t> row_;
};

}  // namespace cocotte::render
