#!/usr/bin/python3
"""Bad input to the simulator, planner and relay nodes: each case must exit non-zero with a message
naming the file or key and what was expected. Starts its own ROS master on a free port (no
roslaunch)."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import free_port, ros_env, start_master, stop  # noqa: E402
BOX = os.path.join(HERE, "..", "sensing_two_robots", "target_box.obj")



class NodesRejectBadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.port = free_port()
        cls.env = ros_env(os.environ, cls.port)
        cls.master = start_master(cls.port, cls.env)
        cls.addClassCleanup(stop, cls.master)  # also when the rest of setUpClass fails
        cls.dir = tempfile.mkdtemp(prefix="mapnbv_bad_inputs_")
        shutil.copy(BOX, os.path.join(cls.dir, "box.obj"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def run_sim(self, yaml_text, name):
        path = os.path.join(self.dir, name + ".yaml")
        with open(path, "w") as f:
            f.write(yaml_text)
        p = subprocess.run(["rosrun", "mapnbv_ros", "simulator_node", "__name:=sim_" + name, "_config_file:=" + path],
                           env=self.env, capture_output=True, text=True, timeout=60)
        return p.returncode, p.stdout + p.stderr, path

    def expect_failure(self, yaml_text, name, *fragments):
        code, out, path = self.run_sim(yaml_text, name)
        self.assertNotEqual(code, 0, "simulator accepted bad input %s:\n%s" % (name, out))
        for frag in fragments:
            self.assertIn(frag, out, "message for %s should mention %r:\n%s" % (name, frag, out))
        return out

    def scene(self, mesh="box.obj", camera=""):
        return "scene:\n  target:\n    mesh: %s\ncamera:\n  width: 32\n  height: 24\n%s" % (mesh, camera)

    def test_missing_mesh(self):
        self.expect_failure(self.scene("nope.obj"), "missing_mesh", "nope.obj", "does not exist")

    def test_corrupt_mesh(self):
        with open(os.path.join(self.dir, "corrupt.ply"), "wb") as f:
            f.write(b"ply\nformat binary_little_endian 1.0\nelement vertex 99\nproperty float x\n"
                    b"property float y\nproperty float z\nelement face 9\n"
                    b"property list uchar int vertex_indices\nend_header\n\x01")
        self.expect_failure(self.scene("corrupt.ply"), "corrupt_mesh", "corrupt.ply")

    def test_unknown_format(self):
        with open(os.path.join(self.dir, "mesh.xyzw"), "w") as f:
            f.write("1 2 3\n")
        self.expect_failure(self.scene("mesh.xyzw"), "unknown_format", "mesh.xyzw", "unknown mesh format")

    def test_negative_fov(self):
        self.expect_failure(self.scene(camera="  hfov_deg: -60\n"), "negative_fov", "camera:hfov_deg")

    def test_wrong_type_and_unknown_key(self):
        self.expect_failure(self.scene(camera="  max_range: far\n"), "wrong_type", "camera:max_range", "a number")
        self.expect_failure(self.scene() + "motoin:\n  mode: fly\n", "unknown_key", "motoin", "unknown key")

    def test_missing_config_file(self):
        p = subprocess.run(["rosrun", "mapnbv_ros", "simulator_node", "__name:=sim_no_file",
                            "_config_file:=" + os.path.join(self.dir, "absent.yaml")],
                           env=self.env, capture_output=True, text=True, timeout=60)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("absent.yaml", p.stdout + p.stderr)
        code, out, _ = self.run_sim("", "empty")  # empty YAML: no scene
        self.assertNotEqual(code, 0)
        self.assertIn("scene", out)

    def run_node(self, executable, name, *params):
        p = subprocess.run(["rosrun", "mapnbv_ros", executable, "__name:=" + name] + list(params),
                           env=self.env, capture_output=True, text=True, timeout=60)
        return p.returncode, p.stdout + p.stderr

    def test_planner_parameters(self):
        code, out = self.run_node("planner_node", "planner_typo", "_robot_id:=0", "_tua:=0.9")
        self.assertNotEqual(code, 0, out)
        self.assertIn("tua", out)
        self.assertIn("unknown key", out)
        code, out = self.run_node("planner_node", "planner_no_id")
        self.assertNotEqual(code, 0, out)
        self.assertIn("robot_id", out)
        code, out = self.run_node("planner_node", "planner_lambda", "_robot_id:=1", "_planner/lambda:=1.5")
        self.assertNotEqual(code, 0, out)
        self.assertIn("lambda", out)

    def test_team_key_files(self):
        # A key file that others can read is refused, naming the file and the fix; so is a
        # missing one (a real robot's key is provisioned, never made up) and a malformed one.
        key = os.path.join(self.dir, "team.key")
        with open(key, "w") as f:
            f.write("1 " + "ab" * 32 + "\n")
        os.chmod(key, 0o644)
        code, out = self.run_node("planner_node", "planner_key_mode", "_robot_id:=0", "_security/key_file:=" + key)
        self.assertNotEqual(code, 0, out)
        self.assertIn(key, out)
        self.assertIn("0644", out)
        self.assertIn("chmod 600", out)
        code, out = self.run_node("planner_node", "planner_key_missing", "_robot_id:=0",
                                  "_security/key_file:=" + key + ".absent")
        self.assertNotEqual(code, 0, out)
        self.assertIn("team.key.absent", out)
        self.assertIn("mapnbv_team_key create", out)
        with open(key, "w") as f:
            f.write("1 not-a-key\n")
        os.chmod(key, 0o600)
        code, out = self.run_node("planner_node", "planner_key_bad", "_robot_id:=0", "_security/key_file:=" + key)
        self.assertNotEqual(code, 0, out)
        self.assertIn("line 1", out)
        code, out = self.run_node("planner_node", "planner_no_key", "_robot_id:=0")
        self.assertNotEqual(code, 0, out)
        self.assertIn("key_file", out)

    def test_relay_parameters(self):
        code, out = self.run_node("communication_relay", "relay_loss", "_num_robots:=2", "_loss:=1.5")
        self.assertNotEqual(code, 0, out)
        self.assertIn("loss", out)
        code, out = self.run_node("communication_relay", "relay_channel", "_num_robots:=2", "_channels:=[radio]")
        self.assertNotEqual(code, 0, out)
        self.assertIn("radio", out)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "bad_inputs", NodesRejectBadInput, sysargs=sys.argv)
