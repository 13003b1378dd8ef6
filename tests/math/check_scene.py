#!/usr/bin/env python3
"""Numeric check of tests/math/scene_math.md: the composed state of a body carried by another
(compose), its inverse (relative), a grandchild, and the look_at rates (T = d/|d| fed to the
follow_path frame of src/lib/rotation/follow_path.cpp with speed 1), at 50 digits with mpmath,
independent of the C++ code.

Every input state (a parent's or a child's r, v, a, q, omega, alpha) comes from smooth test
functions differentiated by mpmath's mp.diff (exact to about 40 digits here), never from the
formulas under test. Each formula is compared with central finite differences (FD) of the
composed positions, quaternions or frames at steps h and h/2: the FD error must fall as h^2
(ratio 4 within 2%) and the formula must agree with mp.diff of the composed functions to
1e-30 relative. Exit status 1 if any check fails.

Usage: check_scene.py
"""
import os
import random
import sys

import mpmath as mp

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "checks"))
from common import add, cross, dot, norm, scl, sub  # noqa: E402

mp.mp.dps = 50
H = mp.mpf("1e-3")
FAILURES = []


# --- vectors (tests/math/checks/common.py) and quaternions (w, x, y, z; Hamilton product; x -> q x q*)
def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return [aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw]


def qconj(q):
    return [q[0], -q[1], -q[2], -q[3]]


def qexp(v):  # half-angle: the rotation by 2|v| about v
    th = norm(v)
    if th == 0:
        return [mp.mpf(1), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
    return [mp.cos(th)] + scl(mp.sin(th) / th, v)


def rot(q, v):
    return qmul(qmul(q, [mp.mpf(0)] + list(v)), qconj(q))[1:]


def matrix(q):  # columns: the images of x, y, z
    return [rot(q, e) for e in ([1, 0, 0], [0, 1, 0], [0, 0, 1])]


def from_columns(a, b, c):  # rotation matrix (columns a, b, c) -> unit quaternion
    m = [[a[0], b[0], c[0]], [a[1], b[1], c[1]], [a[2], b[2], c[2]]]
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        s = 2 * mp.sqrt(1 + tr)
        q = [s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s]
    elif m[0][0] >= m[1][1] and m[0][0] >= m[2][2]:
        s = 2 * mp.sqrt(1 + m[0][0] - m[1][1] - m[2][2])
        q = [(m[2][1] - m[1][2]) / s, s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s]
    elif m[1][1] >= m[2][2]:
        s = 2 * mp.sqrt(1 + m[1][1] - m[0][0] - m[2][2])
        q = [(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s]
    else:
        s = 2 * mp.sqrt(1 + m[2][2] - m[0][0] - m[1][1])
        q = [(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4]
    return scl(1 / norm(q), q)


def unit(v):
    return scl(1 / norm(v), v)


# --- smooth test functions and their derivatives ------------------------------------------------
def smooth_vector(rng, size=1.0):
    """t -> a vector: a quadratic plus three sines per component (random)."""
    coeffs = [[mp.mpf(rng.uniform(-size, size)) for _ in range(3)] +
              [(mp.mpf(rng.uniform(-size, size) / 2), mp.mpf(rng.uniform(0.5, 3)), mp.mpf(rng.uniform(0, 6)))
               for _ in range(3)] for _ in range(3)]

    def f(t):
        return [c[0] + c[1] * t + c[2] * t * t + sum(a * mp.sin(w * t + p) for a, w, p in c[3:]) for c in coeffs]
    return f


def smooth_rotation(rng):
    """t -> a unit quaternion: q0 exp(v1(t)) exp(v2(t)), v1, v2 smooth (axes that move)."""
    q0 = unit([mp.mpf(rng.gauss(0, 1)) for _ in range(4)])
    v1, v2 = smooth_vector(rng, 0.7), smooth_vector(rng, 0.7)
    return lambda t: qmul(qmul(q0, qexp(v1(t))), qexp(v2(t)))


def derivatives(f, t):
    """(f, f', f'') of a vector function at t, each component by mp.diff (high precision)."""
    f0 = f(t)
    d1 = [mp.diff(lambda x, i=i: f(x)[i], t, 1) for i in range(len(f0))]
    d2 = [mp.diff(lambda x, i=i: f(x)[i], t, 2) for i in range(len(f0))]
    return f0, d1, d2


def rates(q, q1, q2):
    """omega = 2 q' q*, alpha = d omega/dt = 2 q'' q* + 2 q' q'* (vector parts; world frame)."""
    qc = qconj(q)
    omega = scl(2, qmul(q1, qc)[1:])
    alpha = scl(2, add(qmul(q2, qc)[1:], qmul(q1, qconj(q1))[1:]))
    return omega, alpha


def state(position, orientation, t):
    """A body's exact state at t from its position and orientation functions."""
    r, v, a = derivatives(position, t)
    q, q1, q2 = derivatives(orientation, t)
    w, al = rates(q, q1, q2)
    return dict(r=r, v=v, a=a, q=q, w=w, alpha=al)


def fd_state(position, orientation, t, h):
    """v, a, omega, alpha from central differences of r(t) and q(t) at step h (error O(h^2))."""
    rm, r0, rp = position(t - h), position(t), position(t + h)
    qm, q0, qp = orientation(t - h), orientation(t), orientation(t + h)
    v = [(p - m) / (2 * h) for p, m in zip(rp, rm)]
    a = [(p - 2 * c + m) / (h * h) for p, c, m in zip(rp, r0, rm)]
    q1 = [(p - m) / (2 * h) for p, m in zip(qp, qm)]
    q2 = [(p - 2 * c + m) / (h * h) for p, c, m in zip(qp, q0, qm)]
    w, al = rates(q0, q1, q2)
    return dict(v=v, a=a, w=w, alpha=al)


# --- the formulas under test (scene_math.md; composition.hpp, look_at.cpp, follow_path.cpp) ---
def compose(p, c):
    d = rot(p["q"], c["r"])
    carried = rot(p["q"], c["v"])   # R v_c
    spin = rot(p["q"], c["w"])      # R w_c
    w = p["w"]
    return dict(r=add(p["r"], d), v=add(p["v"], cross(w, d), carried),
                a=add(p["a"], cross(p["alpha"], d), cross(w, cross(w, d)), scl(2, cross(w, carried)), rot(p["q"], c["a"])),
                q=qmul(p["q"], c["q"]), w=add(w, spin), alpha=add(p["alpha"], rot(p["q"], c["alpha"]), cross(w, spin)))


def relative(p, x):
    back = qconj(p["q"])
    w = p["w"]
    d = sub(x["r"], p["r"])
    carried = sub(sub(x["v"], p["v"]), cross(w, d))
    spin = sub(x["w"], w)
    return dict(r=rot(back, d), v=rot(back, carried),
                a=rot(back, sub(x["a"], add(p["a"], cross(p["alpha"], d), cross(w, cross(w, d)), scl(2, cross(w, carried))))),
                q=qmul(back, x["q"]), w=rot(back, spin), alpha=rot(back, sub(sub(x["alpha"], p["alpha"]), cross(w, spin))))


def aim_derivatives(d, d1, d2):
    """T = d/n and its first two time derivatives (look_at.cpp)."""
    n = norm(d)
    t = scl(1 / n, d)
    n1 = dot(t, d1)
    p = sub(d1, scl(n1, t))
    t1 = scl(1 / n, p)
    p1 = sub(sub(d2, scl(n1, t1)), scl(dot(t1, d1) + dot(t, d2), t))
    t2 = scl(1 / n, sub(p1, scl(n1, t1)))
    return t, t1, t2


def follow_rates(u, T, K, K1):
    """follow_path.cpp: Omega and Omega' of the frame [T, u x T/sigma, T x e2] per unit of T's parameter."""
    uxt = cross(u, T)
    s2 = dot(uxt, uxt)
    tk = cross(T, K)
    rho = dot(u, T) * dot(u, tk) / s2
    rho1 = ((dot(u, K) * dot(u, tk) + dot(u, T) * dot(u, cross(T, K1))) / s2
            - 2 * dot(u, T) * dot(u, tk) * dot(uxt, cross(u, K)) / s2 ** 2)
    return add(tk, scl(rho, T)), add(cross(T, K1), scl(rho1, T), scl(rho, K))


def aim_frame(u, T):
    e2 = unit(cross(u, T))
    return T, e2, cross(T, e2)


# --- reporting ---------------------------------------------------------------------------------
def relative_error(x, ref):
    return max(abs(a - b) for a, b in zip(x, ref)) / max(max(abs(b) for b in ref), mp.mpf(1e-300))


def check_fd(label, formula, fd_h, fd_h2, exact, worst):
    """Formula vs FD at h and h/2 (ratio ~4) and vs the exact (mp.diff) derivative."""
    e1, e2, e0 = relative_error(fd_h, formula), relative_error(fd_h2, formula), relative_error(exact, formula)
    ratio = e1 / e2
    w = worst.setdefault(label, [0, 0, mp.inf, 0, 0])
    w[0], w[1], w[2], w[3], w[4] = max(w[0], e1), max(w[1], e2), min(w[2], ratio), max(w[3], ratio), max(w[4], e0)
    if not (mp.mpf("3.92") < ratio < mp.mpf("4.08")) or e0 > mp.mpf("1e-30"):
        FAILURES.append(f"{label}: FD ratio {mp.nstr(ratio, 5)}, error against mp.diff {mp.nstr(e0, 3)}")


def report(title, worst):
    print(title)
    for label, (e1, e2, lo, hi, e0) in worst.items():
        print(f"  {label:34s} FD err h: {mp.nstr(e1, 3):9s} h/2: {mp.nstr(e2, 3):9s} ratio {float(lo):.4f}..{float(hi):.4f}"
              f"   vs mp.diff: {mp.nstr(e0, 3)}")


# --- the checks --------------------------------------------------------------------------------
def chain_checks(rng):
    worst_child, worst_grand, worst_inverse, worst_rq = {}, {}, 0, 0
    for _ in range(3):
        rp, qp = smooth_vector(rng), smooth_rotation(rng)       # parent, world frame
        rc, qc = smooth_vector(rng, 0.5), smooth_rotation(rng)  # child, parent's frame
        rg, qg = smooth_vector(rng, 0.3), smooth_rotation(rng)  # grandchild, child's frame
        child_r = lambda t: add(rp(t), rot(qp(t), rc(t)))
        child_q = lambda t: qmul(qp(t), qc(t))
        grand_r = lambda t: add(child_r(t), rot(child_q(t), rg(t)))
        grand_q = lambda t: qmul(child_q(t), qg(t))
        for _ in range(2):
            t = mp.mpf(rng.uniform(-1, 1))
            p, c, g = state(rp, qp, t), state(rc, qc, t), state(rg, qg, t)
            world_c = compose(p, c)
            world_g = compose(world_c, g)
            for label, world, fr, fq, worst in (("child", world_c, child_r, child_q, worst_child),
                                                ("grandchild", world_g, grand_r, grand_q, worst_grand)):
                exact = state(fr, fq, t)
                f1, f2 = fd_state(fr, fq, t, H), fd_state(fr, fq, t, H / 2)
                for key, name in (("v", "v"), ("a", "a"), ("w", "omega"), ("alpha", "alpha")):
                    check_fd(name, world[key], f1[key], f2[key], exact[key], worst)
                e = max(relative_error(world["r"], fr(t)), relative_error(world["q"], fq(t)))
                worst_rq = max(worst_rq, e)
                if e > mp.mpf("1e-45"):
                    FAILURES.append(f"{label} r, q: {mp.nstr(e, 3)}")
            back = relative(p, world_c)
            for key in ("r", "v", "a", "q", "w", "alpha"):
                worst_inverse = max(worst_inverse, relative_error(back[key], c[key]))
    report("compose(parent, own): child (3 random rigs x 2 times)", worst_child)
    report("compose(compose(parent, child), grandchild)", worst_grand)
    print(f"r = r_p + R rho, q = q_p q_c against the composed functions: worst relative error {mp.nstr(worst_rq, 3)}")
    print(f"relative(parent, compose(parent, own)) == own: worst relative error {mp.nstr(worst_inverse, 3)}")
    if worst_inverse > mp.mpf("1e-40"):
        FAILURES.append(f"relative: {mp.nstr(worst_inverse, 3)}")


def look_at_checks(rng):
    worst, worst_t, worst_aim = {}, 0, 0
    axes = [([1, 0, 0], [0, 0, 1], None), ([0, 0, -1], [0, 0, 1], [0, 1, 0]),  # the camera of the spec(5) note
            (unit([mp.mpf(rng.gauss(0, 1)) for _ in range(3)]), unit([mp.mpf(rng.gauss(0, 1)) for _ in range(3)]), None)]
    for forward, up, body_up in axes:
        forward, up = [mp.mpf(x) for x in forward], [mp.mpf(x) for x in up]
        w = [mp.mpf(x) for x in (body_up or up)]
        b = unit(sub(w, scl(dot(w, forward), forward)))
        body_inverse = qconj(from_columns(forward, cross(b, forward), b))
        body, target = smooth_vector(rng), smooth_vector(rng)
        d_of = lambda t: sub(target(t), body(t))
        T_of = lambda t: unit(d_of(t))

        def q_of(t):
            return qmul(from_columns(*aim_frame(up, T_of(t))), body_inverse)
        for _ in range(3):
            t = mp.mpf(rng.uniform(-1, 1))
            d, d1, d2 = derivatives(d_of, t)  # target's v, a less the body's
            T, T1, T2 = aim_derivatives(d, d1, d2)
            Tx, Tx1, Tx2 = derivatives(T_of, t)
            worst_t = max(worst_t, relative_error(T1, Tx1), relative_error(T2, Tx2))
            omega, alpha = follow_rates(up, T, T1, T2)  # speed 1, no acceleration
            # A sign-continuous quaternion near t for the FD (from_columns may switch branch).
            q0 = q_of(t)
            aligned = lambda x: (lambda q: q if dot(q, q0) > 0 else scl(-1, q))(q_of(x))
            exact = state(lambda x: [0, 0, 0], aligned, t)
            f1, f2 = fd_state(lambda x: [0, 0, 0], aligned, t, H), fd_state(lambda x: [0, 0, 0], aligned, t, H / 2)
            check_fd("omega", omega, f1["w"], f2["w"], exact["w"], worst)
            check_fd("alpha", alpha, f1["alpha"], f2["alpha"], exact["alpha"], worst)
            aim = rot(q0, forward)
            e = norm(cross(aim, T))
            worst_aim = max(worst_aim, e)
            if e > mp.mpf("1e-45") or dot(aim, T) < 0:
                FAILURES.append(f"aim error {mp.nstr(e, 3)}")
    print(f"look_at: T', T'' of T = d/|d| against mp.diff: worst relative error {mp.nstr(worst_t, 3)}")
    if worst_t > mp.mpf("1e-30"):
        FAILURES.append(f"T', T'': {mp.nstr(worst_t, 3)}")
    print(f"look_at: aim error |R(q) forward x T|: worst {mp.nstr(worst_aim, 3)}")
    report("look_at: Omega, Omega' of follow_path.cpp with T = d/|d| (not an arc-length tangent), 3 axis sets x 3 times",
           worst)


def closed_forms():
    """Turntable at a constant rate W about z; a point at radius R0; a slider at radial speed c."""
    W, R0, c, t = mp.mpf("1.5"), mp.mpf("0.4"), mp.mpf("0.25"), mp.mpf("0.7")
    qp = lambda x: qexp([0, 0, W * x / 2])
    p = state(lambda x: [0, 0, 0], qp, t)
    fixed = dict(r=[R0, 0, 0], v=[0, 0, 0], a=[0, 0, 0], q=[1, 0, 0, 0], w=[0, 0, 0], alpha=[0, 0, 0])
    world = compose(p, fixed)
    e_centripetal = relative_error(world["a"], scl(-W * W, world["r"]))
    rho = R0 + c * t
    slider = dict(r=[rho, 0, 0], v=[c, 0, 0], a=[0, 0, 0], q=[1, 0, 0, 0], w=[0, 0, 0], alpha=[0, 0, 0])
    world = compose(p, slider)
    carried = rot(p["q"], slider["v"])
    expected = add(scl(-W * W, world["r"]), scl(2, cross([0, 0, W], carried)))  # centripetal + Coriolis
    e_coriolis = relative_error(world["a"], expected)
    print(f"turntable at {W} rad/s: a = -w^2 r at radius {R0}: relative error {mp.nstr(e_centripetal, 3)}; "
          f"slider at {c} m/s: a = -w^2 r + 2 w x v: relative error {mp.nstr(e_coriolis, 3)} "
          f"(|2 w x v| = {mp.nstr(2 * W * c, 6)})")
    if max(e_centripetal, e_coriolis) > mp.mpf("1e-35"):
        FAILURES.append("closed forms")


def main():
    rng = random.Random(19)
    chain_checks(rng)
    look_at_checks(rng)
    closed_forms()
    for f in FAILURES:
        print("FAIL", f)
    print(f"check_scene: {len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
