"""Determinism across processes: the reference cloth stepped the same way
gives a bit-identical final state (the hash of every position and previous
position) in two `tether run` processes, twice over in one process, in the
stock interpreter's module, and on 1, 2 and 3 threads of the coloured
solver. The hash recorded is the first run's, not a stored constant: the
bits depend on the compiler and its flags (-march=native may fuse
multiply-adds), never on the run.
"""
import json
import os
import subprocess
import tempfile
import unittest

TETHER = os.environ["TETHER_EXE"]
MODULE = os.environ["TETHER_LUA_MODULE"]
LUA = os.environ["LUA_INTERPRETER"]
SCENE = ["scripts/cloth.lua", "--set", "n=48", "--steps", "300"]
REPEAT = """
test("the reference cloth, twice in one process", function()
  local hashes = {}
  for k = 1, 2 do
    local w = tether.load("scripts/cloth.lua", { n = 48 })
    w:step(300)
    hashes[k] = w:state_hash()
  end
  print("hashes " .. hashes[1] .. " " .. hashes[2])
end)
"""


def run_hash(*extra, scene=SCENE):
    run = subprocess.run([TETHER, "run", *scene, *extra, "--json"], capture_output=True, text=True, check=True)
    result = json.loads(run.stdout)
    assert not result["has_nan"] and result["diverged"] is None, result
    return result["state_hash"]


class Determinism(unittest.TestCase):
    def test_two_processes_give_the_same_bits(self):
        first = run_hash()
        self.assertRegex(first, "^[0-9a-f]{16}$")
        self.assertEqual(run_hash(), first)

    def test_one_process_twice_gives_the_bits_two_processes_give(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "repeat_test.lua")
            with open(path, "w") as f:
                f.write(REPEAT)
            run = subprocess.run([TETHER, "test", path], capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stdout)
        line = next(l for l in run.stdout.splitlines() if l.startswith("hashes "))
        _, a, b = line.split()
        self.assertEqual(a, b)
        self.assertEqual(a, run_hash())

    def test_the_stock_interpreter_gives_the_same_bits(self):
        env = dict(os.environ, LUA_CPATH=os.path.join(os.path.dirname(MODULE), "?.so") + ";;")
        script = ('local tether = require "tether"\nlocal w = tether.load("scripts/cloth.lua", { n = 48 })\n'
                  'w:step(300)\nprint(w:state_hash())\n')
        run = subprocess.run([LUA, "-e", script], env=env, capture_output=True, text=True, check=True)
        self.assertEqual(run.stdout.strip(), run_hash())

    def test_thread_counts_of_the_coloured_solver_give_the_same_bits(self):
        # 128 x 128: each colour has enough sticks (about 8,000) to be split over threads.
        big = ["scripts/cloth.lua", "--set", "n=128", "--steps", "60", "--solver", "coloured"]
        one = run_hash("--threads", "1", scene=big)
        for threads in ("2", "3"):
            self.assertEqual(run_hash("--threads", threads, scene=big), one, threads)
        self.assertEqual(run_hash("--threads", "1", scene=big), one)


if __name__ == "__main__":
    unittest.main(verbosity=2)
