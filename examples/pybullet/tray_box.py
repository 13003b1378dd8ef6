#!/usr/bin/env python3
"""A scripted tray carrying a free 10 cm box in PyBullet, the tray's motion from scriptmotion.

    python examples/pybullet/tray_box.py specs/examples/02_simple_ease_in_out.yaml [--step 0.002]

Runs the scene three times, once for each velocity the tray can be given, and prints one JSON
line: the box's largest and final slip on the tray (mm) and whether it stayed on, for
- "inferred": backward differences of the poses (what Bullet infers for a kinematic body),
- "exact":    the exact v(t) and omega(t) at the step's start,
- "step":     the velocity of the step itself, motion.sample(..., velocity="step", step=h).

PyBullet has no kinematic flag: a mass-0 body is static, and Bullet's solver ignores a static
body's velocity (the box would feel a tray at rest). So the tray is a heavy dynamic body whose
pose and velocity are overwritten before every step (resetBasePositionAndOrientation and
resetBaseVelocity), with an upward force m g cancelling gravity over the step. Bullet's
velocities are in the WORLD frame (body_frame=False), its quaternions x, y, z, w (scriptmotion's
are w, x, y, z). Bullet multiplies the two bodies' friction coefficients: 1.0 x 0.8 gives 0.8.
"""

import argparse
import json

import numpy as np
import pybullet as p

import scriptmotion

TRAY_HALF = [0.3, 0.3, 0.01]  # m
BOX_HALF = 0.05  # a 10 cm cube
TRAY_MASS, BOX_MASS = 100.0, 0.1
GRAVITY = 9.81


def xyzw(q):  # scriptmotion's w, x, y, z to Bullet's x, y, z, w
    return [q[1], q[2], q[3], q[0]]


def backward_omega(q0, q1, h):  # the world-frame omega turning q0 into q1 in h (w, x, y, z)
    w0, v0 = q0[0], -np.asarray(q0[1:])  # q0* (conjugate)
    w1, v1 = q1[0], np.asarray(q1[1:])
    w = w1 * w0 - v1 @ v0
    v = w1 * v0 + w0 * v1 + np.cross(v1, v0)
    if w < 0:
        w, v = -w, -v  # the shorter way round
    norm = np.linalg.norm(v)
    return np.zeros(3) if norm == 0 else 2 * np.arctan2(norm, w) / h * v / norm


def run(motion, h, velocity):
    """Simulates the scene with the tray given `velocity`; returns the box's slips (m) and on-tray flag."""
    client = p.connect(p.DIRECT)
    p.setGravity(0, 0, -GRAVITY, physicsClientId=client)
    p.setPhysicsEngineParameter(fixedTimeStep=h, physicsClientId=client)
    steps = int(np.floor((motion.end_time - motion.start_time) / h + 1e-9))
    times = motion.start_time + h * np.arange(steps + 1)
    poses = motion.sample(times)
    if velocity == "step":
        vel = motion.sample(times, velocity="step", step=h)
    elif velocity == "exact":
        vel = motion.sample(times)

    def body(half, mass, friction):  # maximal coordinates: a btRigidBody, as in C++ Bullet
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
        uid = p.createMultiBody(mass, shape, useMaximalCoordinates=True, physicsClientId=client)
        p.changeDynamics(uid, -1, lateralFriction=friction, linearDamping=0, angularDamping=0,
                         physicsClientId=client)
        return uid

    tray = body(TRAY_HALF, TRAY_MASS, 1.0)
    box = body([BOX_HALF] * 3, BOX_MASS, 0.8)

    def place_tray(n):
        p.resetBasePositionAndOrientation(tray, poses.position[n], xyzw(poses.orientation[n]), physicsClientId=client)

    def set_tray(n, v, omega):  # the pose, the velocity and, for the next step only, m g upwards
        place_tray(n)
        p.resetBaseVelocity(tray, v, omega, physicsClientId=client)
        p.applyExternalForce(tray, -1, [0, 0, TRAY_MASS * GRAVITY], poses.position[n], p.WORLD_FRAME,
                             physicsClientId=client)

    def box_in_tray():  # the box's centre in the tray's frame
        tp, tq = p.getBasePositionAndOrientation(tray, physicsClientId=client)
        bp, _ = p.getBasePositionAndOrientation(box, physicsClientId=client)
        inv_p, inv_q = p.invertTransform(tp, tq)
        return np.array(p.multiplyTransforms(inv_p, inv_q, bp, [0, 0, 0, 1])[0])

    # The box resting on the tray's top face, the tray held at its first pose until it settles.
    set_tray(0, [0, 0, 0], [0, 0, 0])
    tp, tq = p.getBasePositionAndOrientation(tray, physicsClientId=client)
    bp, _ = p.multiplyTransforms(tp, tq, [0, 0, TRAY_HALF[2] + BOX_HALF], [0, 0, 0, 1])
    p.resetBasePositionAndOrientation(box, bp, tq, physicsClientId=client)
    for _ in range(int(0.2 / h)):
        set_tray(0, [0, 0, 0], [0, 0, 0])
        p.stepSimulation(physicsClientId=client)
    start = box_in_tray()

    max_slip, on_tray = 0.0, True
    for n in range(steps):
        if velocity == "inferred":
            m = max(n - 1, 0)
            v = (poses.position[n] - poses.position[m]) / h
            omega = backward_omega(poses.orientation[m], poses.orientation[n], h)
        else:
            v, omega = vel.velocity[n], vel.angular_velocity[n]
        set_tray(n, v, omega)
        p.stepSimulation(physicsClientId=client)
        place_tray(n + 1)  # the tray where the motion has it at t + h
        offset = box_in_tray() - start
        max_slip = max(max_slip, float(np.hypot(offset[0], offset[1])))
        on_tray &= bool(abs(offset[2]) < 0.01 and np.all(np.abs(box_in_tray()[:2]) < TRAY_HALF[:2]))
    p.disconnect(physicsClientId=client)
    return max_slip, float(np.hypot(offset[0], offset[1])), on_tray


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("spec")
    parser.add_argument("--step", type=float, default=0.002, help="the simulation's time step h (s)")
    args = parser.parse_args()
    motion = scriptmotion.load(args.spec)
    result = {"engine": "pybullet " + str(p.getAPIVersion()), "spec": args.spec, "h": args.step,
              "max_slip_mm": {}, "final_slip_mm": {}, "on_tray": {}}
    for velocity in ("inferred", "exact", "step"):
        max_slip, final_slip, on_tray = run(motion, args.step, velocity)
        result["max_slip_mm"][velocity] = round(1e3 * max_slip, 4)
        result["final_slip_mm"][velocity] = round(1e3 * final_slip, 4)
        result["on_tray"][velocity] = on_tray
    print(json.dumps(result))


if __name__ == "__main__":
    main()
