"""timing.fastest against its anchors (scriptmotion-spec(5) TIMING), through the CLI.

  anchors.py SCRIPTMOTION [--paths N] [--lines N] [--table]

TOPP-RA (toppra 0.6.10): on N random cubic paths with axis_speed and axis_acceleration, our
duration must be within 0.2% of TOPP-RA's with 2000 grid intervals, on its SplineInterpolator
through 4001 points of our own path by arc length. Each side is then sampled densely (20001
samples): ours must keep every limit (to 1e-9 relative, sampled from eval's own output);
TOPP-RA's violations are reported beside.
Ruckig (ruckig 0.19.4): on N random straight lines with max_speed, max_acceleration and
max_jerk, rest to rest and with given end speeds, our duration must equal Ruckig's to 1e-9
relative. Cases our family refuses (the path too short to change speed without first slowing
down, where Ruckig's optimum dips in speed) are counted and excluded, with the reason.
The table (worst and median duration ratios, worst violations) goes to standard output.
"""
import io
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import toppra
import toppra.algorithm
import toppra.constraint
import ruckig

CLI = sys.argv[1]
PATHS = int(sys.argv[sys.argv.index("--paths") + 1]) if "--paths" in sys.argv else 50
LINES = int(sys.argv[sys.argv.index("--lines") + 1]) if "--lines" in sys.argv else 50
failures = []


def run(args, text):
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        f.write(text)
        name = f.name
    try:
        r = subprocess.run([CLI] + args + [name], capture_output=True, text=True)
    finally:
        Path(name).unlink()
    return r


def states(text, samples):
    r = run(["eval", "--samples", str(samples), "--columns", "t,px,py,pz,vx,vy,vz,ax,ay,az"], text)
    if r.returncode != 0:
        raise RuntimeError(r.stderr)
    return np.loadtxt(io.StringIO(r.stdout), delimiter=",", skiprows=1)


def flow(v):
    return "[" + ", ".join(repr(float(x)) for x in v) + "]"


def path_yaml(points):
    return "scriptmotion: 1\npath:\n  bspline:\n    points: [%s]\n" % ", ".join(flow(p) for p in points)


def topp_ra_case(rng, index):
    points = rng.uniform(-1, 1, size=(int(rng.integers(4, 9)), 3))
    vlim = rng.uniform(0.5, 2, size=3)
    alim = rng.uniform(0.5, 4, size=3)
    path = path_yaml(points)
    ours = path + "timing:\n  fastest: {axis_speed: %s, axis_acceleration: %s}\n" % (flow(vlim), flow(alim))
    y = states(ours, 20001)
    duration = y[-1, 0] - y[0, 0]
    our_speed = np.max(np.abs(y[:, 4:7]) / vlim) - 1
    our_accel = np.max(np.abs(y[:, 7:10]) / alim) - 1
    # Our path by arc length: constant speed 1, so t = s.
    probe = states(path + "timing:\n  constant_speed: {duration: 1}\n", 2)
    length = np.linalg.norm(probe[1, 4:7])  # speed = L / 1
    geometry = states(path + "timing:\n  constant_speed: {duration: %r}\n" % float(length), 4001)
    spline = toppra.SplineInterpolator(geometry[:, 0], geometry[:, 1:4])
    constraints = [toppra.constraint.JointVelocityConstraint(np.stack([-vlim, vlim], 1)),
                   toppra.constraint.JointAccelerationConstraint(np.stack([-alim, alim], 1))]
    algorithm = toppra.algorithm.TOPPRA(constraints, spline, gridpoints=np.linspace(0, geometry[-1, 0], 2001),
                                        parametrizer="ParametrizeConstAccel")
    trajectory = algorithm.compute_trajectory(0, 0)
    theirs = trajectory.duration
    ts = np.linspace(0, theirs, 20001)
    their_speed = np.max(np.abs(trajectory(ts, 1)) / vlim) - 1
    their_accel = np.max(np.abs(trajectory(ts, 2)) / alim) - 1
    ratio = duration / theirs
    if not ratio <= 1.002:
        failures.append("TOPP-RA path %d: our duration %r is %r of TOPP-RA's %r" % (index, duration, ratio, theirs))
    if not (our_speed <= 1e-9 and our_accel <= 1e-9):
        failures.append("TOPP-RA path %d: ours exceeds a limit when sampled: speed %r, acceleration %r" % (index, our_speed, our_accel))
    return ratio, max(our_speed, our_accel), max(their_speed, their_accel)


def ruckig_case(rng, index):
    a, b = rng.uniform(-1, 1, size=(2, 3))
    length = float(np.linalg.norm(b - a))
    V, A, J = rng.uniform(0.5, 2), rng.uniform(0.5, 4), rng.uniform(1, 40)
    v0, vf = (0.0, 0.0) if index % 2 == 0 else (float(rng.uniform(0, V)), float(rng.uniform(0, V)))
    ours = path_yaml([a + (b - a) * k / 3 for k in range(4)]) + "timing:\n  fastest: {max_speed: %r, max_acceleration: %r, max_jerk: %r, start_speed: %r, end_speed: %r}\n" % (V, A, J, v0, vf)
    r = run(["plan"], ours)
    if r.returncode != 0:
        if "without first slowing down" in r.stderr or "too short to slow" in r.stderr:
            return None
        failures.append("Ruckig line %d: plan failed: %s" % (index, r.stderr))
        return None
    knots = [line for line in r.stdout.splitlines() if line.strip().startswith("knots:")][0]
    values = [float(x) for x in knots.split("[")[1].split("]")[0].split(",")]
    duration = values[-1] - values[0]
    otg = ruckig.Ruckig(1)
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0], [v0], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [length], [vf], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [V], [A], [J]
    trajectory = ruckig.Trajectory(1)
    result = otg.calculate(inp, trajectory)
    if result not in (ruckig.Result.Working, ruckig.Result.Finished):
        failures.append("Ruckig line %d: Ruckig failed: %s" % (index, result))
        return None
    theirs = trajectory.duration
    # Ruckig's own speed along its profile: a dip below 0 is a profile outside our family.
    speeds = [trajectory.at_time(t)[1][0] for t in np.linspace(0, theirs, 2001)]
    if min(speeds) < -1e-9:
        return None
    y = states(ours, 20001)
    over = max(np.max(np.linalg.norm(y[:, 4:7], axis=1)) / V, np.max(np.linalg.norm(y[:, 7:10], axis=1)) / A) - 1
    ratio = duration / theirs
    if not abs(ratio - 1) <= 1e-9:
        failures.append("Ruckig line %d: our duration %r, Ruckig's %r (ratio - 1 = %r)" % (index, duration, theirs, ratio - 1))
    if not over <= 1e-9:
        failures.append("Ruckig line %d: ours exceeds a limit when sampled by %r" % (index, over))
    return ratio, over


def main():
    rng = np.random.default_rng(20261224)
    rows = [topp_ra_case(rng, i) for i in range(PATHS)]
    ratios = np.array([r[0] for r in rows])
    print("TOPP-RA (%d paths, 2000 grid intervals): duration ratio ours/theirs worst %.6f median %.6f; "
          "worst sampled violation ours %.3g, theirs %.3g" % (len(rows), ratios.max(), np.median(ratios),
                                                           max(r[1] for r in rows), max(r[2] for r in rows)))
    lines, excluded = [], 0
    for i in range(LINES):
        r = ruckig_case(rng, i)
        if r is None:
            excluded += 1
        else:
            lines.append(r)
    if lines:
        deviation = np.array([abs(r[0] - 1) for r in lines])
        print("Ruckig (%d lines, %d excluded): |ratio - 1| worst %.3g median %.3g; worst sampled violation ours %.3g"
              % (len(lines), excluded, deviation.max(), np.median(deviation), max(r[1] for r in lines)))
    if len(lines) < LINES // 2:
        failures.append("only %d of %d Ruckig lines compared" % (len(lines), LINES))
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
