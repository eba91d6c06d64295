"""Blender (Cycles) side of glint's glTF comparison: a glTF model imported with Blender's bundled
importer, lit only by an equirectangular environment map, seen by a pinhole camera given in glTF's
y-up coordinates; a one-pixel box filter, no denoising, no adaptive sampling, no clamping.

    blender -b --factory-startup -P gltf_cycles.py -- MODEL.gltf ENV.hdr OUT.exr WIDTH HEIGHT \
        SPP THREADS MAXDEPTH SEED EYE_X,Y,Z TARGET_X,Y,Z FOV_DEGREES

The importer turns glTF's +y up into Blender's +z (x, y, z) -> (x, -z, y); the camera is turned
the same way. Blender's equirectangular lookup for a z-up world is the one glint uses for y-up
(docs/scene-format.md, "Environment"), so one map lights both alike. MAXDEPTH counts scattering
events as glint does; Cycles counts bounces after the first hit, so it gets MAXDEPTH - 1. Prints
the render time in seconds.
"""
import math
import sys
import time

import bpy
import numpy
from mathutils import Vector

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

    scene.render.engine = "CYCLES"
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.samples = int(spp)
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    bounces = int(max_depth) - 1
    cycles.max_bounces = cycles.diffuse_bounces = cycles.glossy_bounces = bounces
    cycles.transmission_bounces = cycles.transparent_max_bounces = bounces
    cycles.sample_clamp_direct = cycles.sample_clamp_indirect = 0.0
    cycles.blur_glossy = 0.0
    cycles.caustics_reflective = cycles.caustics_refractive = True
    cycles.pixel_filter_type = "BOX"
    cycles.filter_width = 1.0
    cycles.seed = int(seed)
    scene.render.threads_mode = "FIXED"
    scene.render.threads = int(threads)
    scene.render.resolution_x, scene.render.resolution_y = int(width), int(height)
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"
    if out.endswith(".png"):  # to look at (sRGB, clamped)
        scene.render.image_settings.file_format = "PNG"
    else:
        scene.render.image_settings.file_format = "OPEN_EXR"
        scene.render.image_settings.color_depth = "32"
    scene.render.filepath = out
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    print("render seconds: %.3f" % (time.perf_counter() - start))


main()
