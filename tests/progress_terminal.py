"""Progress on standard error (scriptmotion(1) PROGRESS), under a pseudo-terminal made with
Python's pty: shown with --progress, absent with --no-progress and when standard error is not a
terminal, never in the data (the bytes written are the same with and without it), and cleared
at the end on a terminal, ended with a newline elsewhere.

usage: progress_terminal.py SCRIPTMOTION SOURCE_DIR"""

import os
import pty
import subprocess
import sys
import tempfile
import threading
import time

CLI, ROOT = sys.argv[1], sys.argv[2]
SPEC = os.path.join(ROOT, "specs", "examples", "02_simple_ease_in_out.yaml")
SCENE = os.path.join(ROOT, "specs", "scenes", "02_turntable_slider.yaml")
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def under_terminal(args, rows_too=False):
    """Runs the CLI with standard error (and with rows_too standard output) on a pseudo-terminal:
    (what the terminal received, the standard output when it is not the terminal, seconds)."""
    master, slave = pty.openpty()
    received = bytearray()

    def read():
        while True:
            try:
                chunk = os.read(master, 65536)
            except OSError:  # EIO: every writer has closed the terminal
                return
            if not chunk:
                return
            received.extend(chunk)

    reader = threading.Thread(target=read)
    reader.start()
    start = time.monotonic()
    result = subprocess.run([CLI, *args], stdout=slave if rows_too else subprocess.PIPE,
                            stderr=slave)
    seconds = time.monotonic() - start
    os.close(slave)
    reader.join()
    os.close(master)
    assert result.returncode == 0, (args, bytes(received))
    return bytes(received), result.stdout, seconds


def plain(args):
    result = subprocess.run([CLI, *args], capture_output=True)
    assert result.returncode == 0, (args, result.stderr)
    return result.stdout, result.stderr


def shown_and_cleared(text, what):
    """A line drawn in place and cleared with spaces, nothing else."""
    lines = text.split(b"\r")
    drawn = [line for line in lines if line.strip()]
    check(text.startswith(b"\r") and len(drawn) >= 1 and all(l.startswith(b"scriptmotion: " + what) for l in drawn),
          f"{what.decode()}progress drawn in place ({len(drawn)} updates)")
    check(text.endswith(b"\r") and not lines[-2].strip() and b"\n" not in text,
          f"{what.decode()}the line cleared at the end, no newline")


with tempfile.TemporaryDirectory() as work:
    data = lambda name: os.path.join(work, name)
    many = ["--samples", "300000"]

    # eval to a file, forced: the line on the terminal, the same bytes as without it.
    text, _, _ = under_terminal(["eval", SPEC, *many, "-o", data("with.csv"), "--progress"])
    shown_and_cleared(text, b"eval: ")
    check(b"times (" in text and b"%)" in text and b"left" in text, "eval: done, rate and time left")
    plain(["eval", SPEC, *many, "-o", data("without.csv"), "--no-progress"])
    check(open(data("with.csv"), "rb").read() == open(data("without.csv"), "rb").read(), "eval: the same bytes")

    # eval to standard output (a pipe) with standard error a terminal: rows only on stdout.
    text, rows, _ = under_terminal(["eval", SPEC, *many, "--progress"])
    check(rows == open(data("without.csv"), "rb").read(), "eval to a pipe: the same bytes on standard output")
    check(b"scriptmotion: eval" in text, "eval to a pipe: progress on the terminal")

    # --no-progress on a terminal: nothing at all, however long the work.
    text, _, _ = under_terminal(["eval", SPEC, "--samples", "3000000", "-o", data("no.csv"), "--no-progress"])
    check(text == b"", "--no-progress: nothing on the terminal")

    # Standard error not a terminal: nothing, however long the work.
    _, err = plain(["eval", SPEC, "--samples", "3000000", "-o", data("pipe.csv")])
    check(err == b"", "standard error a pipe: no progress")

    # A terminal and no option: shown only once the work has run for a second; short work
    # shows nothing.
    text, _, _ = under_terminal(["eval", SPEC, "--samples", "100", "-o", data("short.csv")])
    check(text == b"", "short work on a terminal: nothing")
    text, _, seconds = under_terminal(["eval", SPEC, "--samples", "3000000", "-o", data("long.csv")])
    if seconds > 1.5:
        shown_and_cleared(text, b"eval: ")
    else:
        print(f"note: the long eval took {seconds:.2f} s, too short to expect a line")

    # Rows written to standard output that is the terminal: no line among them (a run long
    # enough that the line would have been drawn).
    text, _, seconds = under_terminal(["eval", SPEC, "--samples", "1500000", "--columns", "t"], rows_too=True)
    if seconds > 1.5:
        check(b"scriptmotion: eval" not in text and text.count(b"\n") == 1500001, "rows on the terminal: no line among them")
    else:
        print(f"note: the eval to the terminal took {seconds:.2f} s, too short to tell")

    # Forced into a pipe: updates end with a newline, not cleared with spaces.
    _, err = plain(["eval", SPEC, *many, "-o", data("forced.csv"), "--progress"])
    check(err.startswith(b"\rscriptmotion: eval: ") and err.endswith(b"\n") and err.count(b"\n") == 1,
          "--progress into a pipe: ended with one newline")

    # The planners and info.
    text, _, _ = under_terminal(["eval", SCENE, "--format", "usda", "--tolerance", "1e-5", "-o", data("a.usda"),
                                 "--progress"])
    shown_and_cleared(text, b"building the USD stage: ")
    plain(["eval", SCENE, "--format", "usda", "--tolerance", "1e-5", "-o", data("b.usda"), "--no-progress"])
    check(open(data("a.usda"), "rb").read() == open(data("b.usda"), "rb").read(), "usda: the same bytes")
    text, _, _ = under_terminal(["eval", SPEC, "--format", "glb", "--tolerance", "1e-6", "-o", data("a.glb"),
                                 "--progress"])
    shown_and_cleared(text, b"planning glTF keys: ")
    text, report, _ = under_terminal(["info", SCENE, "--progress"])
    shown_and_cleared(text, b"info: ")
    check(report == plain(["info", SCENE])[0], "info: the same report")

if failures:
    sys.exit(f"{len(failures)} failed")
