#include "film/pixel_filter.h"

#include "core/error.h"

namespace glint {

PixelFilter parse_pixel_filter(const std::string& name, const std::string& file,
                               const std::string& place) {
    if (name == "box") return PixelFilter::kBox;
    if (name == "gaussian") return PixelFilter::kGaussian;
    throw InputError(file, place, "unknown filter '" + name + "' (box, gaussian)");
}

}  // namespace glint
