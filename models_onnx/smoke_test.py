#!/usr/bin/env python3
"""End-to-end smoke test of the completion pipeline on synthetic data (about 3-4 minutes on 2 cores).

  /usr/bin/python3 models_onnx/smoke_test.py [--keep DIR] [--train-seconds 60]

1. writes 48 train + 16 val synthetic samples (boxes / cylinders, half cut away) as shards;
2. determinism: two fresh 2-step runs with the same seed give identical weights;
3. trains ~60 s (train.py), then resumes for a few more steps and checks that samples, hours and
   the learning curve continue (appended, not overwritten);
4. exports (export_onnx.py): onnx.checker, cv2.dnn vs torch max |diff| < 1e-4, size <= 20 MB;
5. evaluates (evaluate.py) with torch and cv2 columns.
Nothing is written inside the repository unless --keep points there.
"""

import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time

import torch

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from completion_data import write_synthetic_shards  # noqa: E402
from train import load_checkpoint  # noqa: E402

PY = sys.executable


def run(cmd):
    print("\n$ " + " ".join(cmd), flush=True)
    t = time.time()
    subprocess.check_call(cmd)
    print("(%.1f s)" % (time.time() - t), flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None, help="work folder to keep (default: a temp folder, removed)")
    ap.add_argument("--train-seconds", type=float, default=60.0)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="completion_smoke_")
    os.makedirs(work, exist_ok=True)
    data, ck = os.path.join(work, "data"), os.path.join(work, "checkpoints")
    try:
        write_synthetic_shards(data, n_train=48, n_val=16, seed=1)
        small = ["--val-max", "16", "--val-every", "256", "--threads", str(args.threads), "--print-every", "15"]

        # determinism: two identical fresh runs of 2 steps
        for k in ("a", "b"):
            run([PY, os.path.join(HERE, "train.py"), "--data", data, "--out", os.path.join(work, "det_" + k),
                 "--hours", "1", "--max-samples", "16", "--batch-size", "8", "--seed", "3"] + small)
        sa = load_checkpoint(os.path.join(work, "det_a", "latest.pt"))["model"]
        sb = load_checkpoint(os.path.join(work, "det_b", "latest.pt"))["model"]
        diff = max(float((sa[k].float() - sb[k].float()).abs().max()) for k in sa)
        print("determinism: max |weight difference| between two seeded runs = %.3g" % diff)
        assert diff == 0.0, "training is not deterministic on this device"

        # train, then resume
        run([PY, os.path.join(HERE, "train.py"), "--data", data, "--out", ck,
             "--hours", "%.5f" % (args.train_seconds / 3600.0), "--batch-size", "8"] + small)
        c1 = load_checkpoint(os.path.join(ck, "latest.pt"))
        rows1 = list(csv.DictReader(open(os.path.join(ck, "learning_curve.csv"))))
        run([PY, os.path.join(HERE, "train.py"), "--data", data, "--out", ck, "--hours", "1",
             "--max-samples", str(int(c1["samples"]) + 16)] + small)
        c2 = load_checkpoint(os.path.join(ck, "latest.pt"))
        rows2 = list(csv.DictReader(open(os.path.join(ck, "learning_curve.csv"))))
        assert c2["samples"] == c1["samples"] + 16, (c1["samples"], c2["samples"])
        assert c2["cpu_hours"] + c2["gpu_hours"] > c1["cpu_hours"] + c1["gpu_hours"]
        assert len(rows2) > len(rows1) and rows2[:len(rows1)] == rows1, "learning curve not appended"
        assert c2["train_config"]["batch_size"] == 8, "resume did not keep the stored batch size"
        has_opt = "optimizer" in c2 or os.path.exists(os.path.join(ck, "optimizer.pt"))
        print("resume ok: samples %d -> %d, curve rows %d -> %d, latest.pt %.1f MB, optimizer %s"
              % (c1["samples"], c2["samples"], len(rows1), len(rows2),
                 os.path.getsize(os.path.join(ck, "latest.pt")) / 1e6,
                 "inside latest.pt" if "optimizer" in c2 else ("optimizer.pt" if has_opt else "MISSING")))
        assert os.path.getsize(os.path.join(ck, "latest.pt")) <= 15e6 and has_opt
        first, last = float(rows2[0]["val_cd_l2_pred"]), min(float(r["val_cd_l2_pred"]) for r in rows2)
        print("val CD-l2 gt->pred: first %.5f, best %.5f, identity %.5f"
              % (first, last, float(rows2[0]["val_cd_l2_identity"])))
        assert last < first, "validation CD did not improve at all"

        # export + numeric check, then evaluate
        onnx_path = os.path.join(work, "completion.onnx")
        run([PY, os.path.join(HERE, "export_onnx.py"), "--ckpt", os.path.join(ck, "best.pt"), "--onnx", onnx_path,
             "--ref-dir", os.path.join(work, "reference_io"), "--data", data, "--threads", str(args.threads)])
        run([PY, os.path.join(HERE, "evaluate.py"), "--data", data, "--ckpt", os.path.join(ck, "best.pt"),
             "--onnx", onnx_path, "--out", os.path.join(work, "eval.md"), "--threads", str(args.threads)])
        print("\nSMOKE TEST PASSED (work folder %s)" % work)
    finally:
        if args.keep is None:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
