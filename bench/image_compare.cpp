// Compares a rendered image with a reference, for the path-tracing comparison with Cycles and
// pbrt-v4 (bench/README.md): relative mean squared error over every pixel and channel,
//   relMSE = mean((v − r)² / (r² + 0.01)),
// and each image's mean per channel (the converged images of two renderers should agree).
//   image_compare IMAGE REFERENCE [--mask-differs-from BACKGROUND]    (EXR or PFM, by extension)
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "io/image_io.h"

namespace {

glint::Image read_any(const std::string& path) {
    bool pfm = path.size() > 4 && path.substr(path.size() - 4) == ".pfm";
    return pfm ? glint::read_pfm(path) : glint::read_exr(path);
}

}  // namespace

int main(int argc, char** argv) {
    // --mask-differs-from BACKGROUND: only the pixels where either image differs from BACKGROUND
    // (the bare environment through the same camera): the object, without the sky around it.
    const bool masked = argc == 5 && std::string(argv[3]) == "--mask-differs-from";
    if (argc != 3 && !masked) {
        fmt::print(stderr,
                   "usage: image_compare IMAGE REFERENCE [--mask-differs-from BACKGROUND]\n");
        return 2;
    }
    try {
        glint::Image image = read_any(argv[1]), reference = read_any(argv[2]);
        glint::Image background = masked ? read_any(argv[4]) : reference;
        auto same_size = [](const glint::Image& a, const glint::Image& b) {
            return a.width == b.width && a.height == b.height;
        };
        if (!same_size(image, reference) || !same_size(background, reference)) {
            fmt::print(stderr, "image_compare: {}x{} against {}x{}\n", image.width, image.height,
                       reference.width, reference.height);
            return 2;
        }
        auto differs = [](glint::Color a, glint::Color b) {
            for (int c = 0; c < 3; ++c)
                if (std::fabs(a[c] - b[c]) > 1e-3f * (1.0f + std::fabs(b[c]))) return true;
            return false;
        };
        double relmse = 0.0, mean_image[3] = {}, mean_reference[3] = {}, n = 0.0;
        for (size_t i = 0; i < image.pixels.size(); ++i) {
            if (masked && !differs(image.pixels[i], background.pixels[i]) &&
                !differs(reference.pixels[i], background.pixels[i]))
                continue;
            n += 1.0;
            for (int c = 0; c < 3; ++c) {
                double v = image.pixels[i][c], r = reference.pixels[i][c];
                relmse += (v - r) * (v - r) / (r * r + 0.01);
                mean_image[c] += v;
                mean_reference[c] += r;
            }
        }
        n = std::max(n, 1.0);
        fmt::print("relmse {:.6g} mean {:.5f} {:.5f} {:.5f} reference {:.5f} {:.5f} {:.5f}\n",
                   relmse / (3.0 * n), mean_image[0] / n, mean_image[1] / n, mean_image[2] / n,
                   mean_reference[0] / n, mean_reference[1] / n, mean_reference[2] / n);
    } catch (const glint::InputError& e) {
        fmt::print(stderr, "image_compare: {}\n", e.what());
        return 2;
    }
    return 0;
}
