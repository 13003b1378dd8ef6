#!/usr/bin/env python3
"""Independent check of the golden files: recomputes the linear motion of each example spec
with scipy (BSpline / CubicSpline, adaptive quad for the arc length, brentq for the inverses)
and compares it with the numbers in tests/golden/<example>.csv.

This shares no code with the C++ library: a different basis (scipy's B-splines), a different
quadrature (QUADPACK) and a different root finder (Brent). Rotation columns are checked only
for the forms with a closed form here (none, fixed); the others are checked by the
finite-difference and key-hitting tests of test_rotation.cpp.

Usage: check_golden.py SOURCE_DIR   (exit 0 when every golden file agrees)
"""
import csv
import math
import sys
import warnings
from pathlib import Path

import numpy as np
import yaml
from scipy.integrate import quad
from scipy.interpolate import BSpline, CubicSpline
from scipy.optimize import brentq

POSITION_TOL = 1e-9   # relative to the path length
DERIVATIVE_TOL = 1e-8  # relative to the largest magnitude of the column group


def clamped_uniform_knots(count, degree):
    spans = count - degree
    return [0.0] * degree + [i / spans for i in range(spans + 1)] + [1.0] * degree


def through_parameters(points, parameterization, closed):
    alpha = {"uniform": 0.0, "chord": 1.0, "centripetal": 0.5}[parameterization]
    pts = list(points) + ([points[0]] if closed else [])
    u = [0.0]
    for a, b in zip(pts, pts[1:]):
        u.append(u[-1] + np.linalg.norm(np.subtract(b, a)) ** alpha)
    return np.array(u), np.array(pts, dtype=float)


class SpacePath:
    """C(u) with derivatives, and the arc length S(u), U(s)."""

    def __init__(self, spec):
        self.closed = False
        if "bspline" in spec:
            b = spec["bspline"]
            degree = b.get("degree", 3)
            points = np.array(b["points"], dtype=float)
            if b.get("closed", False):
                self.closed = True
                points = np.vstack([points, points[:degree]])
                n = len(points)
                knots = np.arange(n + degree + 1, dtype=float)
            else:
                knots = np.array(b.get("knots") or clamped_uniform_knots(len(points), degree), dtype=float)
            self.curve = BSpline(knots, points, degree)
            self.begin, self.end = knots[degree], knots[len(knots) - degree - 1]
            breaks = np.unique(knots[degree:len(knots) - degree])
        else:
            self.closed = bool(spec.get("closed", False))
            u, pts = through_parameters(spec["through"], spec.get("parameterization", "centripetal"), self.closed)
            self.curve = CubicSpline(u, pts, bc_type="periodic" if self.closed else "natural")
            self.begin, self.end = u[0], u[-1]
            breaks = u
        self.breaks = breaks
        self.d1 = self.curve.derivative(1)
        self.d2 = self.curve.derivative(2)
        self.cumulative = [0.0]
        for a, b in zip(breaks, breaks[1:]):
            self.cumulative.append(self.cumulative[-1] + self._integral(a, b))
        self.length = self.cumulative[-1]

    def speed(self, u):
        return float(np.linalg.norm(self.d1(u)))

    def _integral(self, a, b):
        value, _ = quad(self.speed, a, b, epsabs=0, epsrel=2e-14, limit=200)
        return value

    def arc_length(self, u):
        k = max(0, min(np.searchsorted(self.breaks, u, side="right") - 1, len(self.breaks) - 2))
        return self.cumulative[k] + self._integral(self.breaks[k], u)

    def parameter(self, s):
        if self.closed:
            s = math.fmod(s, self.length)
            if s < 0:
                s += self.length
        s = min(max(s, 0.0), self.length)
        if s <= 0:
            return self.begin
        if s >= self.length:
            return self.end
        k = max(0, min(np.searchsorted(self.cumulative, s, side="right") - 1, len(self.breaks) - 2))
        a, b = self.breaks[k], self.breaks[k + 1]
        return brentq(lambda u: self.arc_length(u) - s, a, b, xtol=1e-15, rtol=8.9e-16, maxiter=200)

    def parameter_at_break(self, i):
        return self.breaks[i]


class Timing:
    """S(t) with S' and S''."""

    def __init__(self, spec, length):
        self.repeat = spec.get("repeat", 1)
        scale = length if spec.get("distance", "length") == "fraction" else 1.0
        if "constant_speed" in spec or "ease_in_out" in spec:
            form = spec.get("constant_speed") or spec.get("ease_in_out")
            self.kind = "constant" if "constant_speed" in spec else "ease"
            self.start, self.duration, self.length = form.get("start", 0.0), form["duration"], length
            self.t0, self.t1 = self.start, self.start + self.duration
            self.s_start, self.s_end = 0.0, length
        elif "bspline" in spec:
            b = spec["bspline"]
            degree = b.get("degree", 3)
            pts = np.array(b["points"], dtype=float) * np.array([1.0, scale])
            knots = np.array(b.get("knots") or clamped_uniform_knots(len(pts), degree), dtype=float)
            self.kind = "bspline"
            self.curve = BSpline(knots, pts, degree)
            self.d1, self.d2 = self.curve.derivative(1), self.curve.derivative(2)
            self.v0, self.v1 = knots[degree], knots[len(knots) - degree - 1]
            self.t0, self.t1 = float(self.curve(self.v0)[0]), float(self.curve(self.v1)[0])
            self.s_start, self.s_end = float(self.curve(self.v0)[1]), float(self.curve(self.v1)[1])
        else:
            keys = np.array(spec["through"], dtype=float) * np.array([1.0, scale])
            self.init_through(keys[:, 0], keys[:, 1], spec.get("start_speed"), spec.get("end_speed"), scale)
        self.cycle = self.t1 - self.t0

    def init_through(self, t, s, start_speed, end_speed, scale):
        self.kind = "through"
        start = (1, start_speed * scale) if start_speed is not None else (2, 0.0)
        end = (1, end_speed * scale) if end_speed is not None else (2, 0.0)
        self.spline = CubicSpline(t, s, bc_type=(start, end))
        self.t0, self.t1 = t[0], t[-1]
        self.s_start, self.s_end = s[0], s[-1]

    def local(self, t):
        if self.kind == "constant":
            x = (t - self.start) / self.duration
            return self.length * x, self.length / self.duration, 0.0
        if self.kind == "ease":
            x = (t - self.start) / self.duration
            d = self.duration
            return self.length * (3 * x * x - 2 * x ** 3), self.length * (6 * x - 6 * x * x) / d, self.length * (6 - 12 * x) / d ** 2
        if self.kind == "through":
            return float(self.spline(t)), float(self.spline(t, 1)), float(self.spline(t, 2))
        if t <= self.t0:
            v = self.v0
        elif t >= self.t1:
            v = self.v1
        else:
            v = brentq(lambda w: float(self.curve(w)[0]) - t, self.v0, self.v1, xtol=1e-15, rtol=8.9e-16, maxiter=200)
        s = float(self.curve(v)[1])
        (t1, s1), (t2, s2) = self.d1(v), self.d2(v)
        return s, s1 / t1, (s2 * t1 - s1 * t2) / t1 ** 3

    def at(self, t, left):
        if self.repeat == 1:
            return self.local(t)
        position = (t - self.t0) / self.cycle
        k = math.ceil(position) - 1 if left else math.floor(position)
        k = min(max(k, 0), self.repeat - 1)
        s, ds, dds = self.local(t - k * self.cycle)
        return s + k * (self.s_end - self.s_start), ds, dds


def motion(spec):
    if "keys" in spec:
        keys = spec["keys"]
        path = SpacePath({"through": [k["p"] for k in keys], "parameterization": spec.get("parameterization", "centripetal")})
        timing = Timing.__new__(Timing)
        timing.repeat = 1
        s_keys = [path.cumulative[i] for i in range(len(keys))]
        timing.init_through(np.array([k["t"] for k in keys], dtype=float), np.array(s_keys), spec.get("start_speed"),
                            spec.get("end_speed"), 1.0)
        timing.cycle = timing.t1 - timing.t0
        return path, timing
    path = SpacePath(spec["path"])
    return path, Timing(spec["timing"], path.length)


def state(path, timing, t, t_end):
    s, ds, dds = timing.at(t, left=(t == t_end))
    u = path.parameter(s)
    d1, d2 = path.d1(u), path.d2(u)
    n = np.linalg.norm(d1)
    tangent = d1 / n
    curvature = (d2 - np.dot(d2, tangent) * tangent) / (n * n)
    return np.array(path.curve(u), dtype=float), tangent * ds, tangent * dds + curvature * ds * ds


def check(source_dir, golden):
    spec_file = source_dir / "specs" / "examples" / (golden.stem + ".yaml")
    spec = yaml.safe_load(spec_file.read_text())
    path, timing = motion(spec)
    rows = list(csv.DictReader(golden.open()))
    t_end = timing.t0 + timing.cycle * timing.repeat
    worst = {"p": 0.0, "v": 0.0, "a": 0.0, "q": 0.0}
    vmax = amax = 1e-300
    results = []
    for row in rows:
        t = float(row["t"])
        p, v, a = state(path, timing, t, t_end)
        results.append((row, p, v, a))
        vmax, amax = max(vmax, np.linalg.norm(v)), max(amax, np.linalg.norm(a))
    rotation = spec.get("rotation")
    q_expected = None
    if rotation is None:
        q_expected = np.array([1.0, 0, 0, 0])
    elif "fixed" in rotation:
        q_expected = np.array(rotation["fixed"], dtype=float)
        q_expected = q_expected / np.linalg.norm(q_expected) * (1 if q_expected[0] >= 0 else -1)
    for row, p, v, a in results:
        got = lambda *names: np.array([float(row[n]) for n in names])
        worst["p"] = max(worst["p"], np.max(np.abs(got("px", "py", "pz") - p)) / path.length)
        worst["v"] = max(worst["v"], np.max(np.abs(got("vx", "vy", "vz") - v)) / vmax)
        worst["a"] = max(worst["a"], np.max(np.abs(got("ax", "ay", "az") - a)) / amax)
        if q_expected is not None:
            worst["q"] = max(worst["q"], np.max(np.abs(got("qw", "qx", "qy", "qz") - q_expected)),
                             np.max(np.abs(got("wx", "wy", "wz", "alphax", "alphay", "alphaz"))))
    ok = worst["p"] <= POSITION_TOL and worst["v"] <= DERIVATIVE_TOL and worst["a"] <= DERIVATIVE_TOL and worst["q"] <= 1e-15
    checked = "p, v, a" + (", q, w, alpha" if q_expected is not None else " (rotation: see test_rotation)")
    print(f"{'ok  ' if ok else 'FAIL'} {golden.name}: {len(rows)} rows, {checked}; max relative error "
          f"p {worst['p']:.1e}, v {worst['v']:.1e}, a {worst['a']:.1e}, q {worst['q']:.1e}")
    return ok


def main():
    source_dir = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2]
    goldens = sorted((source_dir / "tests" / "golden").glob("*.csv"))
    if not goldens:
        print("no golden files: run scripts/update-golden")
        return 1
    # QUADPACK warns when 2e-14 is at the edge of what float64 allows; the comparison decides.
    warnings.simplefilter("ignore")
    results = []
    for golden in goldens:
        try:
            results.append(check(source_dir, golden))
        except Exception as error:  # a form this checker does not know is a failure, not a pass
            print(f"FAIL {golden.name}: {type(error).__name__}: {error}")
            results.append(False)
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
