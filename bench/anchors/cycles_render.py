"""The Cycles settings both comparisons share (cornell_cycles.py, gltf_cycles.py): CPU, a fixed
sample count without adaptivity, denoising or clamping, a one-pixel box filter, glint's depth
convention, the Standard view transform, then the render itself, timed."""
import time

import bpy


def render(scene, out, width, height, spp, threads, max_depth, seed):
    """MAX_DEPTH counts scattering events as glint does (1: direct light only); Cycles counts
    bounces after the first hit, so it gets MAX_DEPTH - 1. OUT ending in .png is written in sRGB,
    clamped, to look at; anything else as a 32-bit float EXR. Prints the render time."""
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
    cycles.pixel_filter_type = "BOX"
    cycles.filter_width = 1.0
    cycles.seed = int(seed)
    scene.render.threads_mode = "FIXED"
    scene.render.threads = int(threads)
    scene.render.resolution_x, scene.render.resolution_y = int(width), int(height)
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"
    if out.endswith(".png"):
        scene.render.image_settings.file_format = "PNG"
    else:
        scene.render.image_settings.file_format = "OPEN_EXR"
        scene.render.image_settings.color_depth = "32"
    scene.render.filepath = out
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    print("render seconds: %.3f" % (time.perf_counter() - start))
