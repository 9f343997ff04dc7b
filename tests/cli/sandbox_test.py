"""The sandbox and the limits, from outside: `tether run`, `tether test` and
`tether bench` on scenes that write files, run programs, loop forever or
eat memory. Each must end by itself with exit status 1 and a message saying
what was refused or which limit was reached, never hang and never die by a
signal. Scripts are written into a fresh directory, which is also the
working directory: the one a sandboxed script may write below.
"""
import os
import subprocess
import tempfile
import time
import unittest

TETHER = os.environ["TETHER_EXE"]
WORLD = "local w = tether.world {}\nw:particle { pos = { 0, 0, 0 } }\n"


class Scene(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = os.path.realpath(self.tmp.name)
        self.elsewhere = tempfile.TemporaryDirectory()
        self.other = os.path.realpath(self.elsewhere.name)

    def tearDown(self):
        self.tmp.cleanup()
        self.elsewhere.cleanup()

    def run_scene(self, body, *args, command="run", name="scene.lua", limit=60):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(body)
        start = time.monotonic()
        run = subprocess.run([TETHER, command, path, *args], cwd=self.dir, capture_output=True, text=True,
                             timeout=limit)
        run.seconds = time.monotonic() - start
        self.assertGreaterEqual(run.returncode, 0, "ended by signal %d:\n%s" % (-run.returncode, run.stderr))
        return run

    def assert_fails_with(self, run, text):
        self.assertEqual(run.returncode, 1, run.stdout + run.stderr)
        self.assertIn(text, run.stdout + run.stderr)


class Writing(Scene):
    def test_writing_below_the_working_directory_is_allowed(self):
        run = self.run_scene('local f = assert(io.open("sub/out.txt", "w"))\nf:write("hi")\nf:close()\n' + WORLD
                             .replace("local w", "os.remove('sub/none.txt')\nlocal w"), "--steps", "1")
        self.assertFalse(os.path.exists(os.path.join(self.dir, "sub", "out.txt")))  # no "sub" directory: open failed
        os.mkdir(os.path.join(self.dir, "sub"))
        run = self.run_scene('local f = assert(io.open("sub/out.txt", "w"))\nf:write("hi")\nf:close()\n' + WORLD,
                             "--steps", "1")
        self.assertEqual(run.returncode, 0, run.stderr)
        with open(os.path.join(self.dir, "sub", "out.txt")) as f:
            self.assertEqual(f.read(), "hi")

    def test_writing_elsewhere_is_refused_unless_allowed(self):
        target = os.path.join(self.other, "out.txt")
        body = 'local f = assert(io.open(%r, "w"))\nf:write("hi")\nf:close()\n' % target + WORLD
        run = self.run_scene(body, "--steps", "1")
        self.assert_fails_with(run, "scene.lua:1: io.open: writing '%s' is refused: scripts may write only below %s"
                               % (target, self.dir))
        self.assertFalse(os.path.exists(target))
        run = self.run_scene(body, "--steps", "1", "--allow-write", self.other)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertTrue(os.path.exists(target))

    def test_a_link_out_of_the_working_directory_leads_out_of_it(self):
        os.symlink(self.other, os.path.join(self.dir, "link"))
        run = self.run_scene('io.open("link/out.txt", "w")\n' + WORLD, "--steps", "1")
        self.assert_fails_with(run, "io.open: writing 'link/out.txt' is refused")
        self.assertFalse(os.path.exists(os.path.join(self.other, "out.txt")))

    def test_unsafe_lifts_it_all(self):
        target = os.path.join(self.other, "out.txt")
        body = ('assert(os.execute("true"))\nassert(debug.getinfo(1).currentline == 2)\n'
                'assert(io.open(%r, "w")):close()\n' % target) + WORLD
        self.assert_fails_with(self.run_scene(body, "--steps", "1"), "os.execute is not available to scene scripts")
        run = self.run_scene(body, "--steps", "1", "--unsafe")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertTrue(os.path.exists(target))

    def test_tether_test_and_bench_are_sandboxed_too(self):
        run = self.run_scene('test("runs a program", function() os.execute("true") end)\n', command="test",
                             name="prog_test.lua")
        self.assert_fails_with(run, "os.execute is not available to scene scripts")
        os.mkdir(os.path.join(self.dir, "problems"))
        with open(os.path.join(self.dir, "problems", "p.lua"), "w") as f:
            f.write('io.popen("true")\n')
        run = subprocess.run([TETHER, "bench", "--problems", "problems", "--out", "out"], cwd=self.dir,
                             capture_output=True, text=True, timeout=60)
        self.assert_fails_with(run, "io.popen is not available to scene scripts")


class Limits(Scene):
    def assert_timed_out(self, run, most_seconds):
        self.assert_fails_with(run, "timeout: the script ran longer than its limit of 1 s (--timeout)")
        self.assertLess(run.seconds, most_seconds)

    def test_an_endless_loop_stops_at_the_timeout(self):
        self.assert_timed_out(self.run_scene("while true do end\n", "--timeout", "1"), 5)

    def test_catching_the_timeout_does_not_keep_a_script_going(self):
        body = "while true do pcall(function() while true do end end) end\n"
        self.assert_timed_out(self.run_scene(body, "--timeout", "1"), 5)
        body = "local co = coroutine.wrap(function() while true do end end)\nwhile true do pcall(co) end\n"
        self.assert_timed_out(self.run_scene(body, "--timeout", "1"), 5)

    def test_endless_steps_stop_at_the_timeout(self):
        self.assert_timed_out(self.run_scene(WORLD + "w:step(1e12)\n", "--timeout", "1"), 5)
        run = self.run_scene(WORLD, "--timeout", "1", "--steps", "1000000000000")
        self.assert_timed_out(run, 5)
        self.assertIn("scene.lua: timeout", run.stderr)

    def test_c_code_past_the_timeout_ends_the_process_with_the_message(self):
        # A pattern match that backtracks for ages runs in C, out of the hook's reach.
        body = 'string.rep("a", 100000):find(string.rep(".-", 12) .. "b")\n'
        run = self.run_scene(body, "--timeout", "1")
        self.assert_fails_with(run, "timeout: the script ran longer than its limit of 1 s (--timeout); stuck in C code")
        self.assertLess(run.seconds, 15)

    def test_a_memory_hog_stops_at_the_cap(self):
        run = self.run_scene("local t = {}\nfor i = 1, 1e9 do t[i] = i end\n", "--max-memory", "16")
        self.assert_fails_with(run, "not enough memory (the script reached its limit of 16 MB, --max-memory)")
        run = self.run_scene('local s = string.rep("x", 1 << 30)\n', "--max-memory", "64")
        self.assert_fails_with(run, "not enough memory (the script reached its limit of 64 MB, --max-memory)")

    def test_tether_test_has_limits_by_default(self):
        run = self.run_scene('test("hogs", function() local s = string.rep("x", 1 << 30) end)\n'
                             'test("still runs", function() expect(1):eq(1) end)\n', command="test", name="hog_test.lua")
        self.assert_fails_with(run, "not enough memory (the script reached its limit of 1024 MB, --max-memory)")
        self.assertIn("1 passed, 1 failed", run.stdout)
        run = self.run_scene('test("loops", function() while true do end end)\n', "--timeout", "1", command="test",
                             name="loop_test.lua")
        self.assert_timed_out(run, 5)

    def test_bad_limits_are_refused(self):
        for args in (["--timeout", "-1"], ["--timeout", "soon"], ["--max-memory", "1.5"]):
            run = self.run_scene(WORLD, *args)
            self.assertEqual(run.returncode, 2, args)
            self.assertIn(args[0] + " " + args[1] + ": expected", run.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
