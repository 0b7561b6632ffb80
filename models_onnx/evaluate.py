#!/usr/bin/env python3
"""Evaluate completion on the val split: CD-l2 (ground truth -> cloud, directional, mean squared
nearest-neighbour distance, normalised units) per class for

  identity  no completion: the partial cloud itself
  mirror    the partial plus its reflection about the best vertical plane through the partial's
            bounding-box centre (plane yaw searched in 1-degree steps over [0, 180), minimising the
            symmetric Chamfer between the partial and its reflection), resampled to M points
  network   the checkpoint via torch, and (with --onnx) the exported model via cv2.dnn

  /usr/bin/python3 models_onnx/evaluate.py --data DIR --ckpt models_onnx/checkpoints/best.pt \
      --onnx models_onnx/completion.onnx --out results/completion_eval.md
"""

import argparse
import math
import os
import sys
import time
from collections import OrderedDict

import numpy as np
import torch

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from completion_data import ShardDataset  # noqa: E402
from completion_model import _aug, directional_cd_l2  # noqa: E402


def mirror_completion(part, m_out, rng, search_points=512, steps=180):
    """part [N, 3] (numpy) -> (completion [m_out, 3], best yaw in degrees)."""
    p = torch.from_numpy(part.astype(np.float32))
    c = 0.5 * (p.min(0)[0] + p.max(0)[0])
    c[2] = 0.0
    sel = rng.choice(len(part), min(search_points, len(part)), replace=False)
    q = p[torch.from_numpy(sel)] - c                                 # [S, 3]
    th = torch.arange(steps, dtype=torch.float32) * (math.pi / steps)
    n = torch.stack([torch.cos(th), torch.sin(th), torch.zeros_like(th)], 1)  # [T, 3]
    qq = q.unsqueeze(0).expand(steps, -1, -1)                         # [T, S, 3]
    r = qq - 2.0 * (qq @ n.unsqueeze(2)) * n.unsqueeze(1)            # reflections [T, S, 3]
    A, B = _aug(qq, r)
    d = torch.bmm(A, B.transpose(1, 2)).clamp_min(0)                 # [T, S, S]
    score = d.min(2)[0].mean(1) + d.min(1)[0].mean(1)
    k = int(score.argmin())
    nk = n[k]
    pc = p - c
    refl = pc - 2.0 * (pc @ nk).unsqueeze(1) * nk + c
    union = torch.cat([p, refl], 0).numpy()
    idx = rng.choice(len(union), m_out, replace=len(union) < m_out)
    return union[idx], k * 180.0 / steps


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True)
    ap.add_argument("--split", default="val")
    ap.add_argument("--ckpt", default=None, help="checkpoint for the network column (optional)")
    ap.add_argument("--onnx", default=None, help="exported model for the cv2.dnn column (optional)")
    ap.add_argument("--out", default=None, help="markdown file to write the table to")
    ap.add_argument("--max-samples", type=int, default=0, help="0 = all; else a subset spread evenly over the split")
    ap.add_argument("--output-points", type=int, default=None,
                    help="mirror resampling count (default: the model's output count, else 2048)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--batch-size", type=int, default=16)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)

    ds = ShardDataset(args.data, args.split)
    n = len(ds) if args.max_samples <= 0 else min(len(ds), args.max_samples)
    # A subset is spread evenly over the split (shards are ordered by class and object), so
    # every class is represented.
    order = np.linspace(0, len(ds) - 1, n).round().astype(int).tolist() if n < len(ds) else list(range(n))
    model, ck, net = None, None, None
    num_points = ds.num_partial_points
    m_out = args.output_points or 2048
    if args.ckpt:
        from export_onnx import load_model
        model, ck = load_model(args.ckpt)
        num_points = model.cfg.num_points
        m_out = args.output_points or model.cfg.output_points
    if args.onnx:
        from export_onnx import cv2_net, cv2_run
        net = cv2_net(args.onnx, args.threads)
        import onnx
        graph = onnx.load(args.onnx).graph
        nch = int(graph.output[0].type.tensor_type.shape.dim[3].dim_value)  # 3, or 4 with the error head
        if model is None:
            num_points = int(graph.input[0].type.tensor_type.shape.dim[2].dim_value)

    cols = ["identity", "mirror"] + (["network (torch)"] if model is not None else []) + \
           (["network (onnx, cv2)"] if net is not None else [])
    per = {c: [] for c in cols}
    classes = []
    t0 = time.time()
    for s in range(0, n, args.batch_size):
        idx = order[s:min(n, s + args.batch_size)]
        part, gt = ds.get(idx, num_points)
        gt_t, part_t = torch.from_numpy(gt), torch.from_numpy(part)
        classes += [ds.meta_of(i).get("class", "unknown") for i in idx]
        per["identity"].append(directional_cd_l2(gt_t, part_t))
        mir = np.stack([mirror_completion(part[j], m_out, np.random.default_rng([args.seed, i]))[0]
                        for j, i in enumerate(idx)])
        per["mirror"].append(directional_cd_l2(gt_t, torch.from_numpy(mir.astype(np.float32))))
        if model is not None:
            with torch.no_grad():
                _, fine = model(part_t)
            per["network (torch)"].append(directional_cd_l2(gt_t, fine))
        if net is not None:
            # x, y, z (a 4th channel, the error head, is not a coordinate)
            outs = [cv2_run(net, part[j].reshape(1, 1, num_points, 3)).reshape(-1, nch)[:, :3] for j in range(len(idx))]
            per["network (onnx, cv2)"].append(directional_cd_l2(gt_t, torch.from_numpy(np.stack(outs))))
        print("%d / %d samples, %.1f s" % (min(n, s + args.batch_size), n, time.time() - t0), flush=True)
    vals = {c: torch.cat(v).numpy() for c, v in per.items()}
    classes = np.array(classes)

    groups = OrderedDict((c, classes == c) for c in sorted(set(classes.tolist())))
    groups["all"] = np.ones(len(classes), dtype=bool)
    lines = ["CD-l2, ground truth -> cloud (mean squared nearest-neighbour distance, normalised units: "
             "partial bbox centre, partial max radius 1); split `%s` of `%s`, %d samples; mirror and network "
             "clouds have %d points, identity %d." % (args.split, args.data, n, m_out, num_points)]
    if ck is not None:
        lines.append("Checkpoint `%s`: %s samples seen, cpu_hours %.2f, gpu_hours %.2f."
                     % (args.ckpt, ck.get("samples"), ck.get("cpu_hours", 0.0), ck.get("gpu_hours", 0.0)))
    lines.append("")
    lines.append("| class | n | " + " | ".join(cols) + " |")
    lines.append("|---|---|" + "---|" * len(cols))
    for g, mask in groups.items():
        row = ["**all**" if g == "all" else g, str(int(mask.sum()))]
        row += ["%.5f" % float(vals[c][mask].mean()) for c in cols]
        lines.append("| " + " | ".join(row) + " |")
    if model is not None:
        better = float((vals["network (torch)"] < vals["identity"]).mean())
        lines.append("")
        lines.append("Network better than identity on %.1f%% of samples; better than mirror on %.1f%%."
                     % (100 * better, 100 * float((vals["network (torch)"] < vals["mirror"]).mean())))
    if net is not None and model is not None:
        lines.append("Max |CD(torch) - CD(cv2)| over samples: %.2g."
                     % float(np.abs(vals["network (torch)"] - vals["network (onnx, cv2)"]).max()))
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        os.makedirs(os.path.dirname(os.path.abspath(args.out)) or ".", exist_ok=True)
        with open(args.out, "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
