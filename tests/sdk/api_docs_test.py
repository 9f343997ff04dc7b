"""The API documentation names the API the module really has: every function
of `tether`, every world method and every scene-test check appears in
docs/lua-api.md and is annotated in docs/tether.d.lua (which must also be
valid Lua), and neither documents functions that do not exist.
"""
import os
import re
import subprocess
import unittest

TETHER = os.environ["TETHER_EXE"]
MODULE = os.environ["TETHER_LUA_MODULE"]
LUA = os.environ["LUA_INTERPRETER"]
LIST_API = """
local tether = require "tether"
local names = {}
for k, v in pairs(tether) do names[#names + 1] = k .. "=" .. type(v) end
for k in pairs(getmetatable(tether.world {}).__index) do names[#names + 1] = "w:" .. k end
table.sort(names)
print(table.concat(names, " "))
"""

with open("docs/tether.d.lua") as f:
    META = f.read()
with open("docs/lua-api.md") as f:
    REFERENCE = f.read()


def module_api():
    env = dict(os.environ, LUA_CPATH=os.path.join(os.path.dirname(MODULE), "?.so") + ";;")
    out = subprocess.run([LUA, "-e", LIST_API], env=env, capture_output=True, text=True, check=True).stdout.split()
    fields = dict(n.split("=") for n in out if "=" in n)
    methods = sorted(n[2:] for n in out if n.startswith("w:"))
    return fields, methods


class ApiDocs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.fields, cls.methods = module_api()

    def test_the_annotation_file_is_valid_lua(self):
        run = subprocess.run([LUA, "-e", 'assert(loadfile("docs/tether.d.lua"))'], capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertTrue(META.startswith("---@meta tether\n"))

    def test_every_module_function_and_field_is_documented(self):
        self.assertEqual(sorted(self.fields), ["args", "camera", "load", "load_obj", "snapshot", "version", "world"])
        annotated = set(re.findall(r"^function tether\.(\w+)\(", META, re.M))
        self.assertEqual(annotated, {k for k, t in self.fields.items() if t == "function"})
        for name, kind in self.fields.items():
            if kind != "function":
                self.assertRegex(META, r"---@field %s " % name)
            self.assertIn("### `tether.%s" % name, REFERENCE)

    def test_every_world_method_is_documented(self):
        self.assertEqual(sorted(re.findall(r"^function World:(\w+)\(", META, re.M)), self.methods)
        documented = sorted(set(re.findall(r"^### `w:(\w+)", REFERENCE, re.M)))
        self.assertEqual(documented, self.methods)

    def test_every_scene_test_check_is_documented(self):
        run = subprocess.run([TETHER, "test", "tests/sdk/fixtures/vocabulary.lua"], capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stdout)
        out = dict(line.split(" ", 1) for line in run.stdout.splitlines() if line.startswith(("expect_", "globals")))
        self.assertEqual(out["globals"], "function function function")
        methods = out["expect_methods"].split()
        self.assertEqual(sorted(re.findall(r"^function Expect:(\w+)\(", META, re.M)), methods)
        for method in methods:
            self.assertIn(":%s(" % method, REFERENCE)
        for name in ("test", "expect", "expect_error"):
            self.assertRegex(META, r"(?m)^function %s\(" % name)
            self.assertIn("`%s(" % name, REFERENCE)


if __name__ == "__main__":
    unittest.main(verbosity=2)
