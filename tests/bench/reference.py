#!/usr/bin/env python3
"""High-precision reference for the benchmark's accuracy report (run once; output committed).

The reference path of the performance issue: a clamped cubic B-spline through 10 control
points with uniform interior knots i/7. For s_k = k L / N, k = 0..N, it prints u*(s_k), the
exact inverse arc length, and C(u*), to 20 significant digits, computed with mpmath at 40
digits (tanh-sinh quadrature per knot span, Newton on S(u) = s).

Usage: reference.py > reference_path.txt   (takes a few minutes)
"""
import mpmath as mp

mp.mp.dps = 40
POINTS = [(0, 0, 0), (1, 2, 0), (3, 3, 1), (4, 1, 2), (6, 0, 2), (7, 2, 1), (9, 3, 0), (10, 1, -1), (12, 0, 0), (13, 2, 1)]
DEGREE = 3
N = 200
KNOTS = [mp.mpf(0)] * 4 + [mp.mpf(i) / 7 for i in range(1, 7)] + [mp.mpf(1)] * 4


def de_boor(u, derivative=0):
    """C(u) or C'(u) by evaluating the basis functions recursively (Cox-de Boor)."""
    span = max(i for i in range(DEGREE, len(POINTS)) if KNOTS[i] <= u) if u < 1 else len(POINTS) - 1

    def basis(i, p, x):
        if p == 0:
            return mp.mpf(1) if KNOTS[i] <= x < KNOTS[i + 1] or (x == 1 and i == span) else mp.mpf(0)
        a = (x - KNOTS[i]) / (KNOTS[i + p] - KNOTS[i]) * basis(i, p - 1, x) if KNOTS[i + p] != KNOTS[i] else 0
        b = (KNOTS[i + p + 1] - x) / (KNOTS[i + p + 1] - KNOTS[i + 1]) * basis(i + 1, p - 1, x) if KNOTS[i + p + 1] != KNOTS[i + 1] else 0
        return a + b

    def dbasis(i, p, x):
        a = p / (KNOTS[i + p] - KNOTS[i]) * basis(i, p - 1, x) if KNOTS[i + p] != KNOTS[i] else 0
        b = p / (KNOTS[i + p + 1] - KNOTS[i + 1]) * basis(i + 1, p - 1, x) if KNOTS[i + p + 1] != KNOTS[i + 1] else 0
        return a - b

    f = basis if derivative == 0 else dbasis
    out = [mp.mpf(0)] * 3
    for i in range(span - DEGREE, span + 1):
        w = f(i, DEGREE, u)
        for c in range(3):
            out[c] += w * POINTS[i][c]
    return out


def speed(u):
    d = de_boor(u, 1)
    return mp.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2)


breaks = [mp.mpf(i) / 7 for i in range(8)]
span_length = [mp.quad(speed, [a, b]) for a, b in zip(breaks, breaks[1:])]
cumulative = [mp.mpf(0)]
for length in span_length:
    cumulative.append(cumulative[-1] + length)
L = cumulative[-1]


def arc_length(u):
    k = min(int(u * 7), 6)
    return cumulative[k] + mp.quad(speed, [breaks[k], u])


print(f"# reference path: length and, for s_k = k L / {N}, u*(s_k) and C(u*) (tests/bench/reference.py)")
print(mp.nstr(L, 20))
u = mp.mpf(0)
for k in range(N + 1):
    s = L * k / N
    if 0 < k < N:
        for _ in range(60):
            step = (arc_length(u) - s) / speed(u)
            u -= step
            if abs(step) < mp.mpf(10) ** -35:
                break
    else:
        u = mp.mpf(k // N)
    p = de_boor(u)
    print(" ".join(mp.nstr(x, 20) for x in (s, u, p[0], p[1], p[2])))
