"""A scene that fails — a wrong value, a missing file, a stale handle, a
scene that diverges — makes `tether run` exit with status 1 and the
message (file, line, what was wrong) on stderr, never by a signal, and
bad usage with status 2. Each scene is written to a fresh directory.
"""
import os
import subprocess
import tempfile
import unittest

TETHER = os.environ["TETHER_EXE"]
WORLD = "local w = tether.world {}\nlocal p = w:particle { pos = { 0, 0, 0 } }\n"

# (name, scene, text stderr must hold); "scene.lua:N:" means the line of the
# bad call; SELF in a scene is its own path.
FAILING = [
    ("wrong type", 'tether.world { dt = "fast" }\n', "scene.lua:1: tether.world: parameter 'dt' = \"fast\": expected a number"),
    ("NaN", "local w = tether.world {}\nw:particle { pos = { 0 / 0, 0, 0 } }\n",
     "scene.lua:2: w:particle: parameter 'pos' = {nan, 0, 0}: component x is not finite"),
    ("infinity", WORLD + "w:set_vel(p, math.huge, 0, 0)\n", "scene.lua:3: w:set_vel: x = inf: must be finite"),
    ("too large for float", WORLD + "w:set_pos(p, 0, 1e300, 0)\n", "scene.lua:3: w:set_pos: y = 1e+300: must be in"),
    ("negative mass", "local w = tether.world {}\nw:particle { pos = { 0, 0, 0 }, mass = -1 }\n",
     "scene.lua:2: w:particle: parameter 'mass' = -1: must be in [0, 1e+30]"),
    ("unknown key", "local w = tether.world { gravty = { 0, -1, 0 } }\n",
     "scene.lua:1: tether.world: parameter 'gravty' = {0, -1, 0}: unknown parameter (known: gravity, dt,"),
    ("unknown kind", WORLD + 'w:add("spring", { a = p })\n', "scene.lua:3: w:add: unknown kind 'spring'"),
    ("foreign handle", WORLD + "local v = tether.world {}\nv:pos(p)\n",
     "scene.lua:4: w:pos: particle #1 belongs to world"),
    ("stale handle", WORLD + "getmetatable(w).__gc(w)\nw:step()\n",
     "scene.lua:4: calling 'step' on bad self (the world is closed: its __gc has run)"),
    ("closed scene world", WORLD + "getmetatable(w).__gc(w)\nreturn w\n", "scene.lua: the scene closed its world"),
    ("missing file", 'tether.load("no/such/scene.lua")\n',
     "scene.lua:1: tether.load: cannot open no/such/scene.lua"),
    ("missing module", 'require "no_such_module"\n', "scene.lua:1: module 'no_such_module' not found"),
    ("syntax error", "local w = tether.world {\n", "scene.lua:2: unexpected symbol near <eof>"),
    ("no world", "return 42\n", "scene.lua: the scene created no world (call tether.world{...})"),
    ("error object", "error({})\n", "error object is not a string"),
    ("table containing itself", "local t = {}\nt[1] = t\nlocal w = tether.world {}\nw:particle { pos = t }\n",
     "scene.lua:4: w:particle: parameter 'pos' = {{{...}}}: component x is not a number"),
    ("loads itself", 'tether.load("SELF")\n', "scenes load each other more than 64 deep"),
    ("Lua stack overflow", "local function f() return 1 + f() end\nf()\n", "stack overflow"),
    ("bytecode", None, "attempt to load a binary chunk (mode is 't')"),
    ("exploding scene", 'local w = tether.load("scripts/cloth.lua", { n = 64, iterations = 1 })\nreturn w\n',
     "scene.lua: diverged at step"),
    ("start out of range", WORLD + "w:set_vel(p, 1e30, 0, 0)\n",
     "scene.lua: diverged at step 0: positions out of range"),
]


class BadScenes(unittest.TestCase):
    def run_scene(self, body, *args):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "scene.lua")
            if body is None:  # a compiled chunk in place of a scene's source
                subprocess.run(["luac5.4" if os.path.exists("/usr/bin/luac5.4") else "luac", "-o", path, "-"],
                               input=WORLD + "return w\n", text=True, check=True)
            else:
                with open(path, "w") as f:
                    f.write(body.replace("SELF", path))
            return subprocess.run([TETHER, "run", path, "--steps", "600", *args],
                                  cwd=os.getcwd(), capture_output=True, text=True, timeout=120)

    def test_each_failing_scene_exits_1_with_its_message(self):
        for name, body, text in FAILING:
            with self.subTest(name):
                run = self.run_scene(body)
                self.assertGreaterEqual(run.returncode, 0, "%s: killed by signal %d" % (name, -run.returncode))
                self.assertEqual(run.returncode, 1, "%s:\n%s%s" % (name, run.stdout, run.stderr))
                self.assertIn("tether run: ", run.stderr)
                self.assertIn(text, run.stderr)

    def test_mass_zero_is_immovable_not_an_error(self):
        run = self.run_scene("local w = tether.world {}\nlocal p = w:particle { pos = { 0, 1, 0 }, mass = 0 }\n"
                             "w:step(10)\nassert(select(2, w:pos(p)) == 1)\nreturn w\n", "--json")
        self.assertEqual(run.returncode, 0, run.stderr)

    def test_bad_usage_exits_2(self):
        for args, text in [(["--set", "nokey"], "--set nokey: expected key=value"),
                           (["--steps", "-1"], "--steps -1: expected a whole number >= 0"),
                           (["--nope"], "unknown option --nope")]:
            with self.subTest(args):
                run = self.run_scene(WORLD, *args)
                self.assertEqual(run.returncode, 2, run.stderr)
                self.assertIn(text, run.stderr)
        run = subprocess.run([TETHER, "run", "no/such/scene.lua"], capture_output=True, text=True)
        self.assertEqual(run.returncode, 1)
        self.assertIn("cannot open no/such/scene.lua", run.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
