"""Blender (Cycles) side of glint's glTF comparison: a glTF model imported with Blender's bundled
importer, lit only by an equirectangular environment map, seen by a pinhole camera given in glTF's
y-up coordinates; a one-pixel box filter, no denoising, no adaptive sampling, no clamping.

    blender -b --factory-startup -P gltf_cycles.py -- MODEL.gltf ENV.hdr OUT.exr WIDTH HEIGHT \
        SPP THREADS MAXDEPTH SEED EYE_X,Y,Z TARGET_X,Y,Z FOV_DEGREES

The importer turns glTF's +y up into Blender's +z (x, y, z) -> (x, -z, y); the camera is turned
the same way. Blender's equirectangular lookup for a z-up world is the one glint uses for y-up
(docs/scene-format.md, "Environment"), so one map lights both alike. MAXDEPTH counts scattering
events as glint does (cycles_render.py). Prints the render time in seconds.
"""
import math
import os
import sys

import bpy
import numpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cycles_render import render  # noqa: E402

# Blender 3.4's glTF importer still uses numpy.bool, which Debian 12's NumPy 1.24 no longer has.
if not hasattr(numpy, "bool"):
    numpy.bool = bool


def blender_point(text):
    x, y, z = (float(v) for v in text.split(","))
    return Vector((x, -z, y))


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    model, env, out, width, height, spp, threads, max_depth, seed, eye, target, fov = args
    scene = bpy.context.scene
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o, do_unlink=True)
    bpy.ops.import_scene.gltf(filepath=model)
    for o in list(scene.objects):  # the file's own cameras and lights are not in glint's render
        if o.type in ("CAMERA", "LIGHT"):
            bpy.data.objects.remove(o, do_unlink=True)

    world = bpy.data.worlds.new("environment")
    world.use_nodes = True
    nodes, links = world.node_tree.nodes, world.node_tree.links
    nodes.clear()
    texture = nodes.new("ShaderNodeTexEnvironment")
    texture.image = bpy.data.images.load(env)
    texture.interpolation = "Linear"
    background = nodes.new("ShaderNodeBackground")
    output = nodes.new("ShaderNodeOutputWorld")
    links.new(texture.outputs["Color"], background.inputs["Color"])
    links.new(background.outputs["Background"], output.inputs["Surface"])
    scene.world = world

    camera = bpy.data.cameras.new("camera")
    camera.sensor_fit = "VERTICAL"
    camera.angle_y = math.radians(float(fov))  # vertical, as glint's --fov
    camera.clip_start, camera.clip_end = 0.01, 10000.0
    camera_object = bpy.data.objects.new("camera", camera)
    scene.collection.objects.link(camera_object)
    camera_object.location = blender_point(eye)
    direction = blender_point(target) - camera_object.location
    camera_object.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
    scene.camera = camera_object

    render(scene, out, width, height, spp, threads, max_depth, seed)


main()
