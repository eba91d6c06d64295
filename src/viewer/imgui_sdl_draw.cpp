#include "viewer/imgui_sdl_draw.h"

#include <SDL.h>
#include <imgui.h>

namespace glint {

SDL_Texture* create_imgui_font_texture(SDL_Renderer* renderer) {
    ImGuiIO& io = ImGui::GetIO();
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    SDL_Texture* texture = SDL_CreateTexture(renderer, SDL_PIXELFORMAT_RGBA32,
                                             SDL_TEXTUREACCESS_STATIC, width, height);
    if (!texture) return nullptr;
    SDL_UpdateTexture(texture, nullptr, pixels, 4 * width);
    SDL_SetTextureBlendMode(texture, SDL_BLENDMODE_BLEND);
    io.Fonts->SetTexID(static_cast<ImTextureID>(texture));
    return texture;
}

void draw_imgui(SDL_Renderer* renderer, SDL_Texture* font, const ImDrawData* data) {
    SDL_Rect old_clip;
    SDL_RenderGetClipRect(renderer, &old_clip);
    const ImVec2 origin = data->DisplayPos;
    for (int n = 0; n < data->CmdListsCount; ++n) {
        const ImDrawList* list = data->CmdLists[n];
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            if (cmd.UserCallback) {
                if (cmd.UserCallback != ImDrawCallback_ResetRenderState)
                    cmd.UserCallback(list, &cmd);
                continue;
            }
            const SDL_Rect clip{int(cmd.ClipRect.x - origin.x), int(cmd.ClipRect.y - origin.y),
                                int(cmd.ClipRect.z - cmd.ClipRect.x),
                                int(cmd.ClipRect.w - cmd.ClipRect.y)};
            if (clip.w <= 0 || clip.h <= 0) continue;
            SDL_RenderSetClipRect(renderer, &clip);
            const ImDrawVert* vertices = list->VtxBuffer.Data + cmd.VtxOffset;
            SDL_Texture* texture = cmd.TextureId ? static_cast<SDL_Texture*>(cmd.TextureId) : font;
            SDL_RenderGeometryRaw(
                renderer, texture, &vertices->pos.x, sizeof(ImDrawVert),
                reinterpret_cast<const SDL_Color*>(&vertices->col), sizeof(ImDrawVert),
                &vertices->uv.x, sizeof(ImDrawVert), list->VtxBuffer.Size - int(cmd.VtxOffset),
                list->IdxBuffer.Data + cmd.IdxOffset, int(cmd.ElemCount), sizeof(ImDrawIdx));
        }
    }
    SDL_RenderSetClipRect(renderer, old_clip.w > 0 ? &old_clip : nullptr);
}

}  // namespace glint
