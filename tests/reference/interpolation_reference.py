#!/usr/bin/env python3
"""Independent reference values for tests/test_interpolation.cpp, computed with scipy.

Each case is a spec (written here, numbers as shortest round-trip repr) and the values the
definitions of scriptmotion-spec(5) give for it, computed without any of scriptmotion's code:

  path.through      scipy.interpolate.CubicSpline(u, p, bc_type='natural' | 'periodic') per
                    coordinate, u from the parameterization rule of the spec
  path.bspline      scipy.interpolate.BSpline with uniform knots and the first `degree`
  closed: true      control points wrapped around (a periodic B-spline)
  timing.through    CubicSpline(t, s, bc_type='natural' | ((1, v0), (1, v1))), mixed ends too
  keys              the path as above; S(u_i) by scipy.integrate.quad of |C'(u)| over each
                    piece; the timing CubicSpline over (t_i, S(u_i)); positions r(t) =
                    C(U(s(t))) with U found by brentq on the quadrature; v = C'/|C'| ds/dt

The C++ test builds each spec with the library and compares (tolerances in the test).

Regenerate (the output is committed; the test suite never runs Python):

    python3 -m venv .venv-interp
    .venv-interp/bin/pip install numpy==2.3.5 scipy==1.16.3
    .venv-interp/bin/python tests/reference/interpolation_reference.py \
        > tests/reference/interpolation_reference.txt

Format of the output, line by line: `case NAME`, `spec LINES` followed by that many lines of
YAML, then blocks `path_samples N` (u, C, dC/du, d2C/du2: 10 numbers a line),
`timing_samples N` (t, s, ds/dt, d2s/dt2), `motion_samples N` (t, r, v, s: 8 numbers), and
`end`. Lines starting with '#' are comments.
"""

import sys

import numpy as np
from scipy.integrate import quad
from scipy.interpolate import BSpline, CubicSpline
from scipy.optimize import brentq

ALPHA = {"uniform": 0.0, "chord": 1.0, "centripetal": 0.5}


def num(x):
    return repr(float(x))


def vec(p):
    return "[" + ", ".join(num(c) for c in p) + "]"


def parameters(points, parameterization, closed):
    pts = np.asarray(points, dtype=float)
    if closed:
        pts = np.vstack([pts, pts[:1]])
    steps = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    alpha = ALPHA[parameterization]
    if alpha == 0.0:
        steps = np.ones_like(steps)
    elif alpha == 0.5:
        steps = np.sqrt(steps)
    return np.concatenate([[0.0], np.cumsum(steps)]), pts


def through_spline(points, parameterization, closed):
    u, pts = parameters(points, parameterization, closed)
    return u, CubicSpline(u, pts, bc_type="periodic" if closed else "natural")


def path_samples(curve, breaks, per_piece=4):
    """u at every breakpoint and inside every piece, with C, C', C''."""
    us = []
    for a, b in zip(breaks[:-1], breaks[1:]):
        us += [a + (b - a) * k / per_piece for k in range(per_piece)]
    us.append(breaks[-1])
    rows = []
    for u in us:
        rows.append([u, *curve(u), *curve(u, 1), *curve(u, 2)])
    return rows


def write_case(out, name, spec_lines, path_rows=(), timing_rows=(), motion_rows=()):
    out.write(f"case {name}\n")
    out.write(f"spec {len(spec_lines)}\n")
    for line in spec_lines:
        out.write(line + "\n")
    for label, rows in (("path_samples", path_rows), ("timing_samples", timing_rows), ("motion_samples", motion_rows)):
        if len(rows):
            out.write(f"{label} {len(rows)}\n")
            for row in rows:
                out.write(" ".join(num(v) for v in row) + "\n")
    out.write("end\n")


def random_walk(rng, count, closed=False):
    """Uneven steps (0.03 to 10 long) with sharp turns (up to ~150 degrees)."""
    points = [np.zeros(3)]
    direction = np.array([1.0, 0.0, 0.0])
    while len(points) < count:
        turn = rng.normal(size=3)
        turn -= turn.dot(direction) * direction
        turn /= np.linalg.norm(turn)
        angle = rng.uniform(0.2, 2.6)
        direction = np.cos(angle) * direction + np.sin(angle) * turn
        points.append(points[-1] + direction * 10 ** rng.uniform(-1.5, 1.0))
    return [list(p) for p in points]


def well_conditioned(points, parameterization, closed=False):
    """No piece whose speed |C'| drops below 10% of its own maximum. (A near cusp is legal, but
    scriptmotion's arc-length panels currently fail to converge on one: see the test.)"""
    u, curve = through_spline(points, parameterization, closed)
    d1 = curve.derivative()
    for a, b in zip(u[:-1], u[1:]):
        speeds = np.linalg.norm(d1(np.linspace(a, b, 2001)), axis=1)
        if speeds.min() < 0.1 * speeds.max():
            return False
    return True


def conditioned_walk(rng, count, parameterization, closed=False):
    while True:
        points = random_walk(rng, count)
        if well_conditioned(points, parameterization, closed):
            return points


def path_case(out, name, points, parameterization, closed):
    u, curve = through_spline(points, parameterization, closed)
    lines = ["scriptmotion: 1", "path:", "  through:"]
    lines += [f"    - {vec(p)}" for p in points]
    lines += [f"  parameterization: {parameterization}", f"  closed: {'true' if closed else 'false'}"]
    lines += ["timing:", "  constant_speed: {start: 0, duration: 1}"]
    write_case(out, name, lines, path_rows=path_samples(curve, u))


def closed_bspline_case(out, name, points, degree):
    n = len(points)
    control = np.array(points + points[:degree], dtype=float)
    knots = np.arange(n + 2 * degree + 1, dtype=float)
    curve = BSpline(knots, control, degree)
    breaks = knots[degree:n + degree + 1]
    lines = ["scriptmotion: 1", "path:", "  bspline:", f"    degree: {degree}", "    closed: true", "    points:"]
    lines += [f"      - {vec(p)}" for p in points]
    lines += ["timing:", "  constant_speed: {start: 0, duration: 1}"]
    write_case(out, name, lines, path_rows=path_samples(curve, breaks))


def ends_of(start_speed, end_speed):
    start = (2, 0.0) if start_speed is None else (1, start_speed)
    end = (2, 0.0) if end_speed is None else (1, end_speed)
    return (start, end)


def timing_samples(spline, times, per_piece=4):
    ts = []
    for a, b in zip(times[:-1], times[1:]):
        ts += [a + (b - a) * k / per_piece for k in range(per_piece)]
    ts.append(times[-1])
    return [[t, spline(t), spline(t, 1), spline(t, 2)] for t in ts]


def timing_case(out, name, keys, length, start_speed=None, end_speed=None, fraction=False):
    """timing.through on a straight path [0, 0, 0] -> [length, 0, 0]."""
    t = np.array([k[0] for k in keys], dtype=float)
    s = np.array([k[1] for k in keys], dtype=float)
    scale = length if fraction else 1.0
    v0 = None if start_speed is None else start_speed * scale
    v1 = None if end_speed is None else end_speed * scale
    spline = CubicSpline(t, s * scale, bc_type=ends_of(v0, v1))
    lines = ["scriptmotion: 1", "path:", f"  through: [[0, 0, 0], [{num(length)}, 0, 0]]", "timing:", "  through:"]
    lines += [f"    - [{num(a)}, {num(b)}]" for a, b in keys]
    if fraction:
        lines.append("  distance: fraction")
    if start_speed is not None:
        lines.append(f"  start_speed: {num(start_speed)}")
    if end_speed is not None:
        lines.append(f"  end_speed: {num(end_speed)}")
    write_case(out, name, lines, timing_rows=timing_samples(spline, t))


def arc_lengths(u, curve):
    d1 = curve.derivative()
    speed = lambda x: float(np.linalg.norm(d1(x)))
    pieces = [quad(speed, a, b, epsabs=0, epsrel=2e-14, limit=200)[0] for a, b in zip(u[:-1], u[1:])]
    return np.concatenate([[0.0], np.cumsum(pieces)])


def stays_on_path(times, points, parameterization):
    """s(t) within [0, length] between the keys (else the spec is rightly refused)."""
    u, curve = through_spline(points, parameterization, False)
    S = arc_lengths(u, curve)
    s = CubicSpline(np.array(times), S, bc_type="natural")(np.linspace(times[0], times[-1], 20001))
    return s.min() >= 0 and s.max() <= S[-1]


def keys_case(out, name, times, points, parameterization=None, start_speed=None, end_speed=None):
    u, curve = through_spline(points, parameterization or "centripetal", False)
    d1 = curve.derivative()

    def speed(x):
        return float(np.linalg.norm(d1(x)))

    pieces = [quad(speed, a, b, epsabs=0, epsrel=2e-14, limit=200)[0] for a, b in zip(u[:-1], u[1:])]
    S = np.concatenate([[0.0], np.cumsum(pieces)])
    timing = CubicSpline(np.array(times, dtype=float), S, bc_type=ends_of(start_speed, end_speed))

    def inverse(s):
        j = min(max(int(np.searchsorted(S, s, side="right")) - 1, 0), len(pieces) - 1)
        if s <= S[j]:
            return u[j]
        if s >= S[j + 1]:
            return u[j + 1]
        f = lambda x: S[j] + quad(speed, u[j], x, epsabs=0, epsrel=2e-14, limit=200)[0] - s
        return brentq(f, u[j], u[j + 1], xtol=1e-15, rtol=1e-15, maxiter=200)

    motion = []
    for a, b in zip(times[:-1], times[1:]):
        for k in range(3):
            t = a + (b - a) * k / 3
            s = float(timing(t))
            x = inverse(min(max(s, 0.0), S[-1]))
            tangent = d1(x) / speed(x)
            motion.append([t, *curve(x), *(tangent * float(timing(t, 1))), s])
    t = times[-1]
    motion.append([t, *curve(u[-1]), *(d1(u[-1]) / speed(u[-1]) * float(timing(t, 1))), S[-1]])

    lines = ["scriptmotion: 1", "keys:"]
    lines += [f"  - {{t: {num(t)}, p: {vec(p)}}}" for t, p in zip(times, points)]
    if parameterization:
        lines.append(f"parameterization: {parameterization}")
    if start_speed is not None:
        lines.append(f"start_speed: {num(start_speed)}")
    if end_speed is not None:
        lines.append(f"end_speed: {num(end_speed)}")
    write_case(out, name, lines, path_rows=path_samples(curve, u, 2), timing_rows=timing_samples(timing, times, 2),
               motion_rows=motion)


def main():
    out = sys.stdout
    out.write("# Reference values for tests/test_interpolation.cpp, written by\n")
    out.write("# tests/reference/interpolation_reference.py (numpy %s, scipy %s). Do not edit: regenerate.\n"
              % (np.__version__, __import__("scipy").__version__))
    rng = np.random.default_rng(20260314)

    article = [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
    for p in ("uniform", "chord", "centripetal"):
        path_case(out, f"path_through_article_{p}", article, p, False)
    path_case(out, "path_through_two_points", [[1, 2, 3], [4, -2, 3]], "centripetal", False)
    for k in range(3):
        path_case(out, f"path_through_random_{k}", conditioned_walk(rng, 9 + 3 * k, "centripetal"), "centripetal", False)
    path_case(out, "path_through_random_chord", conditioned_walk(rng, 10, "chord"), "chord", False)

    square = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    path_case(out, "path_closed_square", square, "centripetal", True)
    path_case(out, "path_closed_triangle_uniform", [[0, 0, 0], [2, 0, 1], [1, 1.5, 0]], "uniform", True)
    for k in range(2):
        loop = [[np.cos(a) * r, np.sin(a) * r, z] for a, r, z in
                zip(np.sort(rng.uniform(0, 2 * np.pi, 7)), rng.uniform(0.5, 2, 7), rng.uniform(-0.3, 0.3, 7))]
        path_case(out, f"path_closed_random_{k}", loop, ("chord", "centripetal")[k], True)

    closed_bspline_case(out, "bspline_closed_cubic", [[0, 0, 0], [2, 0, 0], [3, 1, 0.5], [2, 2, 0], [0, 2, 0.2]], 3)
    closed_bspline_case(out, "bspline_closed_quadratic", [[0, 0, 0], [2, 0, 0], [2, 2, 1], [0, 2, 0]], 2)
    closed_bspline_case(out, "bspline_closed_quintic",
                        [[np.cos(a), np.sin(a), 0.1 * np.sin(3 * a)] for a in np.linspace(0, 2 * np.pi, 8)[:-1]], 5)

    timing_case(out, "timing_through_natural", [[0, 0], [1.5, 0.4], [4, 1]], 10, fraction=True)
    timing_case(out, "timing_through_rest", [[0, 0], [1, 2], [2.5, 5], [4, 9]], 10, start_speed=0, end_speed=0)
    timing_case(out, "timing_through_start_only", [[0.5, 1], [1, 2], [3, 4], [3.5, 6]], 10, start_speed=1.5)
    timing_case(out, "timing_through_end_only", [[0, 0], [2, 3], [3, 4], [7, 8]], 10, end_speed=0.25)
    timing_case(out, "timing_through_two_keys", [[1, 2], [3, 6]], 10)
    timing_case(out, "timing_through_two_keys_clamped", [[1, 2], [3, 6]], 10, start_speed=0, end_speed=0)
    t = np.cumsum(10 ** rng.uniform(-1, 0.5, 12))
    s = np.cumsum(rng.uniform(0.1, 2.0, 12))
    timing_case(out, "timing_through_random", [[a, b] for a, b in zip(t, s)], 100, start_speed=0.5, end_speed=-0.2)

    keys_case(out, "keys_article_rest", [0, 1, 2.5, 4], article, start_speed=0, end_speed=0)
    keys_case(out, "keys_article_chord", [0, 1, 2.5, 4], article, parameterization="chord")
    for k in range(3):
        # Uneven steps and sharp turns; key times from the chords at a speed that varies 4:1
        # (times unrelated to the distances make s(t) overshoot the path's ends, an error).
        n = 7 + 2 * k
        while True:
            points = conditioned_walk(rng, n, ("centripetal", "chord", "uniform")[k])
            chords = np.linalg.norm(np.diff(np.array(points), axis=0), axis=1)
            times = list(np.concatenate([[0.0], np.cumsum(chords / rng.uniform(0.5, 2.0, n - 1))]) - 0.3)
            if stays_on_path(times, points, ("centripetal", "chord", "uniform")[k]):
                break
        keys_case(out, f"keys_random_{k}", times, points, parameterization=("centripetal", "chord", "uniform")[k],
                  start_speed=0.0 if k != 1 else None, end_speed=0.0 if k != 2 else None)


if __name__ == "__main__":
    main()
