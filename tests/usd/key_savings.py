"""Keys chosen for a tolerance against a fixed step reaching the same error (README "USD and
Isaac Sim"): for each spec, the .usda of --tolerance TOL, then the longest --dt (the fewest
steps over the range) whose file, read back with UsdGeom.XformCache at 2000 times, is within TOL
of eval's world rows too; prints both files' keys and sizes and their ratio.

    .venv-h/bin/python tests/usd/key_savings.py --cli build/scriptmotion specs/examples/10_follow_path_helix.yaml
"""

import argparse
import csv
import io
import math
import pathlib
import subprocess
import tempfile

import numpy as np
from pxr import Usd, UsdGeom


def world_error(cli, spec, usda, work):
    stage = Usd.Stage.Open(str(usda))
    tcps = stage.GetTimeCodesPerSecond()
    codes = np.linspace(stage.GetStartTimeCode(), stage.GetEndTimeCode(), 2000)
    (work / "t.txt").write_text("".join(repr(float(c / tcps)) + "\n" for c in codes))
    rows = list(csv.DictReader(io.StringIO(subprocess.run(
        [cli, "eval", spec, "--times", str(work / "t.txt"), "--outside", "clamp"],
        check=True, capture_output=True, text=True).stdout)))
    prim = next(p for p in stage.Traverse() if p.GetTypeName() == "Xform" and p.GetParent().GetName() == "World")
    cache = UsdGeom.XformCache()
    worst = 0.0
    for c, r in zip(codes, rows):
        cache.SetTime(Usd.TimeCode(c))
        m = cache.GetLocalToWorldTransform(prim)
        p = np.array(m.ExtractTranslation()) - np.array([float(r[k]) for k in ("px", "py", "pz")])
        q = m.ExtractRotationQuat()
        d = abs(float(np.dot([q.GetReal(), *q.GetImaginary()], [float(r[k]) for k in ("qw", "qx", "qy", "qz")])))
        worst = max(worst, float(np.linalg.norm(p)), 2 * math.acos(min(1.0, d)))
    return worst


def keys(usda):
    stage = Usd.Stage.Open(str(usda))
    prim = next(p for p in stage.Traverse() if p.GetTypeName() == "Xform" and p.GetParent().GetName() == "World")
    return len(prim.GetAttribute("xformOp:translate").GetTimeSamples())


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("specs", nargs="+")
    parser.add_argument("--cli", default="build/scriptmotion")
    parser.add_argument("--tolerance", type=float, default=1e-4)
    args = parser.parse_args()
    work = pathlib.Path(tempfile.mkdtemp())
    for spec in args.specs:
        stem = pathlib.Path(spec).stem  # a file name per spec: Usd.Stage.Open caches layers by path
        adaptive = work / f"{stem}-tol.usda"
        subprocess.run([args.cli, "eval", spec, "--tolerance", str(args.tolerance), "--no-mesh", "-o", adaptive], check=True)
        stage = Usd.Stage.Open(str(adaptive))
        span = (stage.GetEndTimeCode() - stage.GetStartTimeCode()) / stage.GetTimeCodesPerSecond()

        def fixed(n):
            path = work / f"{stem}-dt{n}.usda"
            subprocess.run([args.cli, "eval", spec, "--dt", repr(span / n), "--no-mesh", "-o", path], check=True)
            return path, world_error(args.cli, spec, path, work)

        lo, hi = 1, 2  # steps: lo fails, hi passes
        while fixed(hi)[1] > args.tolerance:
            lo, hi = hi, hi * 2
        while hi - lo > max(1, hi // 100):  # to 1%
            mid = (lo + hi) // 2
            if fixed(mid)[1] > args.tolerance:
                lo = mid
            else:
                hi = mid
        path, error = fixed(hi)
        a, b = adaptive.stat().st_size, path.stat().st_size
        print(f"{stem}: --tolerance {args.tolerance}: {keys(adaptive)} keys, {a} bytes, "
              f"error {world_error(args.cli, spec, adaptive, work):.3g}; --dt {span / hi:.6g}: {keys(path)} keys, "
              f"{b} bytes, error {error:.3g}; size ratio {b / a:.2f}")


if __name__ == "__main__":
    main()
