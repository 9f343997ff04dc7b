"""The plugin author's round trip, end to end: install this build into a
fresh prefix, build plugins/examples/spring against that prefix alone, run
its scene tests with the installed `tether`, load it from a scene through
TETHER_PLUGIN_PATH and check what it does, from the executable and from the
installed Lua module.

Steps run in order (each test builds on the one before), in
TETHER_WORK_DIR, which is left behind for a look after a failure.
"""
import csv
import json
import os
import shutil
import subprocess
import unittest

CMAKE = os.environ["CMAKE_COMMAND"]
CTEST = os.environ["CTEST_COMMAND"]
LUA = os.environ["LUA_INTERPRETER"]
SOURCE = os.getcwd()
BUILD = os.environ["TETHER_BUILD_DIR"]
WORK = os.environ["TETHER_WORK_DIR"]
PREFIX = os.path.join(WORK, "prefix")
EXAMPLE = os.path.join(SOURCE, "plugins", "examples", "spring")
EXAMPLE_BUILD = os.path.join(WORK, "spring-build")
SPRING_DIR = os.path.join(EXAMPLE_BUILD, "lib", "tether", "plugins")
INSTALLED_TETHER = os.path.join(PREFIX, "bin", "tether")
G = 9.81


def run(args, cwd=None, **env):
    result = subprocess.run(args, cwd=cwd, env=dict(os.environ, **env), capture_output=True, text=True)
    return result


def must(args, cwd=None, **env):
    result = run(args, cwd, **env)
    if result.returncode != 0:
        raise AssertionError("%s failed (%d):\n%s%s" % (" ".join(args), result.returncode, result.stdout, result.stderr))
    return result


class RoundTrip(unittest.TestCase):
    def test_1_install_lays_out_the_prefix(self):
        shutil.rmtree(WORK, ignore_errors=True)
        must([CMAKE, "--install", BUILD, "--prefix", PREFIX])
        for path in ["bin/tether", "include/tether/plugin.h", "lib/lua/5.4/tether.so",
                     "lib/tether/plugins/stick.so", "lib/tether/plugins/stick.kinds",
                     "share/tether/scripts/lib/cloth.lua", "share/tether/scripts/demo.lua",
                     "lib/cmake/Tether/TetherConfig.cmake", "lib/cmake/Tether/TetherConfigVersion.cmake",
                     "lib/cmake/Tether/TetherTargets.cmake", "lib/cmake/Tether/TetherPlugin.cmake",
                     "lib/cmake/Tether/TetherSceneTests.cmake"]:
            self.assertTrue(os.path.isfile(os.path.join(PREFIX, path)), path)
        # The package names nothing of this source or build tree.
        package = os.path.join(PREFIX, "lib", "cmake", "Tether")
        for name in os.listdir(package):
            with open(os.path.join(package, name)) as f:
                text = f.read()
            self.assertNotIn(SOURCE, text, name)
            self.assertNotIn(BUILD, text, name)

    def test_2_the_example_builds_against_the_prefix_alone(self):
        must([CMAKE, "-S", EXAMPLE, "-B", EXAMPLE_BUILD, "-DCMAKE_PREFIX_PATH=" + PREFIX,
              "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF", "-DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF"])
        with open(os.path.join(EXAMPLE_BUILD, "CMakeCache.txt")) as f:
            self.assertIn("Tether_DIR:PATH=" + os.path.join(PREFIX, "lib", "cmake", "Tether") + "\n", f.read())
        must([CMAKE, "--build", EXAMPLE_BUILD, "-j2"])
        self.assertTrue(os.path.isfile(os.path.join(SPRING_DIR, "spring.so")))
        with open(os.path.join(SPRING_DIR, "spring.kinds")) as f:
            self.assertEqual(f.read(), "spring\n")

    def test_3_its_scene_tests_run_under_ctest_with_the_installed_tether(self):
        listing = json.loads(must([CTEST, "--test-dir", EXAMPLE_BUILD, "--show-only=json-v1"]).stdout)
        self.assertEqual([t["name"] for t in listing["tests"]], ["spring/spring_test.lua"])
        self.assertEqual(listing["tests"][0]["command"][0], INSTALLED_TETHER)
        out = must([CTEST, "--test-dir", EXAMPLE_BUILD, "--output-on-failure", "-V"]).stdout
        self.assertRegex(out, r"\b[1-9]\d* passed, 0 failed")

    def test_4_a_scene_loads_it_through_TETHER_PLUGIN_PATH(self):
        scene = ["run", "scenes/spring.lua", "--set", "mass=2", "--set", "k=100", "--set", "damping=0.02",
                 "--steps", "1500", "--json"]
        absent = run([INSTALLED_TETHER] + scene, cwd=EXAMPLE, TETHER_PLUGIN_PATH="")
        self.assertEqual(absent.returncode, 1)
        self.assertIn("unknown kind 'spring'; looked in: " + os.path.join(PREFIX, "lib", "tether", "plugins"),
                      absent.stderr)

        record = os.path.join(WORK, "spring.csv")
        out = must([INSTALLED_TETHER] + scene + ["--record", record, "--record-particles", "2", "--record-every", "100"],
                   cwd=EXAMPLE, TETHER_PLUGIN_PATH=SPRING_DIR).stdout
        self.assertEqual(json.loads(out)["plugins_loaded"], ["spring", "verlet"])
        with open(record) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([int(r["step"]) for r in rows], list(range(0, 1501, 100)))
        # Hooke: 2 kg on 100 N/m hangs 0.1962 m below the 1 m rest length.
        self.assertAlmostEqual(float(rows[-1]["p2_y"]), -1 - 2 * G / 100, delta=1e-5)
        self.assertAlmostEqual(float(rows[0]["p2_y"]), -1, delta=1e-7)

        listing = json.loads(must([INSTALLED_TETHER, "plugins", "--json"], TETHER_PLUGIN_PATH=SPRING_DIR).stdout)
        spring = [p for p in listing["plugins"] if p["name"] == "spring"][0]
        self.assertEqual(spring["library"], os.path.join(SPRING_DIR, "spring.so"))
        self.assertEqual([p["name"] for p in spring["kinds"][0]["params"]], ["a", "b", "rest", "compliance"])

    def test_5_the_installed_lua_module_loads_it_too(self):
        script = ('require "tether"\n'
                  'local w = tether.load("scenes/spring.lua", { mass = 2, k = 100, damping = 0.02 })\n'
                  'w:step(1500)\n'
                  'print(select(2, w:pos(w:particle_at(2))), package.searchpath("rope", package.path))\n')
        out = must([LUA, "-e", script], cwd=EXAMPLE, TETHER_PLUGIN_PATH=SPRING_DIR,
                   LUA_CPATH=os.path.join(PREFIX, "lib", "lua", "5.4", "?.so") + ";;").stdout.split()
        self.assertAlmostEqual(float(out[0]), -1 - 2 * G / 100, delta=1e-5)
        self.assertEqual(out[1], os.path.join(PREFIX, "share", "tether", "scripts", "lib", "rope.lua"))


if __name__ == "__main__":
    unittest.main(verbosity=2, failfast=True)
