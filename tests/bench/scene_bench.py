#!/usr/bin/env python3
"""Generates the benchmark scenes of issue 26 (scenes at scale), and with --measure times
validate, eval and info on them (scripts/bench-scenes).

Scene kinds (standard library only):
  carriers N       a turning base carrying N-1 carriers, each with a `through` path,
                   ease_in_out timing and a rotation through 3 keys
  chain D          a chain of D carried bodies (each carried by the one before)
  cameras D M      a chain of D and M cameras aimed at the chain's end
  aliased N K      N bodies whose motion is one K-key motion, by a YAML alias (shared motions)

  scene_bench.py carriers 100 > carriers100.yaml
  scene_bench.py --measure --cli build/scriptmotion --timeout 60
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile
import time


def rotation_keys(turns):
    return ("through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, "
            f"{{t: 2, axis: [0, 0, 1], angle_deg: {60 * turns}}}, {{t: 4, axis: [0, 0, 1], angle_deg: {120 * turns}}}]")


def base_body(name="base"):
    return (f"  {name}:\n"
            "    path: {through: [[0, 0, 0], [1, 0.5, 0], [2, 0, 0]]}\n"
            "    timing: {ease_in_out: {start: 0, duration: 4}}\n"
            f"    rotation: {{{rotation_keys(1)}}}\n")


def carried(name, parent, points, turns):
    """A body with a `through` path, ease_in_out timing and a rotation through 3 keys."""
    return (f"  {name}:\n"
            + (f"    parent: {parent}\n" if parent else "")
            + f"    path: {{through: {points}}}\n"
            "    timing: {ease_in_out: {start: 0, duration: 4}}\n"
            f"    rotation: {{{rotation_keys(turns)}}}\n")


def carrier(i, parent):
    a = 2 * math.pi * i / 97
    x, y = round(3 * math.cos(a), 6), round(3 * math.sin(a), 6)
    return carried(f"carrier_{i}", parent, f"[[{x}, {y}, 0.1], [{round(x + 0.2, 6)}, {round(y + 0.1, 6)}, 0.2], [{round(x + 0.3, 6)}, {round(y - 0.1, 6)}, 0.1]]",
                   1 + i % 2)


def link(i, parent):
    return carried(f"link_{i}", parent, "[[0.5, 0, 0], [0.6, 0.1, 0.05], [0.7, 0, 0.1]]", 1)


def camera(i, target):
    a = 2 * math.pi * i / 89
    x, y = round(40 * math.cos(a), 6), round(40 * math.sin(a), 6)
    return (f"  camera_{i}:\n"
            f"    keys: [{{t: 0, p: [{x}, {y}, 5]}}, {{t: 4, p: [{x}, {y + 1}, 6]}}]\n"
            f"    rotation: {{look_at: {{body: {target}, forward: [0, 0, -1], up: [0, 0, 1]}}}}\n")


def scene(kind, *args):
    out = f"scriptmotion: 1\nname: bench_{kind}\nbodies:\n"
    if kind == "carriers":
        (n,) = args
        out += base_body()
        out += "".join(carrier(i, "base") for i in range(1, n))
    elif kind in ("chain", "cameras"):
        depth = args[0]
        out += "".join(link(i, f"link_{i - 1}" if i else None) for i in range(depth))
        if kind == "cameras":
            out += "".join(camera(i, f"link_{depth - 1}") for i in range(args[1]))
    elif kind == "aliased":
        n, k = args
        keys = ", ".join(f"{{t: {i}, p: [{math.cos(i / 7):.6f}, {math.sin(i / 5):.6f}, {i * 0.01:.2f}]}}" for i in range(k))
        out += f"  body_0: &motion\n    keys: [{keys}]\n"
        out += "".join(f"  body_{i}: *motion\n" for i in range(1, n))
    else:
        raise SystemExit(f"unknown kind {kind!r}")
    return out


def timed(cmd, timeout):
    start = time.perf_counter()
    try:
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=timeout)
    except subprocess.TimeoutExpired:
        return f"> {timeout} s"
    took = time.perf_counter() - start
    return f"{took:.2f} s" + ("" if r.returncode == 0 else f" (exit {r.returncode}: {r.stderr.decode()[:80]!r})")


def measure(cli, timeout):
    cases = [("carriers", 10), ("carriers", 100), ("carriers", 1000), ("carriers", 5000), ("chain", 1), ("chain", 16), ("chain", 64),
             ("cameras", 16, 84), ("cameras", 16, 284), ("aliased", 1000, 100)]
    print("| scene | validate | eval, 101 times | info | eval --tolerance 1e-4 to glb |")
    print("| --- | ---: | ---: | ---: | ---: |")
    with tempfile.TemporaryDirectory() as d:
        for case in cases:
            path = os.path.join(d, "_".join(map(str, case)) + ".yaml")
            with open(path, "w") as f:
                f.write(scene(*case))
            row = [timed([cli, "validate", path], timeout),
                   timed([cli, "eval", path, "--samples", "101"], timeout),
                   timed([cli, "info", path], timeout),
                   timed([cli, "eval", path, "--tolerance", "1e-4", "-o", os.path.join(d, "out.glb")], timeout)]
            print(f"| {' '.join(map(str, case))} | " + " | ".join(row) + " |", flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("kind", nargs="?")
    p.add_argument("args", nargs="*", type=int)
    p.add_argument("--measure", action="store_true", help="time validate, eval, info and glb on every case")
    p.add_argument("--cli", default="build/scriptmotion")
    p.add_argument("--timeout", type=float, default=60)
    o = p.parse_args()
    if o.measure:
        measure(o.cli, o.timeout)
    elif o.kind:
        sys.stdout.write(scene(o.kind, *o.args))
    else:
        p.error("give a scene kind or --measure")


if __name__ == "__main__":
    main()
