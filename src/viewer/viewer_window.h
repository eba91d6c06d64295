#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "film/image.h"
#include "viewer/input_event.h"

struct SDL_Window;
struct SDL_Renderer;
struct SDL_Texture;

namespace glint {

// The viewer's window (SDL2): glint's frame scaled to it, an optional inset and the Dear ImGui
// panel drawn by SDL's own 2D renderer, so no OpenGL is needed. SDL's events come back as
// InputEvents.
class ViewerWindow {
  public:
    // Opens a window of `width` × `height`. Throws InputError when there is no display to show
    // it on, unless `headless` (a replay: SDL's offscreen or dummy video driver will do).
    ViewerWindow(const std::string& title, int width, int height, bool headless);
    ~ViewerWindow();
    ViewerWindow(const ViewerWindow&) = delete;
    ViewerWindow& operator=(const ViewerWindow&) = delete;

    // The events since the last call (without waiting), for the session; the panel sees them too.
    std::vector<InputEvent> poll();
    // Waits up to `milliseconds` for an event (a minimised window has nothing to draw).
    void wait(int milliseconds);
    void size(int& width, int& height) const;  // the drawable size in pixels
    const char* video_driver() const;

    // Draws `frame` (8-bit RGB, `width` × `height`) over the whole window, `inset` (if not
    // empty) in the top-right corner, then the panel `panel` builds with ImGui calls.
    void draw(const std::vector<uint8_t>& frame, int width, int height,
              const std::vector<uint8_t>& inset, int inset_size,
              const std::function<void()>& panel);
    // What draw() drew, as an image (for the README's picture and the tests); then shows it.
    Image capture() const;
    void present();

  private:
    SDL_Window* window_ = nullptr;
    SDL_Renderer* renderer_ = nullptr;
    SDL_Texture* frame_texture_ = nullptr;
    SDL_Texture* inset_texture_ = nullptr;
    SDL_Texture* font_texture_ = nullptr;
    int frame_width_ = 0, frame_height_ = 0, inset_size_ = 0;
    bool looking_ = false;  // a mouse button is held over the frame, not the panel
};

}  // namespace glint
