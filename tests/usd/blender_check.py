"""Blender's USD importer as a second reader of eval --format usda (README "USD and Isaac Sim").

Writes SPEC's stage with the CLI, imports it with Blender's importer (bpy from PyPI, see
scripts/requirements-blender.txt), evaluates every body's object through the depsgraph at each
frame of the range and at subframes between, and compares its world matrix with eval's world
rows (through the importer's Y-up to Z-up turn when the stage is Y-up). Prints the largest
position and rotation errors; exits 1 when they are over --limit.

    .venv-bpy/bin/python tests/usd/blender_check.py specs/scenes/03_camera_dolly.yaml \
        --cli build/scriptmotion -- --tolerance 1e-4

Not run in CI: bpy is a 374 MB wheel (967 MB installed).
"""

import argparse
import csv
import io
import math
import pathlib
import re
import subprocess
import sys
import tempfile

import bpy
import mathutils


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("spec")
    parser.add_argument("--cli", default="build/scriptmotion")
    parser.add_argument("--subframes", type=int, default=4, help="evaluations per frame (default 4)")
    parser.add_argument("--limit", type=float, default=math.inf, help="fail when an error is over this")
    argv = sys.argv[1:]
    split = argv.index("--") if "--" in argv else len(argv)
    args = parser.parse_args(argv[:split])
    args.options = argv[split + 1:]  # eval's options, after --

    work = pathlib.Path(tempfile.mkdtemp())
    usda = work / "out.usda"
    # No Cube: Blender merges an Xform with a single Cube child into one object named after it.
    subprocess.run([args.cli, "eval", args.spec, *args.options, "--no-mesh", "-o", str(usda)], check=True)

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.wm.usd_import(filepath=str(usda))
    scene = bpy.context.scene
    header = usda.read_text()
    tcps = float(re.search(r"\n    timeCodesPerSecond = (\S+)\n", header).group(1))
    y_up = re.search(r'\n    upAxis = "Y"\n', header) is not None
    # The importer scales the stage into Blender's metres (metersPerUnit); errors are reported
    # in the stage's units.
    mpu = float(re.search(r"\n    metersPerUnit = (\S+)\n", header).group(1))
    # The importer turns a Y-up stage into Blender's Z-up world: +90 degrees about x.
    turn = mathutils.Matrix.Rotation(math.pi / 2, 4, "X") if y_up else mathutils.Matrix.Identity(4)

    frames = []
    for f in range(scene.frame_start, scene.frame_end + 1):
        for s in range(args.subframes if f < scene.frame_end else 1):
            frames.append((f, s / args.subframes))
    times = work / "times.txt"
    times.write_text("".join(repr((f + s) / tcps) + "\n" for f, s in frames))
    unit = args.options[args.options.index("--length-unit"):][:2] if "--length-unit" in args.options else []
    text = subprocess.run([args.cli, "eval", args.spec, "--times", str(times), "--outside", "clamp", *unit],
                          check=True, capture_output=True, text=True).stdout
    rows = {}
    for r in csv.DictReader(io.StringIO(text)):
        rows.setdefault(r.get("body"), []).append(r)
    single = list(rows) == [None]

    objects = {o.name: o for o in scene.objects if o.type == "EMPTY"}
    names = [n for n in rows] if not single else [next(iter(objects))]
    worst_p = worst_r = 0.0
    where = None
    for i, (f, s) in enumerate(frames):
        scene.frame_set(f, subframe=s)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        for name in names:
            prim = name if not single else name
            obj = objects[prim.replace(".", "_").replace("-", "_")].evaluated_get(depsgraph)
            row = rows[None if single else name][i]
            p = mathutils.Vector([float(row[k]) for k in ("px", "py", "pz")])
            q = mathutils.Quaternion([float(row[k]) for k in ("qw", "qx", "qy", "qz")])
            expected = turn @ mathutils.Matrix.Scale(mpu, 4) @ mathutils.Matrix.Translation(p) @ q.to_matrix().to_4x4()
            got = obj.matrix_world
            dp = (got.to_translation() - expected.to_translation()).length / mpu
            # 2 asin |imaginary part|: well conditioned for small angles, unlike 2 acos(w).
            d = got.to_quaternion().rotation_difference(expected.to_quaternion())
            dr = 2 * math.asin(min(1.0, math.sqrt(d.x * d.x + d.y * d.y + d.z * d.z)))
            if dp > worst_p:
                worst_p, where = dp, (name, f + s)
            worst_r = max(worst_r, dr)
    print(f"{args.spec} {' '.join(args.options)}: {len(frames)} evaluations of {len(names)} objects, "
          f"frames {scene.frame_start}..{scene.frame_end}: largest error position {worst_p:.3g} "
          f"(body {where[0] if where else '-'} at frame {where[1] if where else '-'}), rotation {worst_r:.3g} rad")
    return 0 if worst_p <= args.limit and worst_r <= args.limit else 1


if __name__ == "__main__":
    sys.exit(main())
