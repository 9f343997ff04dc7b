"""The `tether` module in the stock lua5.4 interpreter: `require "tether"`
with LUA_CPATH naming the built tether.so gives the API of `tether run`.

module_check.lua checks the API from inside; this compares its results with
the executable's, and checks where the module found its files.
"""
import json
import os
import subprocess
import unittest

TETHER = os.environ["TETHER_EXE"]
MODULE = os.environ["TETHER_LUA_MODULE"]
LUA = os.environ["LUA_INTERPRETER"]
HERE = os.path.dirname(os.path.abspath(__file__))
PREFIX = os.path.normpath(os.path.join(os.path.dirname(MODULE), "..", "..", ".."))


def lua(script, **env):
    env = dict(os.environ, LUA_CPATH=os.path.join(os.path.dirname(MODULE), "?.so") + ";;", **env)
    return subprocess.run([LUA, script], env=env, capture_output=True, text=True)


class StockInterpreter(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        run = lua(os.path.join(HERE, "module_check.lua"), TETHER_PLUGIN_PATH=os.environ["TETHER_TEST_PLUGIN_DIR"])
        if run.returncode != 0:
            raise AssertionError("module_check.lua failed:\n" + run.stdout + run.stderr)
        cls.out = {line.split(" ", 1)[0]: line.split(" ", 1)[1] for line in run.stdout.splitlines()}

    def test_a_scene_gives_the_same_numbers_as_tether_run(self):
        run = subprocess.run([TETHER, "run", "scripts/rope.lua", "--set", "links=30", "--set", "damping=0.01",
                              "--steps", "400", "--json"], capture_output=True, text=True, check=True)
        s = json.loads(run.stdout)
        expected = "%.9g %.9g %.9g %.9g %d" % (s["kinetic_energy"], s["potential_energy"], s["max_stretch"],
                                                s["rms_stretch"], s["particles"])
        self.assertEqual(self.out["stats"], expected)  # the same code: bit for bit

    def test_plugins_and_scene_library_are_found_relative_to_the_module(self):
        plugin_dirs = self.out["looked_in"].split(" ")
        self.assertEqual(plugin_dirs, [os.environ["TETHER_TEST_PLUGIN_DIR"], os.path.join(PREFIX, "lib", "tether", "plugins")])
        self.assertEqual(self.out["cloth"], os.path.join(PREFIX, "share", "tether", "scripts", "lib", "cloth.lua"))

    def test_version_matches_the_project(self):
        with open("CMakeLists.txt") as f:
            self.assertIn("project(Tether VERSION %s " % self.out["version"], f.read())


class NotSandboxed(unittest.TestCase):
    def test_the_stock_interpreter_keeps_its_whole_standard_library(self):
        # The sandbox is the tether command's; lua5.4 is the user's own interpreter.
        script = ('local tether = require "tether"\n'
                  'assert(os.execute("true") and io.popen and package.loadlib and debug.getinfo(1))\n'
                  'assert(load(string.dump(function() return 1 end))() == 1)\n'
                  'local w = tether.world {}\nw:particle { pos = { 0, 0, 0 } }\nw:step(2)\nprint("whole")\n')
        env = dict(os.environ, LUA_CPATH=os.path.join(os.path.dirname(MODULE), "?.so") + ";;")
        run = subprocess.run([LUA, "-e", script], env=env, capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertEqual(run.stdout, "whole\n")


class ModuleErrors(unittest.TestCase):
    def test_a_script_error_is_reported_by_lua_not_a_crash(self):
        script = os.path.join(os.environ.get("TMPDIR", "/tmp"), "tether_module_error_%d.lua" % os.getpid())
        with open(script, "w") as f:
            f.write('local tether = require "tether"\nlocal w = tether.world { dt = -1 }\n')
        try:
            run = lua(script)
        finally:
            os.remove(script)
        self.assertEqual(run.returncode, 1)  # lua5.4's status for an error, not a signal
        self.assertIn(":2: tether.world: parameter 'dt' = -1: must be in", run.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
