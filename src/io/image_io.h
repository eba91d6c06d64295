#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "film/image.h"
#include "film/image_layers.h"
#include "film/tone_map.h"
#include "scene/texture.h"

namespace glint {

struct ImageWriteOptions {
    float exposure = 0.0f;               // stops; PNG only
    ToneMap tone_map = ToneMap::kClamp;  // PNG only
    bool exr_half = false;               // EXR channels as half instead of float
    bool png_linear = false;  // PNG: clamped linear values, floor(v·255 + ½), nothing else
    bool dither = false;      // PNG: ordered dither before quantising, against banding
};

// Writes PNG (8-bit sRGB), EXR (linear) or PFM (linear float), chosen by the file extension;
// `layers` (AOVs) become more channels of the EXR (R, G, B, then albedo.R, …, Z, …).
// Throws InputError for an unknown extension, layers outside an EXR or a file that cannot be
// written.
void write_image(const std::string& path, const Image& image, const ImageWriteOptions& options,
                 std::span<const ImageLayer> layers = {});
// Before the work that makes an image: its format is one write_image knows (an EXR where there
// are layers), and the path can be written (prepare_output: missing folders are created).
void check_image_output(const std::string& path, bool layers = false);

// Reads a PFM file (used by tests and tools to check linear output).
Image read_pfm(const std::string& path);
// Reads the R, G and B channels of an EXR file (half or float; missing channels read as 0), as
// other renderers write them, for comparisons against references.
Image read_exr(const std::string& path);
// The names of an EXR file's channels, and one channel's values (rows from the top); throws
// InputError for a channel the file does not have.
std::vector<std::string> read_exr_channel_names(const std::string& path);
std::vector<float> read_exr_channel(const std::string& path, const std::string& channel);

// Decodes PNG or JPEG bytes into linear RGBA; colour data is sRGB-decoded, alpha stays linear.
// `source` names the data in error messages. Throws InputError on undecodable data.
Texture decode_texture(const uint8_t* data, size_t size, const std::string& source, bool srgb);
Texture read_texture(const std::string& path, bool srgb);

}  // namespace glint
