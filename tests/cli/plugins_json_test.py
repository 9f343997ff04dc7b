"""`tether plugins --json`: the schemas as data, for tools and editors.

Checked against what the built-in plugins declare (README and docs/lua-api.md
describe the same), and against the test plugins the catalog must refuse.
"""
import json
import os
import subprocess
import unittest

TETHER = os.environ["TETHER_EXE"]
TEST_PLUGIN_DIR = os.environ["TETHER_TEST_PLUGIN_DIR"]


def plugins_json(plugin_path=""):
    env = dict(os.environ, TETHER_PLUGIN_PATH=plugin_path)
    run = subprocess.run([TETHER, "plugins", "--json"], env=env, capture_output=True, text=True)
    return run.returncode, json.loads(run.stdout)


def kinds_of(listing):
    return {k["name"]: k for p in listing["plugins"] for k in p["kinds"]}


class BuiltinSchemas(unittest.TestCase):
    def setUp(self):
        self.status, self.listing = plugins_json()
        self.kinds = kinds_of(self.listing)

    def test_lists_the_builtin_directory_and_every_builtin_kind(self):
        self.assertEqual(self.status, 0)
        builtin = os.path.normpath(os.path.join(os.path.dirname(TETHER), "..", "lib", "tether", "plugins"))
        self.assertEqual(self.listing["directories"], [builtin])
        self.assertEqual({n: k["category"] for n, k in self.kinds.items()},
                         {"verlet": "integrator", "xpbd": "integrator", "stick": "constraint",
                          "pin": "constraint", "orthogonal": "constraint", "min_distance": "constraint",
                          "max_distance": "constraint", "distance_range": "constraint",
                          "angle_limit": "constraint", "hinge_limit": "constraint",
                          "box_world": "collider", "plane": "collider", "hull_vertex": "collider"})
        for plugin in self.listing["plugins"]:
            self.assertIsNone(plugin["refused"])
            self.assertEqual(plugin["library"], os.path.join(builtin, plugin["name"] + ".so"))
            self.assertEqual(plugin["manifest"], [k["name"] for k in plugin["kinds"]])

    def test_parameters_carry_type_default_range_and_doc(self):
        stick = {p["name"]: p for p in self.kinds["stick"]["params"]}
        self.assertEqual(list(stick), ["a", "b", "rest", "approx", "compliance", "shake"])
        self.assertEqual((stick["a"]["type"], stick["a"]["required"], stick["a"]["default"]), ("particle", True, None))
        self.assertEqual((stick["rest"]["derived"], stick["rest"]["default"], stick["rest"]["min"]), (True, None, 0))
        self.assertEqual((stick["approx"]["type"], stick["approx"]["default"]), ("bool", False))
        self.assertIsNone(stick["approx"]["min"])
        damping = self.kinds["verlet"]["params"][0]
        self.assertEqual((damping["name"], damping["default"], damping["min"], damping["max"]), ("damping", 0, 0, 1))
        box = {p["name"]: p for p in self.kinds["box_world"]["params"]}
        self.assertEqual(box["min"]["default"], [-10, -10, -10])
        for kind in self.kinds.values():
            self.assertTrue(kind["doc"], kind["name"])
            self.assertGreater(kind["record_size"], 0)
            for p in kind["params"]:
                self.assertTrue(p["doc"], p["name"])


class Refusals(unittest.TestCase):
    def test_refused_plugins_carry_their_path_and_reason(self):
        status, listing = plugins_json(TEST_PLUGIN_DIR)
        self.assertEqual(status, 1)  # some are refused
        by_name = {p["name"]: p for p in listing["plugins"]}
        self.assertIsNone(by_name["good"]["refused"])
        self.assertEqual([k["name"] for k in by_name["good"]["kinds"]], ["good_kind"])
        expected = {
            "wrong_abi": "ABI version",
            "no_entry": "missing entry point tether_plugin_abi_version",
            "bad_schema": "offset 64 does not fit",
            "mismatch": "but its manifest mismatch.kinds lists",
            "not_a_library": "not a loadable library",
            "missing": "no such file",
        }
        for name, reason in expected.items():
            refused = by_name[name]["refused"]
            self.assertIn(os.path.join(TEST_PLUGIN_DIR, name + ".so"), refused)
            self.assertIn(reason, refused)
            self.assertEqual(by_name[name]["kinds"], [])
        # The built-in directory still follows, behind TETHER_PLUGIN_PATH.
        self.assertEqual(listing["directories"][0], TEST_PLUGIN_DIR)
        self.assertIn("stick", kinds_of(listing))


if __name__ == "__main__":
    unittest.main(verbosity=2)
