"""Load avanim's shapekeys.json onto a Blender object's shape keys.

In Blender's Python console or Text Editor (or blender --python):

    import avanim_shapekeys
    avanim_shapekeys.load("/path/to/shapekeys.json", "Mouth")

or from a shell:

    blender scene.blend --python avanim_shapekeys.py -- shapekeys.json Mouth

Every key named in the file ("A" to "G" and "X", Rhubarb's mouth
shapes; a prefix such as "mouth_" can be given) that the object has gets
a keyframe on each frame, from frame_start on, with the file's value
(1 on the frames that hold that shape, 0 elsewhere).  Keys the object
lacks are reported and left out.  The scene's frame rate is not changed;
a warning is printed when it differs from the file's by enough to
move the last keyframe half a frame (23.976 and 29.97 are Blender's
NTSC rates, 24 and 30 over a base of 1.001).
"""

import json
import sys


def load(path, object_name, prefix="", offset=0, bpy_module=None):
    """Keyframe the shape keys of object_name from the file at path.

    offset moves every keyframe by that many frames.  Returns the names
    of the keys that were set.
    """
    bpy = bpy_module
    if bpy is None:
        import bpy  # only inside Blender
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    obj = bpy.data.objects[object_name]
    if obj.data.shape_keys is None:
        raise ValueError("%s has no shape keys" % object_name)
    blocks = obj.data.shape_keys.key_blocks
    scene_fps = bpy.context.scene.render.fps / bpy.context.scene.render.fps_base
    # A keyframe a frame: the rates differ for the take when its last
    # frame would play half a frame or more away from its time.  The
    # file's 23.976 and 29.97 are Blender's NTSC rates (24 and 30 over a
    # base of 1.001), which differ from them by a millionth.
    drift = len(data["frames"]) * abs(1 - scene_fps / data["fps"])
    if drift >= 0.5:
        print("avanim_shapekeys: the file is at %.6g fps, the scene at %.6g"
              " (%.6g / %.6g): the keys would drift %.1f frames by the end"
              % (data["fps"], scene_fps, bpy.context.scene.render.fps,
                 bpy.context.scene.render.fps_base, drift))
    present = {}
    for k, name in enumerate(data["keys"]):
        block = blocks.get(prefix + name)
        if block is None:
            print("avanim_shapekeys: %s has no shape key %s"
                  % (object_name, prefix + name))
        else:
            present[k] = block
    start = int(data["frame_start"]) + offset
    for i, values in enumerate(data["frames"]):
        for k, block in present.items():
            block.value = float(values[k])
            block.keyframe_insert("value", frame=start + i)
    return [b.name for b in present.values()]


def _main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else argv[1:]
    if len(args) not in (2, 3):
        print("usage: blender FILE.blend --python avanim_shapekeys.py -- "
              "SHAPEKEYS.json OBJECT [PREFIX]")
        return 2
    load(args[0], args[1], args[2] if len(args) == 3 else "")
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv))
