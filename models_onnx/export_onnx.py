#!/usr/bin/env python3
"""Export a completion checkpoint to ONNX for OpenCV 4.6 dnn and check it numerically.

  /usr/bin/python3 models_onnx/export_onnx.py --ckpt models_onnx/checkpoints/best.pt --data DIR

Writes --onnx (default models_onnx/completion.onnx, input "partial" [1,1,N,3] -> output
"completion" [1,1,M,3], or [1,1,M,4] with the error head: x, y, z, log_error) and --ref-dir (default models_onnx/reference_io/: input.npy, output.npy,
input.bin, output.bin (raw little-endian float32, row-major) and reference.json) for the C++ test.
Fails (exit 1) if onnx.checker rejects the model, if cv2.dnn differs from torch by >= --tol, or if
the file exceeds 20 MB.
"""

import argparse
import hashlib
import inspect
import json
import os
import sys
import time

import numpy as np
import torch

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from completion_model import CompletionNet, ExportWrapper, ModelConfig, count_parameters  # noqa: E402
from train import load_checkpoint  # noqa: E402

MAX_ONNX_BYTES = 20 * 1000 * 1000


def load_model(path):
    ck = load_checkpoint(path)
    cfg = ModelConfig.from_dict(ck["model_config"])
    model = CompletionNet(cfg)
    model.load_state_dict(ck["model"])
    model.eval()
    return model, ck


def export(model, path, opset=11):
    cfg = model.cfg
    wrap = ExportWrapper(model).eval()
    x = torch.zeros(1, 1, cfg.num_points, 3)
    kw = dict(opset_version=opset, do_constant_folding=True, input_names=["partial"],
              output_names=["completion"])
    if "dynamo" in inspect.signature(torch.onnx.export).parameters:
        kw["dynamo"] = False  # torch >= 2.5: keep the TorchScript exporter (fixed shapes, opset 11)
    with torch.no_grad():
        torch.onnx.export(wrap, x, path, **kw)
    return wrap


def cv2_net(path, threads=2):
    import cv2
    cv2.setNumThreads(threads)
    net = cv2.dnn.readNetFromONNX(path)
    net.setPreferableBackend(cv2.dnn.DNN_BACKEND_OPENCV)
    net.setPreferableTarget(cv2.dnn.DNN_TARGET_CPU)
    return net


def cv2_run(net, x4):
    net.setInput(np.ascontiguousarray(x4, dtype=np.float32))
    return net.forward()


def reference_input(cfg, data_dir=None, split="val", index=0):
    """A real partial cloud from the data if available, else a deterministic synthetic one."""
    if data_dir:
        try:
            from completion_data import ShardDataset
            ds = ShardDataset(data_dir, split)
            part, _ = ds.get([index], cfg.num_points)
            meta = ds.meta_of(index)
            return part[0], "%s split %s index %d (class %s, object %s)" % (
                data_dir, split, index, meta.get("class"), meta.get("object_id"))
        except FileNotFoundError:
            pass
    from completion_data import synthetic_sample
    p, _, cls = synthetic_sample(np.random.default_rng(12345), cfg.num_points, cfg.num_points)
    return p, "synthetic %s (completion_data.synthetic_sample, seed 12345)" % cls


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ckpt", default=os.path.join(HERE, "checkpoints", "best.pt"))
    ap.add_argument("--onnx", default=os.path.join(HERE, "completion.onnx"))
    ap.add_argument("--ref-dir", default=os.path.join(HERE, "reference_io"))
    ap.add_argument("--data", default=None, help="shard folder: take the reference input from it")
    ap.add_argument("--split", default="val")
    ap.add_argument("--index", type=int, default=0)
    ap.add_argument("--opset", type=int, default=11)
    ap.add_argument("--tol", type=float, default=1e-4)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--runs", type=int, default=20)
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)

    model, ck = load_model(args.ckpt)
    cfg = model.cfg
    print("checkpoint %s: %d parameters, samples %s, cpu_hours %.3f, gpu_hours %.3f, best val %s"
          % (args.ckpt, count_parameters(model), ck.get("samples"), ck.get("cpu_hours", 0.0),
             ck.get("gpu_hours", 0.0), ck.get("best_val_cd_l2")))
    os.makedirs(os.path.dirname(os.path.abspath(args.onnx)), exist_ok=True)
    wrap = export(model, args.onnx, args.opset)
    size = os.path.getsize(args.onnx)

    import onnx
    m = onnx.load(args.onnx)
    onnx.checker.check_model(m)
    ops = sorted(set(n.op_type for n in m.graph.node))
    print("onnx: %s, %.2f MB, opset %d, ops %s" % (args.onnx, size / 1e6, args.opset, ", ".join(ops)))
    bad = {"Expand", "Tile", "Gather", "TopK", "Softmax", "LayerNormalization", "Shape", "Concat"} & set(ops)
    if bad:
        print("WARNING: operators OpenCV 4.6 mishandles: %s" % sorted(bad))

    net = cv2_net(args.onnx, args.threads)
    ok = True
    rng = np.random.default_rng(0)
    rand = rng.normal(0, 0.5, (1, 1, cfg.num_points, 3)).astype(np.float32)
    ref_in, ref_desc = reference_input(cfg, args.data, args.split, args.index)
    ref_in = ref_in.reshape(1, 1, cfg.num_points, 3).astype(np.float32)
    results = {}
    channels = 4 if cfg.error_head else 3  # x, y, z (+ log_error)
    for name, x in (("random", rand), ("reference", ref_in)):
        with torch.no_grad():
            yt = wrap(torch.from_numpy(x)).numpy()
            _, fine, log_err = model(torch.from_numpy(x.reshape(1, cfg.num_points, 3)), with_error=True)
            if cfg.error_head:
                fine = torch.cat([fine, log_err.unsqueeze(-1)], -1)
        yc = cv2_run(net, x)
        d = float(np.abs(yc.reshape(yt.shape) - yt).max()) if yc.size == yt.size else float("inf")
        dpath = float(np.abs(fine.numpy().reshape(yt.shape) - yt).max())
        results[name] = (yt, d)
        print("%-9s input: cv2 output %s, max |cv2 - torch| = %.3g, max |export path - training path| = %.3g"
              % (name, tuple(yc.shape), d, dpath))
        if not (yc.shape == (1, 1, cfg.output_points, channels) and d < args.tol and dpath < args.tol):
            ok = False
    ts = []
    for _ in range(args.runs + 2):
        t = time.perf_counter()
        cv2_run(net, ref_in)
        ts.append(time.perf_counter() - t)
    lat = float(np.median(ts[2:]) * 1000)
    print("cv2.dnn latency (%d threads, median of %d runs): %.1f ms" % (args.threads, args.runs, lat))

    os.makedirs(args.ref_dir, exist_ok=True)
    out = results["reference"][0].astype(np.float32)
    np.save(os.path.join(args.ref_dir, "input.npy"), ref_in)
    np.save(os.path.join(args.ref_dir, "output.npy"), out)
    ref_in.astype("<f4").tofile(os.path.join(args.ref_dir, "input.bin"))
    out.astype("<f4").tofile(os.path.join(args.ref_dir, "output.bin"))
    with open(args.onnx, "rb") as f:
        sha = hashlib.sha256(f.read()).hexdigest()
    meta = dict(
        onnx=os.path.basename(args.onnx), onnx_sha256=sha, onnx_bytes=size,
        input_name="partial", output_name="completion",
        input_shape=[1, 1, cfg.num_points, 3], output_shape=[1, 1, cfg.output_points, channels],
        dtype="float32", layout="row-major, little-endian; .bin files are raw, .npy the same arrays",
        input_source=ref_desc, output_source="torch %s (ExportWrapper), eval mode" % torch.__version__,
        cv2_max_abs_diff=results["reference"][1], tolerance=args.tol,
        cv2_latency_ms_2threads_python=round(lat, 2),
        checkpoint=os.path.basename(args.ckpt), samples=ck.get("samples"),
        model_config=cfg.to_dict(), parameters=count_parameters(model),
    )
    with open(os.path.join(args.ref_dir, "reference.json"), "w") as f:
        json.dump(meta, f, indent=2)
    print("reference pair written to %s (%s)" % (args.ref_dir, ref_desc))
    if size > MAX_ONNX_BYTES:
        print("FAIL: %s is %.1f MB > 20 MB" % (args.onnx, size / 1e6))
        ok = False
    print("OK" if ok else "FAIL: numeric check")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
