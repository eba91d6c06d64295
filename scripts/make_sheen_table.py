#!/usr/bin/env python3
"""Prints the table in src/shading/sheen.h: the directional albedo E(mu, r) of glint's sheen lobe
(Charlie distribution, alpha = r^2, with Neubelt and Pettineo's visibility), integrated by the
midpoint rule over the hemisphere (512 steps in cos theta, 128 in phi over the symmetric half).
Rows: r = (k + 1) / 16; columns: mu = (i + 0.5) / 16.   python3 scripts/make_sheen_table.py"""
import math

N_MU = N_R = 16


def albedo(mu, r):
    inv_alpha = 1.0 / (r * r)
    wo = (math.sqrt(max(0.0, 1.0 - mu * mu)), 0.0, mu)
    n_theta, n_phi = 512, 128
    total = 0.0
    for i in range(n_theta):
        cos_i = (i + 0.5) / n_theta
        sin_i = math.sqrt(1.0 - cos_i * cos_i)
        for j in range(n_phi):
            phi = math.pi * (j + 0.5) / n_phi
            wi = (sin_i * math.cos(phi), sin_i * math.sin(phi), cos_i)
            h = [a + b for a, b in zip(wo, wi)]
            hz = h[2] / math.sqrt(sum(c * c for c in h))
            sin2_h = max(0.0, 1.0 - hz * hz)
            d = (2.0 + inv_alpha) * sin2_h ** (0.5 * inv_alpha) / (2.0 * math.pi)
            v = 1.0 / (4.0 * (cos_i + mu - cos_i * mu))
            total += d * v * cos_i
    return total * (1.0 / n_theta) * (math.pi / n_phi) * 2.0  # both halves of phi


for k in range(N_R):
    row = [albedo((i + 0.5) / N_MU, (k + 1) / N_R) for i in range(N_MU)]
    print("    " + ", ".join("%.4ff" % v for v in row) + ",")
