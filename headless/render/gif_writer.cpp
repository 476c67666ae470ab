// The GIF encoder behind `cocotte render --gif`: giflib, one global palette, whole frames.
#include "gif_writer.hpp"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

#include <cocotte/views/theme.hpp>

namespace cocotte::render {
namespace {

PaletteColour from_imgui(ImU32 colour) {
    return PaletteColour{static_cast<std::uint8_t>((colour >> IM_COL32_R_SHIFT) & 0xFF),
                         static_cast<std::uint8_t>((colour >> IM_COL32_G_SHIFT) & 0xFF),
                         static_cast<std::uint8_t>((colour >> IM_COL32_B_SHIFT) & 0xFF)};
}

// `a` moved towards `b` by eighths/8, as an antialiased glyph edge mixes text and paper.
PaletteColour mix_eighths(PaletteColour a, PaletteColour b, int eighths) {
    const auto channel = [&](std::uint8_t x, std::uint8_t y) {
        return static_cast<std::uint8_t>((x * (8 - eighths) + y * eighths + 4) / 8);
    };
    return PaletteColour{channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

// 0..255 in bit-reversed order (0, 128, 64, 192, 32, ...): any first n of them spread evenly.
int bit_reversed(int i) {
    int reversed = 0;
    for (int bit = 0; bit < 8; ++bit) reversed |= ((i >> bit) & 1) << (7 - bit);
    return reversed;
}

struct ColourMapDeleter {
    void operator()(ColorMapObject* map) const { GifFreeMapObject(map); }
};

}  // namespace

std::array<PaletteColour, 256> gif_palette() {
    std::vector<PaletteColour> colours;
    const auto add = [&](PaletteColour c) {
        if (colours.size() < 256 && std::find(colours.begin(), colours.end(), c) == colours.end())
            colours.push_back(c);
    };
    const views::Theme& t = views::theme();
    // Background first: it is the GIF's background colour too (index 0).
    for (ImU32 c : {t.background, t.panel, t.panel_border, t.text, t.text_dim, t.axis, t.grid,
                    t.singleton, t.uncoloured_set, t.accepted, t.refused, t.artifact, t.classifier,
                    t.cursor, t.ground, t.static_body, t.kinematic_body, t.dynamic_body})
        add(from_imgui(c));
    // The sets' colours, lightened as the two-inputs fill (up to 0.6) and the domains (drawn at
    // domain_alpha over the white panel) draw them.
    for (float amount : {0.0f, 0.3f, 0.6f, 1.0f - t.domain_alpha}) {
        for (std::size_t i = 0; i < views::palette_size(); ++i)
            add(from_imgui(views::lighten(views::palette_colour(static_cast<int>(i)), amount)));
    }
    // Translucent marks on the white panel: the scene's bodies (85 %), refused merges (55 % on
    // the timeline, 80 % in the complexity view).
    const auto over_panel = [&](ImU32 colour, float alpha) {
        return from_imgui(views::lighten(colour, 1.0f - alpha));
    };
    for (ImU32 body : {t.static_body, t.kinematic_body, t.dynamic_body})
        add(over_panel(body, 0.85f));
    add(over_panel(t.refused, 0.55f));
    add(over_panel(t.refused, 0.8f));
    // Glyph edges: the text colours over the panel and the background.
    for (ImU32 ink : {t.text, t.text_dim}) {
        for (ImU32 paper : {t.panel, t.background}) {
            for (int eighths = 1; eighths < 8; ++eighths)
                add(mix_eighths(from_imgui(ink), from_imgui(paper), eighths));
        }
    }
    // The scene's bodies and anything else: a coarse cube, then greys.
    const std::uint8_t levels[] = {0, 64, 128, 191, 255};
    for (std::uint8_t r : levels) {
        for (std::uint8_t g : levels) {
            for (std::uint8_t b : levels) add(PaletteColour{r, g, b});
        }
    }
    for (int i = 0; i < 256; ++i) {
        const auto v = static_cast<std::uint8_t>(bit_reversed(i));
        add(PaletteColour{v, v, v});
    }
    std::array<PaletteColour, 256> palette{};
    std::copy(colours.begin(), colours.end(), palette.begin());
    return palette;
}

std::uint8_t nearest_palette_index(const std::array<PaletteColour, 256>& palette,
                                   PaletteColour colour) {
    int best = 0;
    int best_distance = 1 << 30;
    for (int i = 0; i < 256; ++i) {
        const PaletteColour& p = palette[static_cast<std::size_t>(i)];
        const int dr = p.r - colour.r, dg = p.g - colour.g, db = p.b - colour.b;
        const int distance = dr * dr + dg * dg + db * db;
        if (distance < best_distance) {
            best = i;
            best_distance = distance;
        }
    }
    return static_cast<std::uint8_t>(best);
}

GifWriter::GifWriter(std::filesystem::path path, int width, int height, int delay_centiseconds)
    : path_(std::move(path)),
      width_(width),
      height_(height),
      delay_centiseconds_(delay_centiseconds),
      palette_(gif_palette()),
      row_(static_cast<std::size_t>(width)) {
    temporary_ = path_;
    temporary_ += ".tmp-" + std::to_string(static_cast<long>(getpid()));
    // Opened here rather than by EGifOpenFileName, which makes the file readable by its owner
    // only: the GIF gets the umask's permissions, as the PNG frames do.
    const int fd = open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) {
        throw std::runtime_error("cannot write the GIF " + path_.string() + ": " +
                                 std::strerror(errno));
    }
    int error = 0;
    gif_ = EGifOpenFileHandle(fd, &error);  // closes fd with the file from now on
    if (gif_ == nullptr) {
        close(fd);
        std::error_code ignored;
        std::filesystem::remove(temporary_, ignored);
        throw std::runtime_error("cannot write the GIF " + path_.string() + ": " +
                                 GifErrorString(error));
    }
    try {
        write_header();
    } catch (...) {
        close_quietly();  // no destructor runs after a constructor throws
        throw;
    }
}

void GifWriter::write_header() {
    // Extensions (the frame delay, looping) need GIF89a; streamed, giflib cannot tell by itself.
    EGifSetGifVersion(gif_, true);
    GifColorType colours[256];
    for (std::size_t i = 0; i < 256; ++i)
        colours[i] = GifColorType{palette_[i].r, palette_[i].g, palette_[i].b};
    const std::unique_ptr<ColorMapObject, ColourMapDeleter> map(GifMakeMapObject(256, colours));
    if (!map) fail("no memory for the colour map", E_GIF_ERR_NOT_ENOUGH_MEM);
    // EGifPutScreenDesc copies the map.
    if (EGifPutScreenDesc(gif_, width_, height_, 8, 0, map.get()) == GIF_ERROR)
        fail("the screen descriptor", gif_->Error);
    // Netscape's application extension: loop forever.
    static const char kNetscape[] = "NETSCAPE2.0";
    const unsigned char loop_forever[] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 11, kNetscape) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 3, loop_forever) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif_) == GIF_ERROR)
        fail("the looping extension", gif_->Error);
}

GifWriter::~GifWriter() {
    close_quietly();
}

void GifWriter::close_quietly() {
    if (gif_ == nullptr) return;
    int ignored = 0;
    EGifCloseFile(gif_, &ignored);
    gif_ = nullptr;
    std::error_code error;
    std::filesystem::remove(temporary_, error);
}

void GifWriter::fail(const char* what, int giflib_error) const {
    throw std::runtime_error("cannot write the GIF " + path_.string() + ": giflib failed on " +
                             what + " (" + GifErrorString(giflib_error) + ")");
}

std::uint8_t GifWriter::index_of(std::uint32_t rgb) {
    const auto it = nearest_.find(rgb);
    if (it != nearest_.end()) return it->second;
    const PaletteColour colour{static_cast<std::uint8_t>(rgb >> 16),
                               static_cast<std::uint8_t>(rgb >> 8), static_cast<std::uint8_t>(rgb)};
    const std::uint8_t index = nearest_palette_index(palette_, colour);
    nearest_.emplace(rgb, index);
    return index;
}

void GifWriter::add_frame(const Image& image) {
    if (gif_ == nullptr) throw std::logic_error("GifWriter::add_frame after finish");
    if (image.width != width_ || image.height != height_) {
        throw std::invalid_argument("cannot write the GIF " + path_.string() + ": a frame of " +
                                    std::to_string(image.width) + "x" +
                                    std::to_string(image.height) + " in a GIF of " +
                                    std::to_string(width_) + "x" + std::to_string(height_));
    }
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.UserInputFlag = false;
    control.DelayTime = delay_centiseconds_;
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    const std::size_t length = EGifGCBToExtension(&control, extension);
    if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension) ==
        GIF_ERROR)
        fail("a frame's delay", gif_->Error);
    if (EGifPutImageDesc(gif_, 0, 0, width_, height_, false, nullptr) == GIF_ERROR)
        fail("an image descriptor", gif_->Error);
    // Runs of one colour are the rule in UI frames: the last lookup is remembered.
    std::uint32_t last_rgb = 0xFFFFFFFF;
    std::uint8_t last_index = 0;
    for (int y = 0; y < height_; ++y) {
        const std::uint8_t* pixel =
            image.rgba.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) * 4;
        for (int x = 0; x < width_; ++x, pixel += 4) {
            const std::uint32_t rgb = (std::uint32_t{pixel[0]} << 16) |
                                      (std::uint32_t{pixel[1]} << 8) | std::uint32_t{pixel[2]};
            if (rgb != last_rgb) {
                last_rgb = rgb;
                last_index = index_of(rgb);
            }
            row_[static_cast<std::size_t>(x)] = last_index;
        }
        if (EGifPutLine(gif_, row_.data(), width_) == GIF_ERROR) fail("a row", gif_->Error);
    }
}

void GifWriter::finish() {
    if (gif_ == nullptr) throw std::logic_error("GifWriter::finish twice");
    int error = 0;
    const int closed = EGifCloseFile(gif_, &error);  // frees gif_ even when it fails
    gif_ = nullptr;
    std::error_code ignored;
    if (closed == GIF_ERROR) {
        std::filesystem::remove(temporary_, ignored);
        fail("closing the file", error);
    }
    std::error_code renamed;
    std::filesystem::rename(temporary_, path_, renamed);
    if (renamed) {
        std::filesystem::remove(temporary_, ignored);
        throw std::runtime_error("cannot write the GIF " + path_.string() + ": " +
                                 renamed.message());
    }
}

}  // namespace cocotte::render
