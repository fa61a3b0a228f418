# Builds Éclat's Blender reference scenes, exports each as .glb with Blender's stock glTF exporter
# and renders it with Cycles, so tests can compare Éclat with Blender without Blender installed.
#
#   blender -b --factory-startup --python assets/blender/make_references.py
#
# Blender 3.4 (Debian 12). Cycles on the CPU, 64 samples, no denoiser (Debian's Blender has no
# OpenImageDenoise), fixed seed, Standard view transform, exposure 0, transparent film (alpha =
# object coverage). Outputs, next to this script: NAME.glb (the export) and NAME.cycles.png
# (RGBA, 8-bit sRGB, straight alpha), plus the textures the scenes use.
#
# Each scene is a user's usual set-up: Principled materials, a 50 mm camera, Blender's default
# grey world (0.0509), one light (an 800 W point, a strength-2 sun, a 1000 W spot), a smooth
# sphere with an AO map on its second UV set ("glTF Settings" node group, exported as
# occlusionTexture.texCoord = 1) and a hard-edged cube whose material has a constant height map
# in custom properties (extras.height_texture / height_scale).
#
# Cycles does not read the height extras. So that both renders show the same shape, the cube is
# exported at its modelled size and then, for the Cycles render only, scaled to the closed cube
# Éclat's displacement makes of it: every corner moves h along the normal averaged over its three
# faces, (±1, ±1, ±1)/√3, so the half-size grows from s/2 to s/2 + h/√3.
import math
import os
import sys

import bpy
import numpy as np
from mathutils import Vector

HERE = os.path.dirname(os.path.abspath(__file__))
HEIGHT_SCALE = 0.06  # the cube's height map is constant 1.0, so h = 0.06
CUBE_SIZE = 1.2


def new_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = 'CYCLES'
    scene.cycles.device = 'CPU'
    scene.cycles.samples = 64
    scene.cycles.use_denoising = False
    scene.cycles.seed = 1
    scene.render.film_transparent = True
    scene.view_settings.view_transform = 'Standard'
    scene.view_settings.look = 'None'
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    scene.render.resolution_percentage = 100
    settings = scene.render.image_settings
    settings.file_format = 'PNG'
    settings.color_mode = 'RGBA'
    settings.color_depth = '8'
    world = bpy.data.worlds.new("World")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs[0].default_value = (0.0509, 0.0509, 0.0509, 1.0)
    scene.world = world
    return scene


def save_png(name, pixels):
    """pixels: float array (h, w, 4) in [0, 1], top row first; written as a non-colour PNG."""
    h, w, _ = pixels.shape
    img = bpy.data.images.new(name, width=w, height=h, alpha=True)
    img.colorspace_settings.name = 'Non-Color'
    img.pixels = pixels[::-1].reshape(-1).tolist()  # Blender's rows go bottom to top
    img.filepath_raw = os.path.join(HERE, name)
    img.file_format = 'PNG'
    img.save()
    return img


def textures():
    # AO: bands of 0.35 and 1.0 across v, so an AO map shows in Éclat's ambient term.
    v = np.linspace(0.0, 1.0, 64)[:, None]
    ao = np.where((np.floor(v * 8) % 2) == 0, 1.0, 0.35) * np.ones((64, 64))
    ao_img = save_png("ao.png", np.dstack([ao, ao, ao, np.ones_like(ao)]))
    height = np.ones((8, 8))
    save_png("height.png", np.dstack([height, height, height, np.ones_like(height)]))
    return ao_img


def principled(name, color, roughness=0.5):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*color, 1.0)
    bsdf.inputs["Roughness"].default_value = roughness
    bsdf.inputs["Metallic"].default_value = 0.0
    return mat


def add_ao(mat, ao_img):
    """The exporter's convention: a group node named "glTF Settings" with an Occlusion input."""
    group = bpy.data.node_groups.get("glTF Settings")
    if group is None:
        group = bpy.data.node_groups.new("glTF Settings", 'ShaderNodeTree')
        group.inputs.new('NodeSocketFloat', "Occlusion")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    settings = nodes.new('ShaderNodeGroup')
    settings.node_tree = group
    tex = nodes.new('ShaderNodeTexImage')
    tex.image = ao_img
    uv = nodes.new('ShaderNodeUVMap')
    uv.uv_map = "UV1"
    links.new(uv.outputs["UV"], tex.inputs["Vector"])
    sep = nodes.new('ShaderNodeSeparateColor')
    links.new(tex.outputs["Color"], sep.inputs["Color"])
    links.new(sep.outputs["Red"], settings.inputs["Occlusion"])


def objects(ao_img):
    bpy.ops.mesh.primitive_uv_sphere_add(segments=64, ring_count=32, radius=0.8, location=(-0.9, 0.3, 0.8))
    sphere = bpy.context.active_object
    sphere.name = "Sphere"
    bpy.ops.object.shade_smooth()
    sphere.data.uv_layers.new(name="UV1")  # a copy of the first set: AO lives on TEXCOORD_1
    clay = principled("Clay", (0.8, 0.45, 0.3))
    add_ao(clay, ao_img)
    sphere.data.materials.append(clay)

    bpy.ops.mesh.primitive_cube_add(size=CUBE_SIZE, location=(1.0, -0.2, CUBE_SIZE / 2 + 0.06))
    cube = bpy.context.active_object
    cube.name = "Cube"  # flat shaded: split normals along every edge
    cube.rotation_euler = (0.0, 0.0, math.radians(30))
    rock = principled("Rock", (0.35, 0.5, 0.7), roughness=0.6)
    rock["height_texture"] = "height.png"
    rock["height_scale"] = HEIGHT_SCALE
    rock["height_offset"] = 0.0
    cube.data.materials.append(rock)
    return cube


def look_at(obj, target):
    direction = Vector(target) - obj.location
    obj.rotation_euler = direction.to_track_quat('-Z', 'Y').to_euler()


def camera(scene, location, target):
    data = bpy.data.cameras.new("Camera")
    data.lens = 50.0
    data.sensor_fit = 'AUTO'
    data.sensor_width = 36.0
    data.clip_start = 0.1
    data.clip_end = 100.0
    cam = bpy.data.objects.new("Camera", data)
    scene.collection.objects.link(cam)
    cam.location = location
    look_at(cam, target)
    scene.camera = cam


def light(scene, kind, energy, location, target, **extra):
    data = bpy.data.lights.new(kind.title(), kind)
    data.energy = energy
    for k, v in extra.items():
        setattr(data, k, v)
    obj = bpy.data.objects.new(kind.title(), data)
    scene.collection.objects.link(obj)
    obj.location = location
    look_at(obj, target)


SCENES = [
    # name, light, exported aspect (render size at export), reference render size
    ("point", ('POINT', 800.0, (2.5, -3.5, 4.0), {"shadow_soft_size": 0.1}), (1920, 1080), (640, 480)),
    ("sun", ('SUN', 2.0, (3.0, -2.0, 5.0), {"angle": math.radians(0.5)}), (1600, 1200), (640, 480)),
    ("spot", ('SPOT', 1000.0, (-2.0, -4.0, 5.0),
              {"spot_size": math.radians(50.0), "spot_blend": 0.15, "shadow_soft_size": 0.1}), (1920, 1080), (640, 360)),
]


def build(name, light_desc, export_size, render_size):
    scene = new_scene()
    ao_img = textures()
    cube = objects(ao_img)
    camera(scene, (0.0, -7.5, 3.2), (0.0, 0.0, 0.7))
    kind, energy, location, extra = light_desc
    light(scene, kind, energy, location, (0.0, 0.0, 0.5), **extra)
    scene.render.resolution_x, scene.render.resolution_y = export_size
    bpy.ops.export_scene.gltf(filepath=os.path.join(HERE, name + ".glb"), export_format='GLB', export_extras=True,
                              export_lights=True, export_cameras=True, export_yup=True, export_apply=True)
    grown = (CUBE_SIZE / 2 + HEIGHT_SCALE / math.sqrt(3.0)) / (CUBE_SIZE / 2)
    cube.scale = (grown, grown, grown)
    scene.render.resolution_x, scene.render.resolution_y = render_size
    scene.render.filepath = os.path.join(HERE, name + ".cycles.png")
    bpy.ops.render.render(write_still=True)


only = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
for entry in SCENES:
    if not only or entry[0] in only:
        build(*entry)
