// GLFW window + OpenGL 2 context + ImGui backends, each acquired and released in RAII order.
#include "window.hpp"

#include <cocotte/gl2/gl2_renderer.hpp>

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <cocotte/views/fonts.hpp>
#include <cocotte/views/theme.hpp>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace cocotte::studio {
namespace {

// Where Debian's fonts-dejavu puts the same file, for a studio run away from the source tree.
constexpr const char* kSystemFontsDir = "/usr/share/fonts/truetype/dejavu";

std::string glfw_error() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description != nullptr ? description : "unknown GLFW error";
}

// The views' light theme carried into the widgets, so panels and plots look like one app.
void apply_style() {
    ImGui::StyleColorsLight();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 4.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.WindowBorderSize = 1.0f;
    style.Colors[ImGuiCol_WindowBg] = ImColor(views::theme().panel);
    style.Colors[ImGuiCol_Text] = ImColor(views::theme().text);
    // Light's frames are nearly white: on the white panel the sliders would be invisible.
    style.Colors[ImGuiCol_FrameBg] = ImColor(232, 231, 226);
    style.Colors[ImGuiCol_FrameBgHovered] = ImColor(220, 226, 236);
    style.Colors[ImGuiCol_FrameBgActive] = ImColor(205, 216, 234);
    style.FrameBorderSize = 1.0f;
}

}  // namespace

void load_font(float scale) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    std::vector<std::filesystem::path> dirs = views::theme_font_dirs();
    dirs.emplace_back(kSystemFontsDir);
    std::filesystem::path dir;
    try {
        dir = views::find_theme_fonts_dir(dirs);
    } catch (const std::runtime_error& error) {
        // A studio without its font still works: say so once, and draw with ImGui's own.
        static bool warned = false;
        if (!warned) std::cerr << "cocotte-studio: warning: " << error.what() << "\n";
        warned = true;
    }
    if (!dir.empty()) {
        // At scale 1 exactly the call `cocotte render` makes, so the views' pixels match.
        if (scale == 1.0f) {
            views::add_theme_font(io, dir.string());
            return;
        }
        ImFontConfig config;
        config.PixelSnapH = true;
        const std::filesystem::path file = dir / views::kThemeFontFile;
        if (io.Fonts->AddFontFromFileTTF(file.c_str(), views::kThemeFontSize * scale, &config,
                                         views::glyph_ranges()) != nullptr) {
            return;
        }
    }
    ImFontConfig config;
    config.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&config);
}

Window::GlfwLibrary::GlfwLibrary() {
    if (glfwInit() != GLFW_TRUE) {
        throw std::runtime_error("cannot open a window (" + glfw_error() +
                                 "); without a display, use `cocotte render`");
    }
}

Window::GlfwLibrary::~GlfwLibrary() {
    glfwTerminate();
}

void Window::WindowDeleter::operator()(GLFWwindow* window) const {
    glfwDestroyWindow(window);
}

Window::ImGuiSetup::ImGuiSetup(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the studio's own settings file holds the layout
    apply_style();
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true) || !ImGui_ImplOpenGL2_Init()) {
        ImGui::DestroyContext();
        throw std::runtime_error("cannot initialise the ImGui backends");
    }
    gl2::enable_large_meshes();
}

Window::ImGuiSetup::~ImGuiSetup() {
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

Window::Window(int width, int height, const std::string& title) {
    // A 2.1 compatibility context: what the opengl2 backend needs, on every driver.
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    window_.reset(glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr));
    if (!window_) throw std::runtime_error("cannot create the window: " + glfw_error());
    glfwMakeContextCurrent(window_.get());
    glfwSwapInterval(1);
    imgui_ = std::make_unique<ImGuiSetup>(window_.get());
    set_ui_scale(1.0f);
    // ImGui's GLFW backend sets no user pointer and no drop callback: both are the window's.
    glfwSetWindowUserPointer(window_.get(), this);
    glfwSetDropCallback(window_.get(), [](GLFWwindow* window, int count, const char** paths) {
        auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window));
        for (int i = 0; i < count; ++i) self->dropped_files_.emplace_back(paths[i]);
    });
}

std::vector<std::string> Window::take_dropped_files() {
    return std::exchange(dropped_files_, {});
}

Window::~Window() {
    imgui_.reset();  // before the context goes with the window
}

bool Window::should_close() const {
    return glfwWindowShouldClose(window_.get()) != 0;
}

void Window::request_close() {
    glfwSetWindowShouldClose(window_.get(), GLFW_TRUE);
}

void Window::begin_frame(const std::function<void(ImGuiIO&)>& before_new_frame) {
    // At most kMaxFramesPerSecond: without vsync (Xvfb, some drivers) an unthrottled loop
    // would take a whole core from the learner's worker thread. Input still wakes it at once.
    const double frame_start_due = last_frame_start_ + 1.0 / kMaxFramesPerSecond;
    glfwPollEvents();
    for (double now = glfwGetTime(); now < frame_start_due; now = glfwGetTime()) {
        glfwWaitEventsTimeout(frame_start_due - now);
    }
    last_frame_start_ = glfwGetTime();
    ImGui_ImplOpenGL2_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (before_new_frame) before_new_frame(ImGui::GetIO());
    ImGui::NewFrame();
}

void Window::render() {
    ImGui::Render();
    int fb_width = 0;
    int fb_height = 0;
    glfwGetFramebufferSize(window_.get(), &fb_width, &fb_height);
    glViewport(0, 0, fb_width, fb_height);
    const ImVec4 clear = ImColor(views::theme().background);
    glClearColor(clear.x, clear.y, clear.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    gl2::render_draw_data(ImGui::GetDrawData());
}

void Window::swap() {
    glfwSwapBuffers(window_.get());
}

Pixels Window::read_pixels() const {
    Pixels pixels;
    glfwGetFramebufferSize(window_.get(), &pixels.width, &pixels.height);
    const auto row = static_cast<std::size_t>(pixels.width) * 4;
    std::vector<unsigned char> bottom_up(row * static_cast<std::size_t>(pixels.height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, pixels.width, pixels.height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    // GL's rows start at the bottom; PNG's at the top.
    pixels.rgba.resize(bottom_up.size());
    for (int y = 0; y < pixels.height; ++y) {
        std::memcpy(pixels.rgba.data() + static_cast<std::size_t>(y) * row,
                    bottom_up.data() + static_cast<std::size_t>(pixels.height - 1 - y) * row, row);
    }
    return pixels;
}

int Window::width() const {
    int w = 0;
    int h = 0;
    glfwGetWindowSize(window_.get(), &w, &h);
    return w;
}

int Window::height() const {
    int w = 0;
    int h = 0;
    glfwGetWindowSize(window_.get(), &w, &h);
    return h;
}

void Window::set_ui_scale(float scale) {
    if (scale == ui_scale_) return;
    ui_scale_ = scale;
    load_font(scale);
    ImGui_ImplOpenGL2_DestroyFontsTexture();
    ImGui_ImplOpenGL2_CreateFontsTexture();
    apply_style();
    ImGui::GetStyle().ScaleAllSizes(scale);
}

}  // namespace cocotte::studio
