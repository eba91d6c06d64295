#!/usr/bin/env python3
"""Writes the Cornell box of ../shared/scenes/cornell-box as a pbrt-v4 scene with the settings of
glint's path-tracing comparison: the same pinhole camera, Lambertian materials and one-sided
area light, a one-pixel box filter, path tracing without regularisation.

    cornell_to_pbrt.py CORNELL.obj OUT.pbrt [--size 512] [--max-depth 5] [--sampler zsobol]
"""
import argparse
import os


def read_mtl(path):
    materials, current = {}, None
    for line in open(path):
        words = line.split()
        if not words:
            continue
        if words[0] == "newmtl":
            current = materials.setdefault(words[1], {})
        elif words[0] in ("Kd", "Ke") and current is not None:
            current[words[0]] = [float(w) for w in words[1:4]]
    return materials


def read_obj(path):
    """Faces grouped by material, as lists of 1-based vertex indices."""
    vertices, groups, material = [], {}, None
    mtllib = None
    for line in open(path):
        words = line.split()
        if not words:
            continue
        if words[0] == "v":
            vertices.append([float(w) for w in words[1:4]])
        elif words[0] == "usemtl":
            material = words[1]
        elif words[0] == "mtllib":
            mtllib = words[1]
        elif words[0] == "f":
            corners = [int(w.split("/")[0]) for w in words[1:]]
            corners = [c if c > 0 else len(vertices) + 1 + c for c in corners]
            groups.setdefault(material, []).append(corners)
    return vertices, groups, mtllib


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("obj")
    parser.add_argument("out")
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--max-depth", type=int, default=5)
    parser.add_argument("--sampler", default="zsobol")
    args = parser.parse_args()
    vertices, groups, mtllib = read_obj(args.obj)
    materials = read_mtl(os.path.join(os.path.dirname(args.obj), mtllib))
    fmt = lambda values: " ".join("%.6g" % v for v in values)
    out = open(args.out, "w")
    # pbrt's camera space is left-handed; mirroring x gives glint's (right-handed) image.
    out.write("Scale -1 1 1\n")
    out.write("LookAt 278 273 -800  278 273 0  0 1 0\n")
    out.write('Camera "perspective" "float fov" [ 39.3077 ]\n')
    out.write('Sampler "%s" "integer pixelsamples" [ 16 ]\n' % args.sampler)
    out.write('Integrator "path" "integer maxdepth" [ %d ] "bool regularize" false\n' % args.max_depth)
    out.write('PixelFilter "box" "float xradius" [ 0.5 ] "float yradius" [ 0.5 ]\n')
    out.write('Film "rgb" "integer xresolution" [ %d ] "integer yresolution" [ %d ] '
              '"string filename" "cornell.exr"\n' % (args.size, args.size))
    out.write("WorldBegin\n")
    for name, faces in groups.items():
        m = materials[name]
        used = sorted({c for f in faces for c in f})
        local = {c: i for i, c in enumerate(used)}
        indices = []
        for f in faces:  # fan-triangulate the (planar, convex) quads
            for i in range(1, len(f) - 1):
                indices += [local[f[0]], local[f[i]], local[f[i + 1]]]
        out.write("AttributeBegin\n")
        if "Ke" in m and max(m["Ke"]) > 0:
            out.write('  AreaLightSource "diffuse" "rgb L" [ %s ]\n' % fmt(m["Ke"]))
        out.write('  Material "diffuse" "rgb reflectance" [ %s ]\n' % fmt(m["Kd"]))
        out.write('  Shape "trianglemesh" "point3 P" [ %s ] "integer indices" [ %s ]\n'
                  % (fmt(v for c in used for v in vertices[c - 1]), " ".join(map(str, indices))))
        out.write("AttributeEnd\n")


if __name__ == "__main__":
    main()
