"""A scene opens only the plugins it names, whatever else the plugin
directories hold: a pendulum opens verlet and stick; adding a far-away plane
opens plane too; and a plugin directory with every built-in plugin costs the
cloth no more than one holding just the two it uses."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

TETHER = os.environ["TETHER_EXE"]
BUILTIN = os.path.normpath(os.path.join(os.path.dirname(TETHER), "..", "lib", "tether", "plugins"))


def run(scene, *args, env=None):
    out = subprocess.run([TETHER, "run", scene, "--json", *args], capture_output=True, text=True, env=env, check=True)
    return json.loads(out.stdout)


class LazyPlugins(unittest.TestCase):
    def test_a_scene_opens_only_its_plugins(self):
        self.assertEqual(run("scripts/pendulum.lua", "--steps", "10")["plugins_loaded"], ["stick", "verlet"])
        self.assertEqual(run("scripts/demo.lua", "--steps", "1", "--set", "quiet=true")["plugins_loaded"],
                         ["plane", "stick", "verlet"])

    def test_the_other_plugins_on_the_path_change_nothing(self):
        # A directory holding only verlet and stick, searched first: the same
        # scene gives the same state, bit for bit, as with every plugin there.
        with tempfile.TemporaryDirectory() as only:
            for name in ("verlet", "stick"):
                for ext in (".so", ".kinds"):
                    shutil.copy(os.path.join(BUILTIN, name + ext), only)
            env = dict(os.environ, TETHER_PLUGIN_PATH=only)
            few = run("scripts/cloth.lua", "--steps", "60", env=env)
            every = run("scripts/cloth.lua", "--steps", "60")
            self.assertEqual(few["plugins_loaded"], ["stick", "verlet"])
            self.assertEqual(few["rms_stretch"], every["rms_stretch"])
            self.assertEqual(few["kinetic_energy"], every["kinetic_energy"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
