#!/usr/bin/env python3
"""Writes scenes/sky.hdr: a procedural daylight sky as an equirectangular Radiance RGBE map.

glint's own work, released under CC0 like the rest of scenes/. The map follows glint's
convention (scene/environment.h): the centre column looks along +x, a quarter to the right
along +z, the top row straight up. A blue sky brightening towards the horizon, a dim ground
below it and a small sun disk 35 degrees up, towards +x and -z, bright enough to cast shadows.

    python3 scripts/make_sky.py [OUTPUT] [WIDTH]
"""
import math
import sys


def sky_radiance(d, sun, sun_cos):
    x, y, z = d
    if y < 0.0:  # ground: a dim warm grey, darker straight down
        g = 0.18 + 0.12 * (1.0 + y)
        return (g * 1.0, g * 0.9, g * 0.8)
    t = math.sqrt(y)
    zenith, horizon = (0.20, 0.38, 0.85), (0.85, 0.90, 1.00)
    c = [h + (zc - h) * t for zc, h in zip(zenith, horizon)]
    cos_sun = x * sun[0] + y * sun[1] + z * sun[2]
    glow = 0.6 * max(0.0, cos_sun) ** 32  # a halo round the sun
    c = [v + glow * w for v, w in zip(c, (1.0, 0.9, 0.7))]
    if cos_sun >= sun_cos:
        c = [v + s for v, s in zip(c, (3000.0, 2800.0, 2500.0))]
    return tuple(c)


def rgbe(c):
    v = max(c)
    if v < 1e-32:
        return b"\0\0\0\0"
    m, e = math.frexp(v)
    scale = m * 256.0 / v
    return bytes([min(255, int(c[0] * scale)), min(255, int(c[1] * scale)),
                  min(255, int(c[2] * scale)), e + 128])


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "scenes/sky.hdr"
    width = int(sys.argv[2]) if len(sys.argv) > 2 else 256
    height = width // 2
    elevation, azimuth = math.radians(35.0), math.radians(-40.0)  # azimuth from +x towards +z
    sun = (math.cos(elevation) * math.cos(azimuth), math.sin(elevation),
           math.cos(elevation) * math.sin(azimuth))
    sun_cos = math.cos(math.radians(1.5))
    samples = 4  # per axis, so the sun's rim is antialiased
    rows = []
    for j in range(height):
        row = bytearray()
        for i in range(width):
            acc = [0.0, 0.0, 0.0]
            for sj in range(samples):
                for si in range(samples):
                    u = (i + (si + 0.5) / samples) / width
                    v = (j + (sj + 0.5) / samples) / height
                    phi, theta = 2.0 * math.pi * (u - 0.5), math.pi * v
                    d = (math.sin(theta) * math.cos(phi), math.cos(theta),
                         math.sin(theta) * math.sin(phi))
                    acc = [a + b for a, b in zip(acc, sky_radiance(d, sun, sun_cos))]
            row += rgbe([a / samples ** 2 for a in acc])
        rows.append(bytes(row))
    with open(out, "wb") as f:
        f.write(b"#?RADIANCE\n# glint procedural sky (scripts/make_sky.py), CC0\n"
                b"FORMAT=32-bit_rle_rgbe\n\n")
        f.write(("-Y %d +X %d\n" % (height, width)).encode())
        for r in rows:
            f.write(r)


if __name__ == "__main__":
    main()
