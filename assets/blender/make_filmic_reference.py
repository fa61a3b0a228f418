# Renders Blender's Filmic view of known linear radiances, so tests can check Éclat's
# `--tonemap filmic` against Blender without Blender installed.
#
#   blender -b --factory-startup --python assets/blender/make_filmic_reference.py
#
# Blender 3.4 (Debian 12). A 640×480 orthographic view of an 8×6 grid of emission planes
# (80×80 pixels each) on a black world: what Cycles sees of a plane is its emission, colour ×
# strength, so each patch's linear value is known exactly (no lights, nothing bounces). Film
# exposure 0, gamma 1, view transform Filmic, display sRGB, dither off, a near-box pixel filter.
# Outputs, next to this script: filmic.patches.json (each patch's linear RGB and pixel
# rectangle, and which image holds which look) and, RGB 8-bit as Blender saves them,
# filmic.cycles.png (look None) and filmic.<look>.cycles.png for each of LOOKS (the same render
# through the look: Blender applies it in the display transform, after Cycles).
import json
import os

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
WIDTH, HEIGHT, COLUMNS, ROWS = 640, 480, 8, 6
PATCH = WIDTH // COLUMNS  # 80 pixels; the planes fill their cells exactly
# Two looks at either end of the contrast range (eclat --look checks them all against OCIO).
LOOKS = ['High Contrast', 'Very Low Contrast']


def look_file(look):
    return 'filmic.cycles.png' if look == 'None' else 'filmic.' + look.lower().replace(' ', '-') + '.cycles.png'


def radiances():
    # Greys from 2^-10 to 2^10 in 2/3-stop steps (Filmic's whole 25-stop log range but its
    # clipped ends), then saturated and mixed hues at four intensities.
    out = [[2.0 ** (k / 1.5)] * 3 for k in range(-15, 16)]
    hues = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (0.9, 0.5, 0.2), (0.1, 0.8, 0.95)]
    for s in (0.05, 0.5, 4.0):
        out += [[c * s for c in h] for h in hues]
    out += [[0.0, 0.0, 0.0], [0.3, 0.3, 0.3]]
    assert len(out) == COLUMNS * ROWS, len(out)
    return out


def main():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = 'CYCLES'
    scene.cycles.device = 'CPU'
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False
    scene.cycles.seed = 1
    scene.cycles.filter_width = 0.01  # a box this narrow: each pixel sees its own patch only
    scene.render.film_transparent = False
    scene.render.dither_intensity = 0.0
    scene.display_settings.display_device = 'sRGB'
    scene.view_settings.view_transform = 'Filmic'
    scene.view_settings.look = 'None'
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
    scene.render.resolution_percentage = 100
    settings = scene.render.image_settings
    settings.file_format = 'PNG'
    settings.color_mode = 'RGB'
    settings.color_depth = '8'

    world = bpy.data.worlds.new('black')
    world.use_nodes = True
    world.node_tree.nodes['Background'].inputs['Color'].default_value = (0, 0, 0, 1)
    scene.world = world

    # One Blender unit = one pixel: ortho_scale is the wider side's extent.
    cam_data = bpy.data.cameras.new('camera')
    cam_data.type = 'ORTHO'
    cam_data.ortho_scale = WIDTH
    camera = bpy.data.objects.new('camera', cam_data)
    camera.location = (WIDTH / 2, -HEIGHT / 2, 10)
    scene.collection.objects.link(camera)
    scene.camera = camera

    patches = []
    for i, rgb in enumerate(radiances()):
        col, row = i % COLUMNS, i // COLUMNS
        x0, y0 = col * PATCH, row * PATCH  # pixel rectangle, y down from the top
        peak = max(rgb)
        mat = bpy.data.materials.new(f'patch{i}')
        mat.use_nodes = True
        nodes = mat.node_tree.nodes
        nodes.clear()
        emission = nodes.new('ShaderNodeEmission')
        emission.inputs['Color'].default_value = (*[c / peak if peak > 0 else 0.0 for c in rgb], 1)
        emission.inputs['Strength'].default_value = peak
        output = nodes.new('ShaderNodeOutputMaterial')
        mat.node_tree.links.new(emission.outputs['Emission'], output.inputs['Surface'])
        h = PATCH / 2
        mesh = bpy.data.meshes.new(f'patch{i}')
        mesh.from_pydata([(-h, -h, 0), (h, -h, 0), (h, h, 0), (-h, h, 0)], [], [(0, 1, 2, 3)])
        mesh.materials.append(mat)
        obj = bpy.data.objects.new(f'patch{i}', mesh)
        obj.location = (x0 + h, -(y0 + h), 0)
        scene.collection.objects.link(obj)
        patches.append({'linear': rgb, 'rect': [x0, y0, PATCH, PATCH]})

    for look in ['None'] + LOOKS:
        scene.view_settings.look = look
        scene.render.filepath = os.path.join(HERE, look_file(look))
        bpy.ops.render.render(write_still=True)
    doc = {'generator': 'assets/blender/make_filmic_reference.py', 'blender': bpy.app.version_string,
           'view_transform': 'Filmic', 'look': 'None', 'exposure': 0.0, 'display': 'sRGB',
           'image': look_file('None'), 'looks': {look: look_file(look) for look in LOOKS}, 'patches': patches}
    with open(os.path.join(HERE, 'filmic.patches.json'), 'w') as f:
        f.write(json.dumps(doc, indent=1) + '\n')


main()
