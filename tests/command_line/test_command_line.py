#!/usr/bin/python3
"""Command-line conventions of every tool the project ships: the C++ tools and ROS nodes in the
devel space, the Python scripts (package scripts/, models_onnx/, launch_scripts/) and the
launch_scripts/ entry points. Each answers --help and -h with its usage on stdout and exit
status 0, and an unknown option with a message and the usage on stderr and exit status 2."""
import glob
import os
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
DEVEL = os.path.join(REPO, "catkin_ws", "devel", "lib")
# Sourced by the others, not run.
NOT_TOOLS = {"env.sh", "usage.sh"}


def binaries():
    out = []
    for pkg in ("mapnbv_core", "mapnbv_viz", "mapnbv_ros"):
        for p in sorted(glob.glob(os.path.join(DEVEL, pkg, "*"))):
            name = os.path.basename(p)
            if name.startswith("test_") or name.endswith(".py") or not os.access(p, os.X_OK) or os.path.isdir(p):
                continue
            if name == "cmake.lock":
                continue
            out.append([p])
    return out


def python_tools():
    # Package scripts, not the rostest checkers of tests/ (nodes that a test launches).
    paths = [p for p in glob.glob(os.path.join(REPO, "catkin_ws", "src", "*", "scripts", "*.py"))
             if "mapnbv_integration_tests" not in p]
    paths += glob.glob(os.path.join(REPO, "models_onnx", "*.py")) + glob.glob(os.path.join(REPO, "launch_scripts", "*.py"))
    out = []
    for p in sorted(paths):
        with open(p) as f:
            text = f.read()
        if "__main__" in text:  # a tool, not a module
            out.append(["/usr/bin/python3", p])
    return out


def shell_tools():
    return [["bash", p] for p in sorted(glob.glob(os.path.join(REPO, "launch_scripts", "*.sh")))
            if os.path.basename(p) not in NOT_TOOLS]


class CommandLine(unittest.TestCase):
    def run_tool(self, cmd, *args):
        env = dict(os.environ, PATH="/usr/bin:/bin:" + os.environ.get("PATH", ""))
        return subprocess.run(cmd + list(args), capture_output=True, text=True, timeout=300, env=env,
                              stdin=subprocess.DEVNULL)

    def check(self, tools):
        self.assertTrue(tools)
        for cmd in tools:
            name = os.path.basename(cmd[-1])
            with self.subTest(tool=name):
                helps = []
                for flag in ("--help", "-h"):
                    r = self.run_tool(cmd, flag)
                    self.assertEqual(r.returncode, 0, "%s %s: exit %d\n%s%s" % (name, flag, r.returncode, r.stdout, r.stderr))
                    self.assertTrue(r.stdout.strip(), "%s %s printed no usage" % (name, flag))
                    helps.append(r.stdout)
                self.assertEqual(helps[0], helps[1], "%s: --help and -h differ" % name)
                r = self.run_tool(cmd, "--no-such-option-x")
                self.assertEqual(r.returncode, 2, "%s --no-such-option-x: exit %d\n%s%s" % (name, r.returncode, r.stdout, r.stderr))
                # The usage comes with the error: the tool's own, or that of the tool it hands its
                # options to (benchmark.sh -> mapnbv_evaluate); argparse may first name a missing
                # required argument.
                first = next(line for line in helps[0].splitlines() if line.strip())
                self.assertTrue(first.strip()[:40] in r.stderr or "usage" in r.stderr.lower(),
                                "%s: the usage is not with the error:\n%s" % (name, r.stderr))
                self.assertTrue("no-such-option-x" in r.stderr or "required" in r.stderr,
                                "%s: the error says neither what was wrong nor what is missing:\n%s" % (name, r.stderr))

    def test_binaries_and_nodes(self):
        tools = binaries()
        names = {os.path.basename(t[0]) for t in tools}
        for expected in ("mapnbv_run_mission", "mapnbv_evaluate", "mapnbv_evaluate_completion", "mapnbv_render_trace",
                         "mission_monitor", "simulator_node", "communication_relay"):
            self.assertIn(expected, names, "build the workspace first")
        self.check(tools)

    def test_python_tools(self):
        self.check(python_tools())

    def test_launch_scripts(self):
        self.check(shell_tools())


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "command_line", CommandLine, sysargs=sys.argv)
