#pragma once

struct SDL_Renderer;
struct SDL_Texture;
struct ImDrawData;

namespace glint {

// Dear ImGui's output through SDL's 2D renderer. Debian's libimgui has the SDL2 platform
// backend but not the SDL_Renderer one (that ships only as an example source), and the panel
// needs no more than its font atlas as a texture and triangles with clip rectangles.
SDL_Texture* create_imgui_font_texture(SDL_Renderer* renderer);
void draw_imgui(SDL_Renderer* renderer, SDL_Texture* font, const ImDrawData* data);

}  // namespace glint
