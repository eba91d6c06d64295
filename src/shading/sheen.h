#pragma once

#include <cmath>

#include "core/math.h"

namespace glint {

// glTF's sheen (KHR_materials_sheen): the Charlie distribution of fibre normals,
// D(h) = (2 + 1/α)·sin^(1/α) θh / 2π with α = roughness², and Neubelt and Pettineo's visibility
// V = 1 / (4 (cos θi + cos θo − cos θi cos θo)); f = D·V.

inline constexpr float kMinSheenRoughness = 0.0625f;  // the table's first row

// The directional albedo E(cos θ, roughness) of D·V, from scripts/make_sheen_table.py: how much
// of the light arriving at cos θ the fibres reflect, and so how much they take from the layer
// beneath (glTF's albedo scaling, 1 − max(sheen colour)·E).
GLINT_HD inline float sheen_albedo(float cos_theta, float roughness) {
    // A local, not a namespace-scope table: device code has no storage for host constants.
    constexpr float kTable[16][16] = {
        2.7438f, 0.7294f, 0.1846f, 0.0404f, 0.0073f, 0.0010f, 0.0001f, 0.0000f, 0.0000f, 0.0000f,
        0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 2.0084f, 1.0102f, 0.5275f, 0.2715f,
        0.1351f, 0.0640f, 0.0285f, 0.0118f, 0.0044f, 0.0015f, 0.0004f, 0.0001f, 0.0000f, 0.0000f,
        0.0000f, 0.0000f, 1.5553f, 0.9665f, 0.6265f, 0.4078f, 0.2629f, 0.1664f, 0.1026f, 0.0612f,
        0.0350f, 0.0190f, 0.0096f, 0.0044f, 0.0018f, 0.0006f, 0.0001f, 0.0000f, 1.2768f, 0.8834f,
        0.6364f, 0.4628f, 0.3359f, 0.2417f, 0.1716f, 0.1195f, 0.0813f, 0.0535f, 0.0339f, 0.0203f,
        0.0113f, 0.0056f, 0.0023f, 0.0006f, 1.0927f, 0.8070f, 0.6190f, 0.4801f, 0.3730f, 0.2886f,
        0.2215f, 0.1680f, 0.1253f, 0.0916f, 0.0651f, 0.0447f, 0.0291f, 0.0176f, 0.0095f, 0.0039f,
        0.9640f, 0.7436f, 0.5946f, 0.4811f, 0.3905f, 0.3165f, 0.2552f, 0.2042f, 0.1615f, 0.1258f,
        0.0961f, 0.0715f, 0.0513f, 0.0349f, 0.0219f, 0.0118f, 0.8702f, 0.6924f, 0.5700f, 0.4750f,
        0.3976f, 0.3328f, 0.2777f, 0.2304f, 0.1896f, 0.1542f, 0.1236f, 0.0971f, 0.0743f, 0.0547f,
        0.0380f, 0.0239f, 0.7997f, 0.6510f, 0.5477f, 0.4664f, 0.3992f, 0.3420f, 0.2926f, 0.2492f,
        0.2110f, 0.1771f, 0.1470f, 0.1201f, 0.0961f, 0.0747f, 0.0557f, 0.0389f, 0.7454f, 0.6175f,
        0.5281f, 0.4572f, 0.3980f, 0.3471f, 0.3025f, 0.2629f, 0.2274f, 0.1954f, 0.1664f, 0.1400f,
        0.1159f, 0.0939f, 0.0737f, 0.0553f, 0.7027f, 0.5902f, 0.5112f, 0.4484f, 0.3955f, 0.3497f,
        0.3093f, 0.2730f, 0.2401f, 0.2100f, 0.1824f, 0.1570f, 0.1334f, 0.1114f, 0.0910f, 0.0719f,
        0.6686f, 0.5677f, 0.4968f, 0.4402f, 0.3924f, 0.3508f, 0.3138f, 0.2804f, 0.2499f, 0.2218f,
        0.1958f, 0.1714f, 0.1487f, 0.1272f, 0.1070f, 0.0878f, 0.6409f, 0.5490f, 0.4845f, 0.4329f,
        0.3892f, 0.3510f, 0.3170f, 0.2861f, 0.2577f, 0.2314f, 0.2068f, 0.1837f, 0.1619f, 0.1412f,
        0.1215f, 0.1026f, 0.6182f, 0.5334f, 0.4739f, 0.4264f, 0.3860f, 0.3508f, 0.3191f, 0.2904f,
        0.2639f, 0.2392f, 0.2161f, 0.1942f, 0.1735f, 0.1536f, 0.1346f, 0.1162f, 0.5993f, 0.5202f,
        0.4649f, 0.4206f, 0.3831f, 0.3502f, 0.3207f, 0.2938f, 0.2689f, 0.2457f, 0.2239f, 0.2032f,
        0.1834f, 0.1645f, 0.1462f, 0.1285f, 0.5835f, 0.5091f, 0.4571f, 0.4155f, 0.3803f, 0.3494f,
        0.3217f, 0.2964f, 0.2730f, 0.2511f, 0.2305f, 0.2109f, 0.1921f, 0.1740f, 0.1565f, 0.1396f,
        0.5702f, 0.4996f, 0.4504f, 0.4111f, 0.3778f, 0.3487f, 0.3225f, 0.2986f, 0.2764f, 0.2557f,
        0.2361f, 0.2175f, 0.1996f, 0.1824f, 0.1657f, 0.1494f,
    };
    auto coordinate = [](float x, int& i, float& f) {
        x = glm::clamp(x, 0.0f, 15.0f);
        i = glm::min(int(x), 14);
        f = x - float(i);
    };
    int row, column;
    float fr, fc;
    coordinate(roughness * 16.0f - 1.0f, row, fr);
    coordinate(cos_theta * 16.0f - 0.5f, column, fc);
    auto at = [&](int r, int c) { return kTable[r][c]; };
    const float lower = at(row, column) + fc * (at(row, column + 1) - at(row, column));
    const float upper = at(row + 1, column) + fc * (at(row + 1, column + 1) - at(row + 1, column));
    return lower + fr * (upper - lower);
}

// f(wo, wi) of the sheen lobe, both directions above the surface (+z). At grazing angles D·V
// reflects more than arrives (E reaches 2.7); each direction whose E exceeds 1 scales the value by
// 1/E, which keeps the lobe reciprocal and its albedo at most 1.
GLINT_HD inline float sheen_value(float alpha, Vec3 wo, Vec3 wi) {
    const Vec3 h = glm::normalize(wo + wi);
    const float sin2_h = glm::max(0.0f, 1.0f - h.z * h.z);
    const float inv_alpha = 1.0f / alpha;
    const float d = (2.0f + inv_alpha) * std::pow(sin2_h, 0.5f * inv_alpha) / (2.0f * kPi);
    const float v = 1.0f / (4.0f * (wi.z + wo.z - wi.z * wo.z));
    const float roughness = std::sqrt(alpha);
    const float bound = 1.0f / (glm::max(1.0f, sheen_albedo(wo.z, roughness)) *
                                glm::max(1.0f, sheen_albedo(wi.z, roughness)));
    return d * v * bound;
}

}  // namespace glint
