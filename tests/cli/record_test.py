"""`tether run --record FILE.csv|FILE.jsonl`: quantities per step, read the
way pandas or gnuplot would, checked against closed forms (free fall under
position Verlet) and against `--json`; and the progress line, which shows
on a terminal only.
"""
import csv
import json
import os
import pty
import subprocess
import tempfile
import unittest

TETHER = os.environ["TETHER_EXE"]
SCENE = os.path.abspath("tests/cli/fixtures/free_fall.lua")
DT, G = 0.02, 9.81


def record(name, *args):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, name)
        run = subprocess.run([TETHER, "run", SCENE, "--record", path, *args], capture_output=True, text=True)
        with open(path) as f:
            text = f.read()
    return run, text


def expected_state(n):
    """Particle 1 dropped, particle 2 (2 kg) thrown at (3, 4, 0) m/s, particle 3 held."""
    fall = G * DT * DT * n * (n + 1) / 2
    p1 = (0.0, 10 - fall, 0.0)
    p2 = (3 * DT * n, 10 + 4 * DT * n - fall, 0.0)
    v1, v2 = (0.0, -G * DT * n), (3.0, 4 - G * DT * n)  # (x_n − x_n−1)/dt
    kinetic = 0.5 * (v1[0] ** 2 + v1[1] ** 2) + 0.5 * 2 * (v2[0] ** 2 + v2[1] ** 2)
    potential = G * (p1[1] + 2 * p2[1])
    return p1, p2, kinetic, potential


class Record(unittest.TestCase):
    def test_csv_rows_follow_free_fall_exactly(self):
        run, text = record("fall.csv", "--steps", "50", "--record-particles", "1-3")
        self.assertEqual(run.returncode, 0, run.stderr)
        rows = list(csv.DictReader(text.splitlines()))
        self.assertEqual(list(rows[0]), ["step", "time", "kinetic_energy", "potential_energy", "energy",
                                         "max_stretch", "rms_stretch", "contacts", "max_penetration",
                                         "p1_x", "p1_y", "p1_z", "p2_x", "p2_y", "p2_z", "p3_x", "p3_y", "p3_z"])
        self.assertEqual([int(r["step"]) for r in rows], list(range(51)))
        for r in rows:
            n = int(r["step"])
            p1, p2, kinetic, potential = expected_state(n)
            self.assertAlmostEqual(float(r["time"]), n * DT, delta=1e-6)
            # Verlet is exact for a parabola but for float rounding: a position
            # near 10 m rounds by up to 4.8e-7 m a step, and the step after
            # carries each rounding on as velocity, so step n may be off by
            # that times n(n+1)/2 (measured: 2e-5 m at step 10). A wrong column
            # or step would be off by decimetres.
            delta = 9.6e-7 * n * (n + 1) / 2 + 1e-6
            for got, want in zip([float(r[c]) for c in ("p1_x", "p1_y", "p1_z", "p2_x", "p2_y", "p2_z")], p1 + p2):
                self.assertAlmostEqual(got, want, delta=delta, msg="step %d" % n)
            self.assertEqual([float(r[c]) for c in ("p3_x", "p3_y", "p3_z")], [1, 2, 3])
            if n > 0:  # step 0's velocity was set by the scene, not by a step
                self.assertAlmostEqual(float(r["kinetic_energy"]), kinetic, delta=1e-3 * max(kinetic, 1))
            self.assertAlmostEqual(float(r["potential_energy"]), potential, delta=3 * G * delta)
            self.assertAlmostEqual(float(r["energy"]), float(r["kinetic_energy"]) + float(r["potential_energy"]),
                                   delta=1e-6 * max(1, abs(float(r["energy"]))))

    def test_every_nth_step_and_the_last_and_jsonl_holds_the_same_numbers(self):
        args = ("--steps", "20", "--record-every", "7", "--record-particles", "2,1")
        _, text = record("fall.csv", *args)
        run, lines = record("fall.jsonl", *args, "--json")
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(text.splitlines())]
        objects = [json.loads(line) for line in lines.splitlines()]
        self.assertEqual([r["step"] for r in rows], [0, 7, 14, 20])
        self.assertEqual(list(objects[0])[-6:], ["p2_x", "p2_y", "p2_z", "p1_x", "p1_y", "p1_z"])
        self.assertEqual(rows, objects)
        summary = json.loads(run.stdout)  # the last row is the state --json reports
        for key in ("kinetic_energy", "potential_energy", "max_stretch", "rms_stretch"):
            self.assertEqual(objects[-1][key], summary[key], key)

    def test_bad_selections_are_refused_before_the_run(self):
        for args, why in [
            (["--record", "out.txt"], "--record out.txt: expected a file name ending in .csv or .jsonl"),
            (["--record", "/nonexistent/dir/out.csv"], "--record /nonexistent/dir/out.csv: cannot write this file"),
            (["--record", "out.csv", "--record-particles", "4"],
             "--record-particles: particle 4 is out of range (the scene has 3 particles)"),
            (["--record", "out.csv", "--record-particles", "0"], "--record-particles 0: '0': expected particle numbers"),
            (["--record", "out.csv", "--record-particles", "3-2"], "'3-2': expected particle numbers"),
            (["--record", "out.csv", "--record-particles", "1,,2"], "'': expected particle numbers"),
            (["--record", "out.csv", "--record-every", "0"], "--record-every 0: expected a whole number >= 1"),
            (["--record-particles", "1"], "--record-particles and --record-every need --record FILE"),
        ]:
            with tempfile.TemporaryDirectory() as tmp:
                run = subprocess.run([TETHER, "run", SCENE, "--steps", "1", *args], cwd=tmp, capture_output=True,
                                     text=True)
            self.assertEqual(run.returncode, 2, args)
            self.assertIn(why, run.stderr)


class Progress(unittest.TestCase):
    def test_a_terminal_gets_a_progress_line_erased_at_the_end(self):
        controller, terminal = pty.openpty()
        child = subprocess.Popen([TETHER, "run", SCENE, "--steps", "300"], stdout=subprocess.PIPE, stderr=terminal)
        os.close(terminal)
        shown = b""
        while True:
            try:
                chunk = os.read(controller, 4096)
            except OSError:  # EIO: the child closed the terminal
                break
            if not chunk:
                break
            shown += chunk
        os.close(controller)
        child.communicate()
        self.assertEqual(child.returncode, 0)
        self.assertIn(b"\rtether run: step 1/300 (0%), ", shown)
        self.assertIn(b" s left\x1b[K", shown)
        self.assertTrue(shown.endswith(b"\r\x1b[K"), shown[-40:])

    def test_a_pipe_gets_none(self):
        run = subprocess.run([TETHER, "run", SCENE, "--steps", "300"], capture_output=True, text=True)
        self.assertEqual(run.returncode, 0)
        self.assertEqual(run.stderr, "")


if __name__ == "__main__":
    unittest.main(verbosity=2)
