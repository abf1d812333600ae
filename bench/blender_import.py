# Blender's glTF importer on the files given after "--": per file, whether it
# imported, the triangles, whether the file's normals were taken, and the
# bounding box (in glTF's axes: the importer
# turns glTF's +Y up into Blender's +Z up), or the importer's last error
# line. Prints one JSON object on a line starting "BLENDER ".
#   blender -b --factory-startup --python bench/blender_import.py -- FILE...
# (bench/gltf_clients.sh blender runs it and tabulates the report.)
import json
import sys

import bpy
import numpy

# Debian 12 ships Blender 3.4.1 with numpy 1.24, which dropped the np.bool
# alias its glTF importer still uses: every import fails without this.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

report = {}
for path in sys.argv[sys.argv.index("--") + 1:]:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    try:
        bpy.ops.import_scene.gltf(filepath=path)
    except Exception as error:  # the importer raises RuntimeError with its message
        # The message's last line that names an error, past the traceback.
        lines = [l.strip() for l in str(error).splitlines()
                 if "Error" in l and "Traceback" not in l and "Location:" not in l]
        report[path] = {"error": lines[-1] if lines else repr(error)}
        continue
    triangles, corners, normals = 0, [], False
    for item in bpy.context.scene.objects:
        if item.type != "MESH":
            continue
        # The file's normals become the mesh's custom split normals.
        normals = normals or item.data.has_custom_normals
        item.data.calc_loop_triangles()
        triangles += len(item.data.loop_triangles)
        corners += [item.matrix_world @ v.co for v in item.data.vertices]
    # Blender (x, y, z) is glTF (x, -z, y).
    gltf = [(c.x, c.z, -c.y) for c in corners]
    report[path] = {"triangles": triangles, "normals": normals,
                    "min": [min(c[i] for c in gltf) for i in range(3)] if gltf else None,
                    "max": [max(c[i] for c in gltf) for i in range(3)] if gltf else None}
print("BLENDER " + json.dumps(report))
