# Builds the Éclat Blender lab scene from an empty scene and exports it as glTF 2.0 (GLB).
#
#   blender -b --factory-startup --python assets/blender/make_scene.py -- assets/blender/eclat_lab.glb
#
# Written for Blender 3.4 (its bundled glTF exporter, io_scene_gltf2 3.4.x). Deterministic (the
# same Blender build writes a byte-identical .glb): no random numbers, no time stamps, fixed
# object/data names, meshes built from Python lists. The textures are read from
# assets/textures/rock/ and never modified (downscaled copies, if EMBED_SIZE asks for them, go
# to a temporary directory).
# See assets/blender/README.md for what the export contains.

import math
import os
import shutil
import sys
import tempfile

import bpy
from mathutils import Vector

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
ROCK = os.path.join(REPO, "assets", "textures", "rock")

# Size of the embedded images. The rock maps are 512², which keeps the .glb under 2 MB, so they
# go in at full size, byte for byte; set e.g. 256 to embed downscaled copies instead.
# The height map is not embedded: the extras point at the full-size file.
EMBED_SIZE = 512

# Height map as material custom properties (-> glTF material extras), relative to the .glb.
HEIGHT_TEXTURE = "../textures/rock/height.png"


def output_path():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) > 1:
        raise SystemExit("usage: blender -b --factory-startup --python make_scene.py -- [OUT.glb]")
    out = argv[0] if argv else os.path.join(HERE, "eclat_lab.glb")
    return os.path.abspath(out)


def clear_everything():
    """Start from an empty scene: delete the default cube, light and camera and every data-block."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    for coll in (bpy.data.meshes, bpy.data.materials, bpy.data.lights, bpy.data.cameras,
                 bpy.data.images, bpy.data.node_groups, bpy.data.textures):
        for block in list(coll):
            coll.remove(block)
    scene = bpy.context.scene
    scene.frame_set(1)
    scene.render.resolution_x = 1280
    scene.render.resolution_y = 720
    scene.render.resolution_percentage = 100
    scene.unit_settings.system = 'METRIC'
    scene.unit_settings.scale_length = 1.0


# --- textures -----------------------------------------------------------------------------

def load_embedded_images(tmp):
    """The rock maps to embed. At EMBED_SIZE (their own size, 512) they are the repository's
    files as they are: the exporter copies an unmodified PNG's bytes into the .glb. At any other
    size, downscaled copies are written to tmp and loaded from there."""
    images = {}
    for key, colorspace in (("basecolor", 'sRGB'), ("normal", 'Non-Color'), ("ao", 'Non-Color')):
        img = bpy.data.images.load(os.path.join(ROCK, key + ".png"), check_existing=False)
        if tuple(img.size) != (EMBED_SIZE, EMBED_SIZE):
            img.scale(EMBED_SIZE, EMBED_SIZE)  # Blender's scaler: deterministic for a given build
            path = os.path.join(tmp, "rock_" + key + ".png")
            img.filepath_raw = path
            img.file_format = 'PNG'
            img.save()
            bpy.data.images.remove(img)
            img = bpy.data.images.load(path, check_existing=False)
        img.name = "rock_" + key
        img.colorspace_settings.name = colorspace
        img.alpha_mode = 'NONE'
        images[key] = img
    return images


def gltf_output_group():
    """The node group Blender 3.4's exporter reads occlusion from ("glTF Material Output")."""
    name = "glTF Material Output"
    group = bpy.data.node_groups.get(name)
    if group is None:
        group = bpy.data.node_groups.new(name, 'ShaderNodeTree')
        group.inputs.new("NodeSocketFloat", "Occlusion")
        thickness = group.inputs.new("NodeSocketFloat", "Thickness")
        thickness.default_value = 0.0
        group.nodes.new('NodeGroupOutput')
        group.nodes.new('NodeGroupInput')
    return group


def make_material(name, images, height_scale, height_offset, roughness):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    mat.use_backface_culling = True  # closed meshes and a ground seen from above: doubleSided false
    nt = mat.node_tree
    for n in list(nt.nodes):
        nt.nodes.remove(n)
    links = nt.links

    out = nt.nodes.new('ShaderNodeOutputMaterial')
    out.location = (600, 0)
    bsdf = nt.nodes.new('ShaderNodeBsdfPrincipled')
    bsdf.location = (250, 0)
    bsdf.inputs["Metallic"].default_value = 0.0
    bsdf.inputs["Roughness"].default_value = roughness
    bsdf.inputs["Specular"].default_value = 0.5
    links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])

    uv0 = nt.nodes.new('ShaderNodeUVMap')
    uv0.location = (-900, 100)
    uv0.uv_map = "UVMap"
    uv1 = nt.nodes.new('ShaderNodeUVMap')
    uv1.location = (-900, -500)
    uv1.uv_map = "AO"

    base = nt.nodes.new('ShaderNodeTexImage')
    base.name = base.label = "Base Color"
    base.location = (-500, 300)
    base.image = images["basecolor"]
    links.new(uv0.outputs["UV"], base.inputs["Vector"])
    links.new(base.outputs["Color"], bsdf.inputs["Base Color"])

    normal_tex = nt.nodes.new('ShaderNodeTexImage')
    normal_tex.name = normal_tex.label = "Normal"
    normal_tex.location = (-500, -50)
    normal_tex.image = images["normal"]
    links.new(uv0.outputs["UV"], normal_tex.inputs["Vector"])
    nmap = nt.nodes.new('ShaderNodeNormalMap')
    nmap.location = (-150, -100)
    nmap.space = 'TANGENT'
    nmap.uv_map = "UVMap"
    nmap.inputs["Strength"].default_value = 1.0
    links.new(normal_tex.outputs["Color"], nmap.inputs["Color"])
    links.new(nmap.outputs["Normal"], bsdf.inputs["Normal"])

    ao = nt.nodes.new('ShaderNodeTexImage')
    ao.name = ao.label = "Occlusion"
    ao.location = (-500, -450)
    ao.image = images["ao"]
    links.new(uv1.outputs["UV"], ao.inputs["Vector"])
    settings = nt.nodes.new('ShaderNodeGroup')
    settings.name = settings.label = "glTF Material Output"
    settings.location = (250, -450)
    settings.node_tree = gltf_output_group()
    links.new(ao.outputs["Color"], settings.inputs["Occlusion"])

    # Custom properties -> material "extras" (export_extras=True).
    mat["height_texture"] = HEIGHT_TEXTURE
    mat["height_scale"] = height_scale
    mat["height_offset"] = height_offset
    return mat


# --- meshes -------------------------------------------------------------------------------
#
# Built from Python lists (mesh.from_pydata) rather than with bpy.ops.mesh.primitive_*_add: in
# Blender 3.4 the UV sphere operator emits its faces in a different order on every run, which
# changes the exported normals (last bit) and index order. These builders fix every vertex, face
# and UV, so the export is byte-identical from run to run. Faces wind counter-clockwise seen
# from outside; UVs are Blender's (v up; the exporter writes glTF's v = 1 - v).

def new_object(name, verts, faces, loop_uvs, material, smooth, location=(0.0, 0.0, 0.0)):
    """An object with the given mesh, UV set "UVMap" (one (u, v) per face corner, in face order),
    a second UV set "AO" and the material."""
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(verts, [], faces)
    mesh.update()
    uv = mesh.uv_layers.new(name="UVMap", do_init=False)
    assert len(uv.data) == len(loop_uvs)
    for d, t in zip(uv.data, loop_uvs):
        d.uv = t
    # Second UV set for AO: the same unwrap shifted by one whole tile in u. The rock maps tile
    # and the sampler repeats, so it samples the same texels, yet TEXCOORD_1 != TEXCOORD_0,
    # which lets a test tell which set a loader really used.
    ao = mesh.uv_layers.new(name="AO", do_init=False)
    for d, t in zip(ao.data, loop_uvs):
        d.uv = (t[0] + 1.0, t[1])
    mesh.uv_layers.active = mesh.uv_layers["UVMap"]
    mesh.uv_layers["UVMap"].active_render = True
    for poly in mesh.polygons:
        poly.use_smooth = smooth
    mesh.materials.append(material)
    obj = bpy.data.objects.new(name, mesh)
    obj.location = location
    bpy.context.scene.collection.objects.link(obj)
    return obj


def uv_sphere(name, radius, segments, rings, material, location, u_tiles=2.0):
    """Poles on ±Z. u runs once around (times u_tiles: the equator is 2πr long, a meridian πr,
    so 2 tiles in u keep texels square), v from 0 (bottom) to 1 (top), seam at +X."""
    verts = [(0.0, 0.0, radius)]
    for i in range(1, rings):
        theta = math.pi * i / rings
        for j in range(segments):
            phi = 2.0 * math.pi * j / segments
            verts.append((radius * math.sin(theta) * math.cos(phi),
                          radius * math.sin(theta) * math.sin(phi),
                          radius * math.cos(theta)))
    bottom = len(verts)
    verts.append((0.0, 0.0, -radius))

    def ring(i, j):  # i in 1..rings-1
        return 1 + (i - 1) * segments + (j % segments)

    def uv(i, j):
        return (u_tiles * j / segments, 1.0 - i / rings)

    faces, uvs = [], []
    for j in range(segments):  # top cap
        faces.append((0, ring(1, j), ring(1, j + 1)))
        uvs += [(u_tiles * (j + 0.5) / segments, 1.0), uv(1, j), uv(1, j + 1)]
    for i in range(1, rings - 1):
        for j in range(segments):
            faces.append((ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)))
            uvs += [uv(i, j), uv(i + 1, j), uv(i + 1, j + 1), uv(i, j + 1)]
    for j in range(segments):  # bottom cap
        faces.append((ring(rings - 1, j), bottom, ring(rings - 1, j + 1)))
        uvs += [uv(rings - 1, j), (u_tiles * (j + 0.5) / segments, 0.0), uv(rings - 1, j + 1)]
    return new_object(name, verts, faces, uvs, material, smooth=True, location=location)


def grid(name, size, subdivisions, material, tiles):
    """A size × size ground in the XY plane facing +Z, subdivisions² quads, UVs tiled `tiles` times."""
    n = subdivisions
    verts = [(size * (i / n - 0.5), size * (j / n - 0.5), 0.0) for j in range(n + 1) for i in range(n + 1)]
    faces, uvs = [], []
    for j in range(n):
        for i in range(n):
            corners = ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1))
            faces.append(tuple(b * (n + 1) + a for a, b in corners))
            uvs += [(tiles * a / n, tiles * b / n) for a, b in corners]
    return new_object(name, verts, faces, uvs, material, smooth=True)


def cube(name, size, material, location, rotation_z_degrees):
    """Flat-shaded cube; every face carries the whole tile (0..1)."""
    h = 0.5 * size
    verts = [((h if k & 1 else -h), (h if k & 2 else -h), (h if k & 4 else -h)) for k in range(8)]
    faces = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    uvs = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] * 6
    obj = new_object(name, verts, faces, uvs, material, smooth=False, location=location)
    obj.rotation_euler = (0.0, 0.0, math.radians(rotation_z_degrees))
    return obj


def build_objects(rock, ground_mat, block):
    ground = grid("Ground", 8.0, 96, ground_mat, tiles=4.0)
    sphere = uv_sphere("Sphere", 0.8, 64, 32, rock, location=(-1.1, 0.2, 0.8))
    box = cube("Cube", 1.0, block, location=(1.25, -0.2, 0.5), rotation_z_degrees=25.0)
    # Child of the cube: a small sphere resting on its top face, offset towards one corner, so
    # the child's world transform is parent (translated, rotated 25° about up) × local.
    pebble = uv_sphere("Pebble", 0.2, 32, 16, rock, location=(0.22, 0.22, 0.5 + 0.2))
    pebble.rotation_euler = (0.0, 0.0, math.radians(40.0))
    pebble.parent = box
    pebble.matrix_parent_inverse.identity()
    return ground, sphere, box, pebble


def look_at(obj, target):
    direction = Vector(target) - obj.location
    obj.rotation_mode = 'QUATERNION'
    obj.rotation_quaternion = direction.to_track_quat('-Z', 'Y')


def build_lights_and_camera():
    point_data = bpy.data.lights.new("Bulb", type='POINT')
    point_data.energy = 800.0  # W
    point_data.color = (1.0, 0.85, 0.7)
    point_data.shadow_soft_size = 0.1
    point = bpy.data.objects.new("Bulb", point_data)
    point.location = (3.5, 4.0, 5.0)
    bpy.context.scene.collection.objects.link(point)

    sun_data = bpy.data.lights.new("Sun", type='SUN')
    sun_data.energy = 2.0  # W/m²
    sun_data.color = (1.0, 0.97, 0.92)
    sun = bpy.data.objects.new("Sun", sun_data)
    # A sun shines down its local -Z: this tilts it to come from the upper left behind the camera.
    sun.location = (0.0, 0.0, 6.0)
    sun.rotation_euler = (math.radians(58.0), 0.0, math.radians(-40.0))
    bpy.context.scene.collection.objects.link(sun)

    cam_data = bpy.data.cameras.new("Camera")
    cam_data.type = 'PERSP'
    cam_data.sensor_fit = 'VERTICAL'
    cam_data.lens_unit = 'FOV'
    cam_data.angle = math.radians(40.0)  # vertical field of view (sensor_fit VERTICAL)
    cam_data.clip_start = 0.1
    cam_data.clip_end = 100.0
    cam = bpy.data.objects.new("Camera", cam_data)
    cam.location = (3.6, -6.2, 3.4)
    bpy.context.scene.collection.objects.link(cam)
    look_at(cam, (0.0, 0.0, 0.5))
    bpy.context.scene.camera = cam
    return point, sun, cam


def main():
    out = output_path()
    clear_everything()
    tmp = tempfile.mkdtemp(prefix="eclat_lab_")
    try:
        images = load_embedded_images(tmp)
        rock = make_material("Rock", images, height_scale=0.05, height_offset=0.5, roughness=0.6)
        ground = make_material("RockGround", images, height_scale=0.05, height_offset=0.5, roughness=0.8)
        block = make_material("RockBlock", images, height_scale=0.02, height_offset=0.5, roughness=0.5)
        build_objects(rock, ground, block)
        build_lights_and_camera()
        bpy.context.view_layer.update()

        os.makedirs(os.path.dirname(out), exist_ok=True)
        bpy.ops.export_scene.gltf(
            filepath=out,
            export_format='GLB',
            export_image_format='AUTO',
            export_texcoords=True,
            export_normals=True,
            export_tangents=True,
            export_materials='EXPORT',
            export_colors=False,
            export_cameras=True,
            export_lights=True,
            convert_lighting_mode='SPEC',  # physical units: W -> cd (683/4π), W/m² -> lux (×683)
            export_extras=True,
            export_yup=True,
            export_apply=True,
            export_animations=False,
            export_skins=False,
            export_morph=False,
            use_selection=False,
            export_copyright="Éclat project; rock textures: see assets/textures/rock/LICENSE",
        )
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("eclat: wrote %s (%d bytes)" % (out, os.path.getsize(out)))


main()
