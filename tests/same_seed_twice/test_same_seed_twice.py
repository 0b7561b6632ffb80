#!/usr/bin/python3
"""The same seed gives the same mission twice: two runs of the full ROS pipeline (simulator,
relay, per-robot perception, prediction and planner nodelets, mission monitor) on a small scene
must choose the same views in the same rounds (same status, gain and path length per robot and
round), and so must a third run while every core is kept busy by a background load: a loaded
machine must not change a mission (no planner wall-clock timeout may fire: they are counted in
planner_status and metrics.csv; the missions use the project's config with waits long enough
for any machine, as this mission has no faults to notice). Each run gets its own ROS master on
a free port."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import REPO, run_ros_mission, stop  # noqa: E402
SCENE = os.path.join(HERE, "..", "mission_two_robots", "scene.yaml")



def patient_config(folder):
    """The project's config with waits long enough that no wall-clock timeout fires on a slow or
    loaded machine: this mission has no faults, so a timeout here could only come from load, and
    would change the mission (the default waits are sized to notice faults quickly)."""
    shutil.copytree(os.path.join(REPO, "config"), folder)
    patient = {"planner.yaml": ("claim_timeout", "neighbour_timeout", "neighbour_observation_timeout",
                                "prediction_timeout", "recapture_timeout"),
               "segmentation.yaml": ("tf_timeout",)}  # a frame dropped for late tf is taken again
    for name, keys in patient.items():
        path = os.path.join(folder, name)
        with open(path) as f:
            text = f.read()
        for key in keys:
            text, n = re.subn(r"^%s: *[0-9.]+" % key, "%s: 120.0" % key, text, flags=re.M)
            assert n == 1, "config/%s has no top-level %s" % (name, key)
        with open(path, "w") as f:
            f.write(text)
    return folder


def timeout_table(out_dir):
    """The report's table of timeouts per robot and kind, and the mission's warnings (for a
    failure message: what could have made two runs differ)."""
    try:
        with open(os.path.join(out_dir, "summary.md")) as f:
            lines = f.read().splitlines()
    except OSError:
        lines = ["(no summary.md)"]
    at = [i for i, l in enumerate(lines) if "waits that ran out" in l]
    table = "\n".join(lines[at[0]:at[0] + 8]) if at else "(no timeout table)"
    try:
        with open(os.path.join(out_dir, "launch.log"), errors="replace") as f:
            lines = f.read().splitlines()
    except OSError:
        lines = ["(no launch.log)"]
    warnings = [l.rstrip() for l in lines if "WARN" in l or "ERROR" in l]
    # Each planner's account of its rounds (subgraph, candidates, gains), shortened, and each
    # fusion's captures in the order it fused them (where and what: two runs that part on the
    # fused state show which capture differs, or came late).
    rounds = [l.rstrip()[:240] for l in lines if re.search(r"planner \d+ round \d+:", l)]
    fused = [re.sub(r"^.*?(fusion \d+: fused)", r"\1", l.rstrip())[:200] for l in lines if re.search(r"fusion \d+: fused capture", l)]
    return "%s\n%s: %d warnings and errors%s\n%s\nrounds:\n%s\nfused:\n%s" % (
        table, out_dir, len(warnings), ", the first 20:" if warnings else "", "\n".join(warnings[:20]),
        "\n".join(rounds[:16]), "\n".join(fused[:40]))


def run_mission(out_dir, seed, config_dir):
    rows = run_ros_mission(out_dir, SCENE, seed, extra_args=["config_dir:=" + config_dir])
    # What the planners decided, per robot and round (arrival order of rows may differ), on what
    # (the points of the robot's fused cloud and its subgraph's size: a difference there names
    # the fused state, not the decision, as where two runs parted), and how many wall-clock
    # waits ran out in all.
    decisions = sorted((int(r["robot_id"]), int(r["round"]), r["status"], int(r["gain"]),
                        round(float(r["path_length"]), 3), int(r["robot_points_seen"]), int(r["subgraph_size"]))
                       for r in rows)
    last = {}
    for r in rows:
        last[r["robot_id"]] = int(r["timeouts"] or 0)
    return decisions, sum(last.values()), timeout_table(out_dir)


class SameSeedTwice(unittest.TestCase):
    maxDiff = None  # a failure shows every robot's rounds, not the first difference only

    def test_same_seed_same_mission_also_under_load(self):
        d = tempfile.mkdtemp(prefix="mapnbv_same_seed_")
        load = []
        try:
            config = patient_config(os.path.join(d, "config"))
            a, ta, why_a = run_mission(os.path.join(d, "a"), 3, config)
            b, tb, why_b = run_mission(os.path.join(d, "b"), 3, config)
            self.assertGreater(len(a), 2, a)
            self.assertTrue(any(r[2] == "chosen" for r in a), a)
            self.assertEqual((ta, tb), (0, 0), "wall-clock timeouts fired on a quiet machine:\n%s\n%s" % (why_a, why_b))
            self.assertEqual(a, b, "two quiet runs differ:\n%s\n%s" % (why_a, why_b))
            # Every core busy (at the mission's own priority) while the same mission runs again.
            load = [subprocess.Popen(["/usr/bin/python3", "-c", "while True: pass"], start_new_session=True)
                    for _ in range(os.cpu_count() or 2)]
            c, tc, why_c = run_mission(os.path.join(d, "c"), 3, config)
            self.assertEqual(tc, 0, "wall-clock timeouts fired under load: the mission may differ (%s)\n%s" % (c, why_c))
            self.assertEqual(a, c, "the mission under load differs from the quiet one:\n%s\n%s" % (why_a, why_c))
        finally:
            for p in load:
                stop(p)
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "same_seed_twice", SameSeedTwice, sysargs=sys.argv)
