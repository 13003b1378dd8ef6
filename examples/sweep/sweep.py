#!/usr/bin/env python3
"""A feeder-tray design sweep on Dask: frequency x amplitude x tray angle, each variant a set of
overrides of feeder_tray.yaml, run through the MuJoCo tray example's physics with step velocities.

    python examples/sweep/sweep.py                      # 6 x 6 x 6 = 216 variants, LocalCluster
    python examples/sweep/sweep.py --workers 2 --out sweep-out
    python examples/sweep/sweep.py --scheduler tcp://host:8786   # an existing cluster
    python examples/sweep/sweep.py --serial             # no Dask: the same results, one process
    python examples/sweep/sweep.py --print-overrides    # one line of --set options per variant

Writes OUT/sweep.csv (one row per variant: its parameters, the box's largest and final slip on
the tray in mm, whether it stayed on) and OUT/slip.svg (the final slip against frequency and
amplitude, one panel per tray angle). Each task gets a Motion (pickled as its spec text and
overrides, rebuilt on the worker bit for bit), so a worker needs scriptmotion and mujoco but
not the spec file; the results equal a serial run's bit for bit (test_sweep.py checks it).
"""

import argparse
import csv
import math
import os
import pathlib
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "mujoco"))

import scriptmotion  # noqa: E402

SPEC = HERE / "feeder_tray.yaml"
STEP = 0.001  # the simulation's time step h (s)
DURATION = 0.2  # s of shaking per variant (whole laps, at least this long)

FREQUENCIES_HZ = [20, 30, 40, 50, 60, 70]
AMPLITUDES_MM = [0.5, 0.75, 1.0, 1.25, 1.5, 2.0]
ANGLES_DEG = [0, 10, 20, 30, 40, 50]


def ellipse(amplitude_m, angle_deg):
    """The feeder's loop: (A cos a, 0, 0.3 A sin a), a = 0, -60, ..., -300 degrees, turned up by
    the tray angle about y (feeder_tray.yaml's points, for A = 1 mm and 20 degrees)."""
    t = math.radians(angle_deg)
    points = []
    for k in range(6):
        a = math.radians(-60 * k)
        x, z = amplitude_m * math.cos(a), 0.3 * amplitude_m * math.sin(a)
        points.append([x * math.cos(t) - z * math.sin(t), 0.0, x * math.sin(t) + z * math.cos(t)])
    return points


def variants(frequencies=FREQUENCIES_HZ, amplitudes=AMPLITUDES_MM, angles=ANGLES_DEG):
    """Each variant's parameters and its overrides of feeder_tray.yaml."""
    out = []
    for f in frequencies:
        for a in amplitudes:
            for angle in angles:
                overrides = {
                    "path.through": ellipse(a * 1e-3, angle),
                    "timing.constant_speed.duration": 1.0 / f,
                    "timing.repeat": max(1, math.ceil(DURATION * f - 1e-9)),
                }
                out.append(({"frequency_hz": f, "amplitude_mm": a, "angle_deg": angle}, overrides))
    return out


def set_options(overrides):
    """The overrides as scriptmotion's --set options (what the shell variant runs)."""
    return [f"--set {key}={scriptmotion._yaml_value(value).replace(' ', '')}" for key, value in overrides.items()]


def simulate(motion, step=STEP):
    """The MuJoCo tray example's physics with step velocities: (max slip, final slip) in mm, on tray."""
    import tray_box  # examples/mujoco, on sys.path (and PYTHONPATH for the workers)

    max_slip, final_slip, on_tray = tray_box.run(motion, step, "step")
    return 1e3 * max_slip, 1e3 * final_slip, on_tray


def run_serial(cases, step=STEP):
    return [simulate(scriptmotion.load(SPEC, overrides=o), step) for _, o in cases]


def run_dask(cases, client, step=STEP):
    motions = [scriptmotion.load(SPEC, overrides=o) for _, o in cases]
    futures = client.map(simulate, motions, step=step, pure=False)
    return client.gather(futures)


def local_client(workers):
    from dask.distributed import Client, LocalCluster

    # The workers are new processes: they find tray_box (and this file) through PYTHONPATH.
    paths = [str(HERE.parent / "mujoco"), str(HERE)]
    os.environ["PYTHONPATH"] = os.pathsep.join(paths + [p for p in [os.environ.get("PYTHONPATH")] if p])
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
    return Client(cluster)


def write_csv(path, cases, results):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["frequency_hz", "amplitude_mm", "angle_deg", "max_slip_mm", "final_slip_mm", "on_tray"])
        for (p, _), (max_slip, final_slip, on_tray) in zip(cases, results):
            w.writerow([p["frequency_hz"], p["amplitude_mm"], p["angle_deg"], repr(max_slip), repr(final_slip),
                        int(on_tray)])


def write_svg(path, cases, results):
    """Final slip against frequency (x) and amplitude (y), one heat-map panel per tray angle."""
    freqs = sorted({p["frequency_hz"] for p, _ in cases})
    amps = sorted({p["amplitude_mm"] for p, _ in cases})
    angles = sorted({p["angle_deg"] for p, _ in cases})
    slip = {(p["frequency_hz"], p["amplitude_mm"], p["angle_deg"]): r[1] for (p, _), r in zip(cases, results)}
    top = max(slip.values()) or 1.0
    cell, pad, title = 22, 46, 40
    panel_w = cell * len(freqs) + pad + 10
    width, height = panel_w * len(angles) + 20, title + cell * len(amps) + 34

    def colour(v):  # white (no slip) to dark blue (the largest)
        x = max(0.0, min(1.0, v / top))
        return f"rgb({round(255 - 225 * x)},{round(255 - 190 * x)},{round(255 - 80 * x)})"

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" '
           f'font-size="10">',
           f'<text x="10" y="18" font-size="13">Feeder tray sweep: the box\'s final slip on the tray (mm, white 0 to '
           f'dark {top:.3g}) against frequency (Hz, x) and amplitude (mm, y), per tray angle</text>']
    for i, angle in enumerate(angles):
        x0, y0 = 10 + i * panel_w + pad, title
        out.append(f'<text x="{x0}" y="{y0 - 6}">angle {angle} deg</text>')
        for r, a in enumerate(reversed(amps)):
            out.append(f'<text x="{x0 - 4}" y="{y0 + r * cell + 15}" text-anchor="end">{a:g}</text>')
            for c, f in enumerate(freqs):
                v = slip[(f, a, angle)]
                out.append(f'<rect x="{x0 + c * cell}" y="{y0 + r * cell}" width="{cell}" height="{cell}" '
                           f'fill="{colour(v)}"><title>{f} Hz, {a:g} mm, {angle} deg: {v:.4g} mm</title></rect>')
        for c, f in enumerate(freqs):
            out.append(f'<text x="{x0 + c * cell + cell / 2}" y="{y0 + len(amps) * cell + 12}" '
                       f'text-anchor="middle">{f}</text>')
    out.append(f'<text x="{width / 2}" y="{height - 6}" text-anchor="middle">frequency (Hz)</text>')
    mid = title + cell * len(amps) / 2
    out.append(f'<text x="14" y="{mid}" text-anchor="middle" transform="rotate(-90 14 {mid})">amplitude (mm)</text>')
    out.append("</svg>\n")
    pathlib.Path(path).write_text("\n".join(out))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=os.cpu_count(), help="LocalCluster workers (default: cores)")
    parser.add_argument("--scheduler", help="the address of a running Dask scheduler instead of a LocalCluster")
    parser.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    parser.add_argument("--out", default="sweep-out", help="folder for sweep.csv and slip.svg")
    parser.add_argument("--print-overrides", action="store_true", help="print each variant's --set options and stop")
    args = parser.parse_args()
    cases = variants()
    if args.print_overrides:
        for _, overrides in cases:
            print(" ".join(set_options(overrides)))
        return
    start = time.perf_counter()
    if args.serial:
        results = run_serial(cases)
        ready = start
    else:
        from dask.distributed import Client

        with (Client(args.scheduler) if args.scheduler else local_client(args.workers)) as client:
            ready = time.perf_counter()  # the cluster is up: what follows is the sweep itself
            results = run_dask(cases, client)
    end = time.perf_counter()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "sweep.csv", cases, results)
    write_svg(out / "slip.svg", cases, results)
    where = "serial" if args.serial else (args.scheduler or f"LocalCluster of {args.workers} workers")
    startup = "" if args.serial else f"; {end - start:.2f} s with starting the cluster"
    print(f"{len(cases)} variants in {end - ready:.2f} s ({where}{startup}): {out / 'sweep.csv'}, {out / 'slip.svg'}")


if __name__ == "__main__":
    main()
