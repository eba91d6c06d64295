#include "viewer/viewer_window.h"

#include <SDL.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>

#include "core/error.h"
#include "viewer/imgui_sdl_draw.h"

namespace glint {

namespace {

std::string key_name(SDL_Keycode key) {
    std::string name = SDL_GetKeyName(key);
    for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
    return name;
}

[[noreturn]] void sdl_failure(const char* what) {
    throw InputError("", "window", std::string(what) + ": " + SDL_GetError());
}

bool without_display(const char* driver) {
    return std::strcmp(driver, "offscreen") == 0 || std::strcmp(driver, "dummy") == 0;
}

void upload(SDL_Renderer* renderer, SDL_Texture*& texture, int& held_w, int& held_h,
            const std::vector<uint8_t>& rgb, int width, int height) {
    if (!texture || held_w != width || held_h != height) {
        if (texture) SDL_DestroyTexture(texture);
        texture = SDL_CreateTexture(renderer, SDL_PIXELFORMAT_RGB24, SDL_TEXTUREACCESS_STREAMING,
                                    width, height);
        if (!texture) sdl_failure("SDL_CreateTexture");
        held_w = width;
        held_h = height;
    }
    SDL_UpdateTexture(texture, nullptr, rgb.data(), width * 3);
}

}  // namespace

ViewerWindow::ViewerWindow(const std::string& title, int width, int height, bool headless) {
    const bool driver_chosen = std::getenv("SDL_VIDEODRIVER") != nullptr;
    const bool display_named = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
    if (!driver_chosen && !display_named) {
        if (!headless)
            throw InputError("", "display",
                             "no display to open a window on (DISPLAY and WAYLAND_DISPLAY are "
                             "not set); run glint view on a desktop, or headless with --replay "
                             "or --screenshot-at");
        // Straight to the offscreen driver: probing X11 and Wayland only prints complaints.
        SDL_SetHint(SDL_HINT_VIDEODRIVER, "offscreen");
    }
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_EVENTS) != 0) sdl_failure("no display (SDL_Init)");
    const char* driver = SDL_GetCurrentVideoDriver();
    if (!headless && !driver_chosen && driver && without_display(driver)) {
        SDL_Quit();
        throw InputError("", "display",
                         std::string("could not open the display ") +
                             (std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "") +
                             " (SDL fell back to its offscreen driver); run glint view on a "
                             "desktop, or headless with --replay or --screenshot-at");
    }
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                               height, SDL_WINDOW_RESIZABLE);
    if (!window_) sdl_failure("SDL_CreateWindow");
    // glint draws every pixel itself: SDL's renderer only scales one texture and the panel.
    renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_PRESENTVSYNC);
    if (!renderer_) renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
    if (!renderer_) sdl_failure("SDL_CreateRenderer");
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini written next to the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplSDL2_InitForSDLRenderer(window_);
    font_texture_ = create_imgui_font_texture(renderer_);
}

ViewerWindow::~ViewerWindow() {
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    for (SDL_Texture* t : {frame_texture_, inset_texture_, font_texture_})
        if (t) SDL_DestroyTexture(t);
    if (renderer_) SDL_DestroyRenderer(renderer_);
    if (window_) SDL_DestroyWindow(window_);
    SDL_Quit();
}

const char* ViewerWindow::video_driver() const { return SDL_GetCurrentVideoDriver(); }

void ViewerWindow::size(int& width, int& height) const {
    SDL_GetRendererOutputSize(renderer_, &width, &height);
}

std::vector<InputEvent> ViewerWindow::poll() {
    using Type = InputEvent::Type;
    std::vector<InputEvent> events;
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
        ImGui_ImplSDL2_ProcessEvent(&e);
        const ImGuiIO& io = ImGui::GetIO();
        switch (e.type) {
            case SDL_QUIT:
                events.push_back({.type = Type::kQuit});
                break;
            case SDL_KEYDOWN:
                if (!e.key.repeat && !io.WantCaptureKeyboard)
                    events.push_back({.type = Type::kKeyDown, .key = key_name(e.key.keysym.sym)});
                break;
            case SDL_KEYUP:
                events.push_back({.type = Type::kKeyUp, .key = key_name(e.key.keysym.sym)});
                break;
            case SDL_MOUSEBUTTONDOWN:
                if (!io.WantCaptureMouse) looking_ = true;
                break;
            case SDL_MOUSEBUTTONUP:
                looking_ = false;
                break;
            case SDL_MOUSEMOTION:
                if (looking_)
                    events.push_back({.type = Type::kMouseMotion,
                                      .dx = float(e.motion.xrel),
                                      .dy = float(e.motion.yrel),
                                      .looking = true});
                break;
            case SDL_MOUSEWHEEL:
                if (!io.WantCaptureMouse)
                    events.push_back({.type = Type::kWheel, .dy = float(e.wheel.y)});
                break;
            case SDL_WINDOWEVENT:
                if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) {
                    int w = 0, h = 0;
                    size(w, h);
                    events.push_back({.type = Type::kResize, .width = w, .height = h});
                } else if (e.window.event == SDL_WINDOWEVENT_MINIMIZED) {
                    events.push_back({.type = Type::kMinimize});
                } else if (e.window.event == SDL_WINDOWEVENT_RESTORED) {
                    events.push_back({.type = Type::kRestore});
                }
                break;
            default:
                break;
        }
    }
    return events;
}

void ViewerWindow::wait(int milliseconds) { SDL_WaitEventTimeout(nullptr, milliseconds); }

void ViewerWindow::draw(const std::vector<uint8_t>& frame, int width, int height,
                        const std::vector<uint8_t>& inset, int inset_size,
                        const std::function<void()>& panel) {
    int window_w = 0, window_h = 0;
    size(window_w, window_h);
    SDL_SetRenderDrawColor(renderer_, 0, 0, 0, 255);
    SDL_RenderClear(renderer_);
    if (window_w < 1 || window_h < 1) return;
    upload(renderer_, frame_texture_, frame_width_, frame_height_, frame, width, height);
    SDL_RenderCopy(renderer_, frame_texture_, nullptr, nullptr);
    if (!inset.empty()) {
        int held = inset_size;
        upload(renderer_, inset_texture_, inset_size_, held, inset, inset_size, inset_size);
        const int side = std::min(window_w, window_h) / 3;
        const SDL_Rect where{window_w - side - 8, 8, side, side};
        SDL_RenderCopy(renderer_, inset_texture_, nullptr, &where);
    }
    ImGui_ImplSDL2_NewFrame();
    ImGui::NewFrame();
    panel();
    ImGui::Render();
    draw_imgui(renderer_, font_texture_, ImGui::GetDrawData());
}

Image ViewerWindow::capture() const {
    int w = 0, h = 0;
    size(w, h);
    Image image(std::max(w, 1), std::max(h, 1));
    std::vector<uint8_t> rgb(size_t(image.width) * size_t(image.height) * 3);
    if (SDL_RenderReadPixels(renderer_, nullptr, SDL_PIXELFORMAT_RGB24, rgb.data(),
                             image.width * 3) != 0)
        sdl_failure("SDL_RenderReadPixels");
    for (size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = Color(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]) / 255.0f;
    return image;
}

void ViewerWindow::present() { SDL_RenderPresent(renderer_); }

}  // namespace glint
