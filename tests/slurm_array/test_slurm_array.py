#!/usr/bin/python3
"""The batch evaluator on Slurm (mapnbv_evaluate --slurm): a one-node Slurm cluster (munge,
slurmctld and slurmd from Debian's slurm-wlm packages, on free ports, in a temporary folder) is
started by the test; missions go in as one array task each with a merge job after them. The
tables it merges hold the same results as local workers give for the same mission; submitting
again runs nothing; --merge-only names a mission without results; without sbatch the error
says what is missing. Needs root (the daemons run as root here)."""
import csv
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from mapnbv_test_utils import REPO, free_port, remove_test_output, stop  # noqa: E402
EXPERIMENT = os.path.join(HERE, "..", "batch_evaluator", "experiment.yaml")  # two small buildings
# Columns that depend on the machine or the moment, not on the mission.
MACHINE_COLUMNS = {"planning_ms_mean", "assignment_ms_mean", "wall_s", "commit", "planning_ms_max",
                   "prepare_ms_mean", "select_ms_mean", "decision_ms_mean", "decision_ms_max"}


def evaluator():
    p = subprocess.run(["catkin_find", "--first-only", "--libexec", "mapnbv_core", "mapnbv_evaluate"],
                       capture_output=True, text=True)
    path = p.stdout.strip()
    return path if path else os.path.join(REPO, "catkin_ws", "devel", "lib", "mapnbv_core", "mapnbv_evaluate")


class OneNodeSlurm:
    """munged + slurmctld + slurmd for this host, configured and kept in `folder`."""

    def __init__(self, folder):
        self.folder = folder
        self.procs = []
        os.makedirs(folder)
        os.chmod(os.path.dirname(folder), 0o755)  # munge's socket must be reachable
        os.chmod(folder, 0o755)
        self.conf = os.path.join(folder, "slurm.conf")
        host = socket.gethostname().split(".")[0]
        for d in ("state", "spool"):
            os.makedirs(os.path.join(folder, d))
        with open(self.conf, "w") as f:
            f.write("\n".join([
                "ClusterName=mapnbvtest", "SlurmctldHost=%s(127.0.0.1)" % host,
                "SlurmctldPort=%d" % free_port(), "SlurmdPort=%d" % free_port(),
                "AuthType=auth/munge", "CredType=cred/munge", "AuthInfo=socket=%s/munge.sock" % folder,
                "SlurmUser=root", "SlurmdUser=root",
                "StateSaveLocation=%s/state" % folder, "SlurmdSpoolDir=%s/spool" % folder,
                "SlurmctldPidFile=%s/slurmctld.pid" % folder, "SlurmdPidFile=%s/slurmd.pid" % folder,
                "SlurmctldLogFile=%s/slurmctld.log" % folder, "SlurmdLogFile=%s/slurmd.log" % folder,
                "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none", "SwitchType=switch/none",
                "MpiDefault=none", "SchedulerType=sched/builtin", "SelectType=select/cons_tres",
                "SelectTypeParameters=CR_CPU", "JobAcctGatherType=jobacct_gather/none",
                "AccountingStorageType=accounting_storage/none", "ReturnToService=2",
                "NodeName=%s NodeAddr=127.0.0.1 CPUs=%d State=UNKNOWN" % (host, os.cpu_count() or 2),
                "PartitionName=test Nodes=%s Default=YES MaxTime=INFINITE State=UP" % host, ""]))
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        key = os.path.join(folder, "munge.key")
        subprocess.run(["mungekey", "--create", "--keyfile", key], check=True, capture_output=True)
        os.chmod(key, 0o600)
        self.start(["munged", "--foreground", "--force", "--socket", os.path.join(folder, "munge.sock"),
                    "--key-file", key, "--log-file", os.path.join(folder, "munged.log"),
                    "--pid-file", os.path.join(folder, "munged.pid"), "--seed-file", os.path.join(folder, "munged.seed")])
        self.wait_for(lambda: os.path.exists(os.path.join(folder, "munge.sock")), "munged")
        self.start(["slurmctld", "-D", "-f", self.conf])
        self.start(["slurmd", "-D", "-f", self.conf, "-N", host])
        self.wait_for(self.node_up, "the Slurm node")

    def start(self, args):
        log = open(os.path.join(self.folder, os.path.basename(args[0]) + ".out"), "w")
        self.procs.append(subprocess.Popen(args, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                           start_new_session=True))

    def node_up(self):
        p = subprocess.run(["sinfo", "-h", "-o", "%t"], env=self.env, capture_output=True, text=True)
        return p.returncode == 0 and p.stdout.strip() in ("idle", "mix", "alloc")

    def wait_for(self, ready, what, timeout=60):
        deadline = time.time() + timeout
        while not ready():
            if time.time() > deadline:
                logs = ""
                for name in ("munged.log", "slurmctld.log", "slurmd.log", "slurmctld.out", "slurmd.out"):
                    path = os.path.join(self.folder, name)
                    if os.path.exists(path):
                        logs += "\n--- %s\n%s" % (name, open(path, errors="replace").read()[-1500:])
                raise AssertionError("%s did not come up within %d s%s" % (what, timeout, logs))
            time.sleep(0.5)

    def close(self):
        for p in reversed(self.procs):
            stop(p, timeout=10)


def run_rows(path):
    with open(path) as f:
        return [{k: v for k, v in r.items() if k not in MACHINE_COLUMNS} for r in csv.DictReader(f)]


class SlurmArray(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mapnbv_slurm_")
        cls.cluster = OneNodeSlurm(os.path.join(cls.tmp, "cluster"))

    @classmethod
    def tearDownClass(cls):
        cls.cluster.close()
        remove_test_output(cls.tmp)

    def evaluate(self, out, *args, env=None):
        cmd = [evaluator(), "--experiment", EXPERIMENT, "--out", out, "--strategies", "map_nbv", "--only", "box"]
        return subprocess.run(cmd + list(args), env=env or self.cluster.env, capture_output=True, text=True, timeout=900)

    def test_missions_as_array_tasks_then_a_merge(self):
        slurm_out = os.path.join(self.tmp, "slurm_run")
        p = self.evaluate(slurm_out, "--slurm", "--slurm-wait", "--jobs", "1", "--slurm-arg", "--time=30")
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertRegex(p.stdout, r"slurm: array job \d+: 1 missions")
        self.assertRegex(p.stdout, r"slurm: merge job \d+ ended with exit status 0")
        script = open(os.path.join(slurm_out, "slurm", "array_0.sh")).read()
        self.assertIn("#SBATCH --array=0-0%1", script)  # --jobs 1: one task at a time
        self.assertTrue(os.path.exists(os.path.join(slurm_out, "runs", "box", "map_nbv_n2_s1.log")))
        slurm_rows = run_rows(os.path.join(slurm_out, "runs.csv"))
        self.assertEqual(len(slurm_rows), 1)
        self.assertGreater(len(run_rows(os.path.join(slurm_out, "rounds.csv"))), 1)
        # The same mission with local workers: the same results (missions are deterministic).
        local_out = os.path.join(self.tmp, "local_run")
        p = self.evaluate(local_out, "--jobs", "1")
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertEqual(slurm_rows, run_rows(os.path.join(local_out, "runs.csv")))
        # Submitted again: nothing left to run, nothing submitted; the tables are merged here.
        p = self.evaluate(slurm_out, "--slurm", "--slurm-wait")
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertNotIn("array job", p.stdout)
        self.assertIn("1 missions already done, 0 to run", p.stdout)
        # A mission without results: --merge-only runs nothing, names it, exit status 3.
        os.remove(os.path.join(slurm_out, "runs", "box", "map_nbv_n2_s1.run.csv"))
        p = self.evaluate(slurm_out, "--merge-only")
        self.assertEqual(p.returncode, 3, p.stdout + p.stderr)
        self.assertIn("no results: runs/box/map_nbv_n2_s1", p.stdout)
        self.assertEqual(run_rows(os.path.join(slurm_out, "runs.csv")), [])

    def test_without_sbatch_the_error_names_it(self):
        env = dict(self.cluster.env, PATH="/nonexistent")
        p = self.evaluate(os.path.join(self.tmp, "no_sbatch"), "--slurm", env=env)
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        self.assertIn("slurm-client", p.stderr)

    def test_slurm_options_need_slurm(self):
        p = self.evaluate(os.path.join(self.tmp, "bad"), "--slurm-wait")
        self.assertEqual(p.returncode, 2)
        self.assertIn("need --slurm", p.stderr)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("mapnbv_integration_tests", "slurm_array", SlurmArray)
