#include "support/bumpy_torus.h"

#include <cmath>

namespace glint {

TriangleMesh make_bumpy_torus(int nu, int nv) {
    TriangleMesh mesh;
    mesh.name = "bumpy torus";
    mesh.positions.reserve(size_t(nu) * size_t(nv));
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            double u = 2.0 * M_PI * i / nu, v = 2.0 * M_PI * j / nv;
            double r = 0.35 * (1.0 + 0.15 * std::sin(8.0 * u) * std::sin(6.0 * v));
            mesh.positions.emplace_back(float((1.0 + r * std::cos(v)) * std::cos(u)),
                                        float(r * std::sin(v)),
                                        float((1.0 + r * std::cos(v)) * std::sin(u)));
        }
    auto index = [&](int i, int j) { return uint32_t((i % nu) * nv + (j % nv)); };
    mesh.indices.reserve(6 * size_t(nu) * size_t(nv));
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                     d = index(i, j + 1);
            // Wound so that the normals point out of the tube.
            mesh.indices.insert(mesh.indices.end(), {a, c, b, a, d, c});
        }
    return mesh;
}

}  // namespace glint
