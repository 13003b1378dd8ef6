#!/usr/bin/env python3
"""Independent reference values for tests/test_rotation.cpp, from the math checks in
tests/math/checks (quat_interp.py, quat.py, check_follow.py, motion.py, common.py).

Cases, each a spec (numbers as shortest round-trip repr) and samples of q, omega, alpha:

  through_*   rotation.through: the key solver of quat_interp.py (numpy, Newton with a
              finite-difference Jacobian) gives the steps omega_i; q(t) is then the KKS
              product q_0 prod exp(omega_i Btilde_i(t)) at 50 digits (mpmath), and omega,
              alpha are 4th-order finite differences of it at h = 1e-12 (omega = 2 q' q*,
              alpha = 2 vec(q'' q* + q' q'*)): no closed form is used.
  follow_*    rotation.follow_path on check_follow.py's random motion (seed 5), parameters
              rounded to doubles: q from the frame [T, e2, e3] of follow_path and omega,
              alpha from its closed form at 50 digits (verified there against finite
              differences of R(t) to 1e-26).

Regenerate (the output is committed; the test suite never runs Python):

    python3 -m venv .venv-rot
    .venv-rot/bin/pip install numpy==2.3.5 scipy==1.16.3 mpmath==1.3.0
    .venv-rot/bin/python tests/reference/rotation_reference.py > tests/reference/rotation_reference.txt

MATH_CHECKS may point at another copy of the math checks (default tests/math/checks). Output, line by line: `case NAME`, `spec N` and N lines of YAML, `samples K`
and K lines `t qw qx qy qz wx wy wz alphax alphay alphaz`, then `end`. '#' starts a comment.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.environ.get("MATH_CHECKS", os.path.join(HERE, "..", "math", "checks")))

import mpmath as mp  # noqa: E402
import numpy as np  # noqa: E402

import common  # noqa: E402
from common import P, find_span, ders_basis, fd_derivs, BSpline  # noqa: E402
import quat  # noqa: E402
from quat_interp import Interp, random_keys  # noqa: E402
from motion import Motion, random_motion  # noqa: E402
from check_follow import follow, frame  # noqa: E402

mp.mp.dps = 50


def r(x):
    """Shortest round-trip text of a double."""
    return repr(float(x))


def vec_text(v):
    return "[" + ", ".join(r(x) for x in v) + "]"


def kks_q(knots, q0, steps, t):
    """q(t) = q_0 prod_i exp(omega_i Btilde_i(t)) at mpmath precision."""
    span = find_span(knots, P, t)
    N = ders_basis(knots, P, span, t, 0)[0]          # N_{span-3+j}, j = 0..3
    n = len(steps)
    q = list(q0)
    for i in range(1, n + 1):
        bt = sum(N[j] for j in range(4) if span - 3 + j >= i)   # Btilde_i = sum_{j >= i} N_j
        if i <= span - 3:
            bt = mp.mpf(1)
        if bt == 0:
            continue
        q = quat.qmul(q, quat.qexp([bt * c for c in steps[i - 1]]))
    return q


def rates_by_fd(f, t):
    h = mp.mpf("1e-12")
    d1, d2, _ = fd_derivs(f, t, h)
    q = f(t)
    qc = quat.qconj(q)
    w = [2 * x for x in quat.qmul(d1, qc)[1:]]
    a = [2 * (x + y) for x, y in zip(quat.qmul(d2, qc)[1:], quat.qmul(d1, quat.qconj(d1))[1:])]
    return q, w, a


def through_case(name, seed, count, lo, hi, spacing, w0=None, w1=None):
    rng = np.random.default_rng(seed)
    T, keys = random_keys(rng, count - 1, lo, hi)
    T = np.r_[0, np.cumsum(rng.uniform(spacing[0], spacing[1], size=count - 1))]
    I = Interp(T, keys, w0, w1)
    x, hist = I.solve("newton")
    assert hist[-1] < 1e-13, hist
    knots = [mp.mpf(float(k)) for k in I.knots]
    steps = [[mp.mpf(float(c)) for c in w] for w in I.omegas(x)[1:]]
    q0 = [mp.mpf(float(c)) for c in I.p[0]]
    spec = ["scriptmotion: 1", f"name: {name}",
            "path: {bspline: {points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 0]]}}",
            f"timing: {{constant_speed: {{start: 0, duration: {r(T[-1])}}}}}",
            "rotation:", "  through:"]
    for t, q in zip(T, keys):
        spec.append(f"    - {{t: {r(t)}, q: {vec_text(q)}}}")
    if w0 is not None:
        spec.append(f"  start_angular_velocity: {vec_text(w0)}")
        spec.append(f"  end_angular_velocity: {vec_text(w1)}")
    samples = []
    srng = np.random.default_rng(seed + 1)
    for k in range(count - 1):                       # one time inside every key interval, and one more
        for f in sorted(srng.uniform(0.05, 0.95, size=2)):
            t = mp.mpf(float(T[k] + f * (T[k + 1] - T[k])))
            samples.append((t,) + rates_by_fd(lambda s: kks_q(knots, q0, steps, s), t))
    return name, spec, samples


def quat_from_frame(e1, e2, e3):
    """Unit quaternion of the rotation with columns e1, e2, e3 (Shepperd), at mpmath precision."""
    m = [[e1[0], e2[0], e3[0]], [e1[1], e2[1], e3[1]], [e1[2], e2[2], e3[2]]]
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr >= max(m[0][0], m[1][1], m[2][2]):
        s = 2 * mp.sqrt(1 + tr)
        return [s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s]
    i = max(range(3), key=lambda k: m[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2 * mp.sqrt(1 + m[i][i] - m[j][j] - m[k][k])
    q = [None] * 4
    q[0] = (m[k][j] - m[j][k]) / s
    q[1 + i] = s / 4
    q[1 + j] = (m[j][i] + m[i][j]) / s
    q[1 + k] = (m[k][i] + m[i][k]) / s
    return q


def follow_case(name, seed):
    m0 = random_motion(common.rng_default(seed))
    # Round every parameter to a double, then rebuild: the C++ side reads exactly these numbers.
    C = BSpline([float(k) for k in m0.C.k], [[float(c) for c in p] for p in m0.C.c])
    V = BSpline([float(k) for k in m0.V.k], [[float(c) for c in p] for p in m0.V.c])
    m = Motion(C, V)
    spec = ["scriptmotion: 1", f"name: {name}", "path:", "  bspline:",
            "    points: [" + ", ".join(vec_text(p) for p in C.c) + "]",
            "    knots: [" + ", ".join(r(k) for k in C.k) + "]",
            "timing:", "  bspline:",
            "    points: [" + ", ".join(vec_text(p) for p in V.c) + "]",
            "    knots: [" + ", ".join(r(k) for k in V.k) + "]",
            "rotation:", "  follow_path:"]
    samples = []
    rng = common.rng_default(seed + 100)
    for _ in range(6):
        t = mp.mpf(float(rng.uniform(0.1, 1.9)))
        T = m.analytic(t)["T"]
        e1, e2, e3 = frame(T)
        omega, alpha, _ = follow(m, t)
        samples.append((t, quat_from_frame(e1, e2, e3), omega, alpha))
    return name, spec, samples


def main():
    cases = [
        through_case("through_90_150", 7, 8, 90, 150, (0.5, 1.5)),
        through_case("through_end_velocities", 11, 6, 10, 90, (0.5, 1.5), w0=[0.3, -1.2, 0.8], w1=[-0.5, 0.4, 1.5]),
        through_case("through_uneven_120_175", 3, 10, 120, 175, (0.2, 2.0)),
        follow_case("follow_random_seed5", 5),
    ]
    print("# Reference values for tests/test_rotation.cpp, written by tests/reference/rotation_reference.py")
    print(f"# (numpy {np.__version__}, mpmath {mp.__version__}). Do not edit: regenerate.")
    for name, spec, samples in cases:
        print(f"case {name}")
        print(f"spec {len(spec)}")
        for line in spec:
            print(line)
        print(f"samples {len(samples)}")
        for t, q, w, a in samples:
            print(" ".join(r(x) for x in [t, *q, *w, *a]))
        print("end")


if __name__ == "__main__":
    main()
