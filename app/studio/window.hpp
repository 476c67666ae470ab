// The studio's window: GLFW, an OpenGL 2 compatibility context and Dear ImGui with its GLFW and
// OpenGL 2 backends (the renderer `cocotte render` uses under OSMesa, so pixels match).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;
struct ImGuiIO;

namespace cocotte::studio {

struct Pixels {
    int width = 0;
    int height = 0;
    std::vector<unsigned char> rgba;  // top row first
};

// Owns, in construction order, the GLFW library, the window and its context, the ImGui
// context and both backends; the destructor releases them in reverse. Throws
// std::runtime_error when there is no display or no OpenGL.
class Window {
  public:
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    bool should_close() const;
    void request_close();
    static constexpr double kMaxFramesPerSecond = 60.0;

    // Poll events (waiting out the rest of a 1/60 s frame) and start an ImGui frame.
    // `before_new_frame` runs after the backends have filled ImGui's io from GLFW and before
    // ImGui::NewFrame: where a script's input and a fixed time step replace them.
    void begin_frame(const std::function<void(ImGuiIO&)>& before_new_frame = {});
    // Render ImGui's draw data into the back buffer (not yet shown).
    void render();
    void swap();
    // The back buffer as just rendered; call between render() and swap().
    Pixels read_pixels() const;

    int width() const;  // in screen coordinates
    int height() const;
    // Rebuilds the font atlas at `scale` and scales the style: crisp text on projectors.
    void set_ui_scale(float scale);
    float ui_scale() const { return ui_scale_; }
    GLFWwindow* handle() const { return window_.get(); }
    // The paths of the files dropped on the window since the last call (GLFW's drop callback,
    // filled while events are polled).
    std::vector<std::string> take_dropped_files();

  private:
    struct GlfwLibrary {
        GlfwLibrary();
        ~GlfwLibrary();
    };
    struct WindowDeleter {
        void operator()(GLFWwindow* window) const;
    };
    struct ImGuiSetup {
        explicit ImGuiSetup(GLFWwindow* window);
        ~ImGuiSetup();
    };

    GlfwLibrary library_;
    std::unique_ptr<GLFWwindow, WindowDeleter> window_;
    std::unique_ptr<ImGuiSetup> imgui_;
    float ui_scale_ = 0.0f;
    std::vector<std::string> dropped_files_;
    double last_frame_start_ = 0.0;  // glfwGetTime()
};

// The views' theme font (assets/fonts, else the system's DejaVu Sans) at `scale` times its
// size, else ImGui's own font. Call between frames.
void load_font(float scale);

}  // namespace cocotte::studio
