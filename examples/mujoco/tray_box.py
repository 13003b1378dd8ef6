#!/usr/bin/env python3
"""A scripted tray carrying a free 10 cm box in MuJoCo, the tray's motion from scriptmotion.

    python examples/mujoco/tray_box.py specs/examples/02_simple_ease_in_out.yaml [--step 0.002]

Runs the scene three times, once for each velocity the tray can be given, and prints one JSON
line: the box's largest and final slip on the tray (mm) and whether it stayed on, for
- "inferred": backward differences of the poses (what an engine infers from poses alone),
- "exact":    the exact v(t) and omega(t) at the step's start,
- "step":     the velocity of the step itself, motion.sample(..., velocity="step", step=h):
              the constant velocities that carry pose(t) to pose(t + h) in one step h.

MuJoCo conventions this relies on:
- Mocap bodies are moved by pose only and have no velocity, so contacts see a tray at rest
  (the box falls off). The tray is therefore a free-joint body whose qpos and qvel are
  overwritten before every mj_step, with gravity compensation so it does not fall in the step.
- A free joint's qpos is [x, y, z, qw, qx, qy, qz]; its qvel is [v, omega] with v in the WORLD
  frame and omega in the BODY (local) frame: hence body_frame=True.
- Contacts are soft: with the default solref (a 0.02 s time constant) the box creeps ~15 mm
  on example 02 whatever the tray's velocity. The stiffest contact MuJoCo allows (time
  constant 2 h, solimp near 1) leaves the slip that the velocity choice causes.
"""

import argparse
import json

import mujoco
import numpy as np

import scriptmotion

TRAY_HALF = [0.3, 0.3, 0.01]  # m
BOX_HALF = 0.05  # a 10 cm cube
FRICTION = 0.8

SCENE = f"""
<mujoco>
  <option timestep="{{h}}" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="tray" gravcomp="1">
      <freejoint name="tray"/>
      <geom type="box" size="{' '.join(map(str, TRAY_HALF))}" mass="100" friction="{FRICTION} 0.005 0.0001"
            solref="{{stiff}} 1" solimp="0.99 0.999 0.0001"/>
    </body>
    <body name="box">
      <freejoint name="box"/>
      <geom type="box" size="{BOX_HALF} {BOX_HALF} {BOX_HALF}" mass="0.1" friction="{FRICTION} 0.005 0.0001"
            solref="{{stiff}} 1" solimp="0.99 0.999 0.0001"/>
    </body>
  </worldbody>
</mujoco>
"""


def run(motion, h, velocity):
    """Simulates the scene with the tray given `velocity`; returns the box's slips (m) and on-tray flag."""
    model = mujoco.MjModel.from_xml_string(SCENE.replace("{h}", repr(h)).replace("{stiff}", repr(2 * h)))
    data = mujoco.MjData(model)
    steps = int(np.floor((motion.end_time - motion.start_time) / h + 1e-9))
    times = motion.start_time + h * np.arange(steps + 1)
    poses = motion.sample(times)  # the exact poses; orientation is w, x, y, z like MuJoCo's
    if velocity == "step":
        vel = motion.sample(times, velocity="step", step=h, body_frame=True)
    elif velocity == "exact":
        vel = motion.sample(times, body_frame=True)

    def set_tray(n, qvel):
        data.qpos[0:3] = poses.position[n]
        data.qpos[3:7] = poses.orientation[n]
        data.qvel[0:6] = qvel

    def box_in_tray():  # the box's centre in the tray's frame
        rot = data.xmat[1].reshape(3, 3)
        return rot.T @ (data.xpos[2] - data.xpos[1])

    # The box resting on the tray's top face, the tray held at its first pose until it settles.
    rest = np.array([0.0, 0.0, TRAY_HALF[2] + BOX_HALF])
    set_tray(0, np.zeros(6))
    mujoco.mj_kinematics(model, data)
    data.qpos[7:10] = data.xpos[1] + data.xmat[1].reshape(3, 3) @ rest
    data.qpos[10:14] = data.xquat[1]
    for _ in range(int(0.2 / h)):
        set_tray(0, np.zeros(6))
        mujoco.mj_step(model, data)
    start = box_in_tray()

    qpos_before = np.array(data.qpos)
    max_slip, on_tray = 0.0, True
    for n in range(steps):
        if velocity == "inferred":  # backward difference of the last two poses, as qvel: world v, body omega
            set_tray(n, 0)
            qvel = np.zeros(model.nv)  # of every joint; the tray's are the first 6
            mujoco.mj_differentiatePos(model, qvel, h, qpos_before, data.qpos)
            qpos_before, qvel = np.array(data.qpos), qvel[0:6]
        else:
            qvel = np.concatenate([vel.velocity[n], vel.angular_velocity[n]])
        set_tray(n, qvel)
        mujoco.mj_step(model, data)
        offset = box_in_tray() - start
        max_slip = max(max_slip, float(np.hypot(offset[0], offset[1])))
        on_tray &= bool(abs(offset[2]) < 0.01 and np.all(np.abs(box_in_tray()[:2]) < TRAY_HALF[:2]))
    set_tray(steps, 0)  # the tray's last pose, for the final slip in its frame
    mujoco.mj_kinematics(model, data)
    offset = box_in_tray() - start
    return max_slip, float(np.hypot(offset[0], offset[1])), on_tray


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("spec")
    parser.add_argument("--step", type=float, default=0.002, help="the simulation's time step h (s)")
    args = parser.parse_args()
    motion = scriptmotion.load(args.spec)
    result = {"engine": "mujoco " + mujoco.__version__, "spec": args.spec, "h": args.step,
              "max_slip_mm": {}, "final_slip_mm": {}, "on_tray": {}}
    for velocity in ("inferred", "exact", "step"):
        max_slip, final_slip, on_tray = run(motion, args.step, velocity)
        result["max_slip_mm"][velocity] = round(1e3 * max_slip, 4)
        result["final_slip_mm"][velocity] = round(1e3 * final_slip, 4)
        result["on_tray"][velocity] = on_tray
    print(json.dumps(result))


if __name__ == "__main__":
    main()
