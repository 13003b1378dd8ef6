"""eval --format usda read back with OpenUSD itself (usd-core, pinned in
scripts/requirements-python.txt): every registered validator, composition, an Sdf round trip,
world transforms composed by UsdGeom.XformCache against eval's world rows, and the velocity
samples against eval's columns (scriptmotion(1) USD)."""

import csv
import io
import math
import pathlib
import re

import numpy as np
import pytest

from conftest import EXAMPLES, ROOT, run_cli

pxr = pytest.importorskip("pxr", reason="usd-core is not installed (scripts/requirements-python.txt)")
from pxr import Gf, Sdf, Usd, UsdGeom, UsdPhysics, UsdValidation  # noqa: E402

SCENES = sorted((ROOT / "specs" / "scenes").glob("*.yaml"))
TOLERANCE = 1e-4
METRES = {"m": 1, "cm": 0.01, "mm": 0.001, "in": 0.0254, "ft": 0.3048}

# Option sets every file is written with; a scene's also with --body (its last body).
OPTION_SETS = {
    "rate": ["--rate", "50"],
    "dt-step": ["--dt", "0.02", "--velocity", "step"],
    "tolerance": ["--tolerance", str(TOLERANCE)],
    "tolerance-z-mm": ["--tolerance", "1e-3", "--up", "z", "--length-unit", "mm", "--mesh-size", "0.05"],
    "samples-no-mesh": ["--samples", "101", "--no-mesh"],
}
SCENE_SETS = {
    "body-tolerance": ["--tolerance", str(TOLERANCE)],
    "body-parent-rate": ["--rate", "30", "--frame", "parent"],
}


def spec_info(spec):
    """The spec's name and length unit, as `scriptmotion info` prints them."""
    lines = dict(line.split(": ", 1) for line in run_cli("info", spec).splitlines() if ": " in line)
    return lines["name"], lines["length unit"]


def prim_name(name):
    """scriptmotion(1) USD: other characters (a UTF-8 sequence) become _, a leading digit gets _."""
    out = re.sub(r"[^A-Za-z0-9_]", "_", name)
    return "_" + out if not out or out[0].isdigit() else out


def cases():
    for spec in EXAMPLES + SCENES:
        for key, options in OPTION_SETS.items():
            yield pytest.param(spec, options, None, id=f"{spec.parent.name}/{spec.stem}-{key}")
    for spec in SCENES:
        for key, options in SCENE_SETS.items():
            yield pytest.param(spec, options, "last", id=f"scenes/{spec.stem}-{key}")


def read_rows(text):
    rows = list(csv.DictReader(io.StringIO(text)))
    return rows


def body_names(spec):
    """The scene's bodies in the file's order (one body: no body column, the spec's name)."""
    rows = read_rows(run_cli("eval", spec, "--samples", "2"))
    if "body" not in rows[0]:
        return None
    names = []
    for r in rows:
        if r["body"] not in names:
            names.append(r["body"])
    return names


def eval_rows(spec, times, extra, tmp_path):
    """eval's rows at `times` (seconds), by body name (None for a single-body spec)."""
    listed = tmp_path / "times.txt"
    listed.write_text("".join(repr(float(t)) + "\n" for t in times))
    text = run_cli("eval", spec, "--times", listed, "--outside", "clamp", *extra)
    out = {}
    for r in read_rows(text):
        out.setdefault(r.get("body"), []).append({k: float(v) for k, v in r.items() if k != "body"})
    return out


def vec(row, *keys):
    return np.array([row[k] for k in keys])


def quat_angle(q1, q2):
    d = min(1.0, abs(float(np.dot(q1, q2))))
    return 2 * math.acos(d)


@pytest.fixture(scope="module")
def validators():
    return UsdValidation.ValidationRegistry().GetOrLoadAllValidators()


@pytest.mark.parametrize("spec,options,body", list(cases()))
def test_usda_read_back(tmp_path, validators, spec, options, body):
    names = body_names(spec)
    extra = []  # what eval is given besides the sampling options, to compare like with like
    if body == "last":
        extra = ["--body", names[-1]] + (["--frame", "parent"] if "--frame" in options else [])
        options = [o for o in options if o not in ("--frame", "parent")]
    path = tmp_path / "out.usda"
    run_cli("eval", spec, *options, *extra, "-o", path)
    text = path.read_text()

    # Opened without composition errors, and every registered validator finds nothing.
    stage = Usd.Stage.Open(str(path))
    assert stage is not None
    assert list(stage.GetCompositionErrors()) == []
    errors = UsdValidation.ValidationContext(validators).Validate(stage)
    assert [(e.GetName(), e.GetMessage()) for e in errors] == []

    # The Sdf round trip writes the same text: the same lines, numbers equal as numbers (Sdf
    # spells exponents as 1e-7 where std::to_chars writes 1e-07).
    exported = Sdf.Layer.FindOrOpen(str(path)).ExportToString()
    number = re.compile(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?")
    assert number.sub(lambda m: repr(float(m.group())), exported) == number.sub(lambda m: repr(float(m.group())), text)

    # Stage metadata.
    tcps = stage.GetTimeCodesPerSecond()
    assert UsdGeom.GetStageUpAxis(stage) == ("Z" if "z" in options else "Y")
    unit = options[options.index("--length-unit") + 1] if "--length-unit" in options else None
    if unit == "mm":
        assert UsdGeom.GetStageMetersPerUnit(stage) == 0.001
    assert stage.GetDefaultPrim().GetPath() == Sdf.Path("/World")

    # The body prims, in the file's order: kinematic rigid bodies.
    prims = [p for p in stage.Traverse() if p.HasAPI(UsdPhysics.RigidBodyAPI)]
    for p in prims:
        assert UsdPhysics.RigidBodyAPI(p).GetKinematicEnabledAttr().Get() is True
        assert UsdGeom.Xformable(p).GetXformOpOrderAttr().Get() == ["xformOp:translate", "xformOp:orient"]
    if body == "last":
        wanted = [names[-1]]
    elif names is None:
        wanted = [None]
    else:
        wanted = names
    spec_name, spec_unit = spec_info(spec)
    assert [p.GetName() for p in prims] == [prim_name(n if n else spec_name) for n in wanted]
    by_body = dict(zip(wanted, prims))

    length = ["--length-unit", unit] if unit else []
    frame_parent = "--frame" in extra
    start, end = stage.GetStartTimeCode(), stage.GetEndTimeCode()

    # World transforms composed through the hierarchy, at 1000 times, against eval's world rows
    # (with --frame parent the body's state in its parent's frame, its prim a root).
    times = np.linspace(start, end, 1000) / tcps
    world = eval_rows(spec, times, length + extra, tmp_path)
    cache = UsdGeom.XformCache()
    worst_position = worst_rotation = 0.0
    for name, prim in by_body.items():
        rows = world[name if not extra else None]
        for t, row in zip(times, rows):
            cache.SetTime(Usd.TimeCode(t * tcps))
            m = cache.GetLocalToWorldTransform(prim)
            p = np.array(m.ExtractTranslation())
            q = m.ExtractRotationQuat()
            q = np.array([q.GetReal(), *q.GetImaginary()])
            worst_position = max(worst_position, float(np.linalg.norm(p - vec(row, "px", "py", "pz"))))
            worst_rotation = max(worst_rotation, quat_angle(q, vec(row, "qw", "qx", "qy", "qz")))
    if "--tolerance" in options:
        tol = float(options[options.index("--tolerance") + 1])
        # The tolerance is in the spec's length unit, the stage in --length-unit's.
        scale = METRES[spec_unit] / METRES[unit] if unit else 1
        # The planner checks 1/4, 1/2 and 3/4 of each interval; between them the error may be a
        # little over (scriptmotion(1) USD).
        assert worst_position <= 1.01 * tol * scale
        assert worst_rotation <= 1.01 * tol
    print(f"{spec.stem} {options} world error: position {worst_position:.3g}, rotation {worst_rotation:.3g}")

    # At the keys: the world transform to double rounding, and the velocity samples equal
    # eval's columns (in the prim's parent frame, degrees per second) to float32 rounding.
    step = []
    if "--velocity" in options:
        step = ["--velocity", "step", "--step", options[options.index("--dt") + 1]]
    for name, prim in by_body.items():
        key_codes = UsdGeom.Xformable(prim).GetOrderedXformOps()[0].GetAttr().GetTimeSamples()
        key_times = np.array(key_codes) / tcps
        parent_frame = frame_parent or (name is not None and not extra and prim.GetParent().HasAPI(UsdPhysics.RigidBodyAPI))
        own = eval_rows(spec, key_times, length + step + extra + (["--frame", "parent"] if parent_frame and not extra else []), tmp_path)
        own_rows = own[name if not extra else None]
        exact = eval_rows(spec, key_times, length + extra, tmp_path)[name if not extra else None]
        rb = UsdPhysics.RigidBodyAPI(prim)
        translate, orient = (op.GetAttr() for op in UsdGeom.Xformable(prim).GetOrderedXformOps())
        for code, row, row_world in zip(key_codes, own_rows, exact):
            cache.SetTime(Usd.TimeCode(code))
            m = cache.GetLocalToWorldTransform(prim)
            p = np.array(m.ExtractTranslation())
            scale = max(1.0, float(np.linalg.norm(p)))
            if "--tolerance" not in options or not parent_frame or extra:
                # Every prim of its chain has a key here (with --tolerance a child's keys are its own).
                assert np.linalg.norm(p - vec(row_world, "px", "py", "pz")) <= 1e-9 * scale
            local = vec(row, "px", "py", "pz")
            assert np.allclose(np.array(translate.Get(code)), local, rtol=0, atol=1e-12 * max(1.0, float(np.abs(local).max())))
            o = orient.Get(code)
            assert quat_angle(np.array([o.GetReal(), *o.GetImaginary()]), vec(row, "qw", "qx", "qy", "qz")) <= 1e-7
            v = np.array(rb.GetVelocityAttr().Get(code))
            w = np.array(rb.GetAngularVelocityAttr().Get(code))
            v_eval = vec(row, "vx", "vy", "vz")
            w_eval = np.degrees(vec(row, "wx", "wy", "wz"))
            assert np.allclose(v, v_eval, rtol=2**-23, atol=2**-23 * max(1.0, float(np.abs(v_eval).max())))
            assert np.allclose(w, w_eval, rtol=2**-23, atol=2**-23 * max(1.0, float(np.abs(w_eval).max())))
