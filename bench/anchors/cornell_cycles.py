"""Blender (Cycles) side of glint's path-tracing comparison: the Cornell box of
../shared/scenes/cornell-box with the same pinhole camera, Lambertian materials and one-sided
area light, a one-pixel box filter, no denoising, no adaptive sampling, no clamping.

    blender -b --factory-startup -P cornell_cycles.py -- CORNELL.obj OUT.exr SPP THREADS MAXDEPTH SEED

MAXDEPTH counts scattering events as glint and pbrt do (1: direct light only); Cycles counts
bounces after the first hit, so it gets MAXDEPTH - 1. Prints the render time in seconds.
"""
import math
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cornell_to_pbrt import read_mtl  # noqa: E402  (the same MTL reading as the pbrt side)
from cycles_render import render  # noqa: E402


def make_material(name, kd, ke):
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    nodes, links = material.node_tree.nodes, material.node_tree.links
    nodes.clear()
    output = nodes.new("ShaderNodeOutputMaterial")
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*kd, 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0  # Lambert, not Oren-Nayar
    shader = diffuse.outputs["BSDF"]
    if ke and max(ke) > 0:
        # Cycles emits from both sides of a face; glint's and pbrt's lights emit from the front.
        emission = nodes.new("ShaderNodeEmission")
        emission.inputs["Color"].default_value = (*ke, 1.0)
        geometry = nodes.new("ShaderNodeNewGeometry")
        front = nodes.new("ShaderNodeMath")
        front.operation = "SUBTRACT"
        front.inputs[0].default_value = 1.0
        links.new(geometry.outputs["Backfacing"], front.inputs[1])
        links.new(front.outputs["Value"], emission.inputs["Strength"])
        add = nodes.new("ShaderNodeAddShader")
        links.new(shader, add.inputs[0])
        links.new(emission.outputs["Emission"], add.inputs[1])
        shader = add.outputs["Shader"]
    links.new(shader, output.inputs["Surface"])
    return material


def main():
    obj, out, spp, threads, max_depth, seed = sys.argv[sys.argv.index("--") + 1:]
    scene = bpy.context.scene
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o, do_unlink=True)
    # Blender's own axes (forward y, up z): the OBJ's coordinates are kept as they are.
    bpy.ops.wm.obj_import(filepath=obj, forward_axis="Y", up_axis="Z")
    mtl = read_mtl(obj[:-4] + ".mtl")
    for o in scene.objects:
        for slot in o.material_slots:
            name = slot.material.name.split(".")[0]
            slot.material = make_material(name, mtl[name]["Kd"], mtl[name].get("Ke"))

    camera = bpy.data.cameras.new("camera")
    camera.sensor_fit = "VERTICAL"
    camera.angle = math.radians(39.3077)
    camera.clip_start, camera.clip_end = 1.0, 10000.0
    camera_object = bpy.data.objects.new("camera", camera)
    scene.collection.objects.link(camera_object)
    camera_object.location = (278.0, 273.0, -800.0)
    camera_object.rotation_euler = (0.0, math.pi, 0.0)  # looks along +z, up +y
    scene.camera = camera_object

    world = bpy.data.worlds.new("black")
    world.use_nodes = False
    world.color = (0.0, 0.0, 0.0)
    scene.world = world

    render(scene, out, 512, 512, spp, threads, max_depth, seed)


main()
