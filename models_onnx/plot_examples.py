#!/usr/bin/python3
"""Model-card figure: for one held-out sample per class, the partial input, the network's
prediction and the ground truth (normalised frame, two views each).

  /usr/bin/python3 models_onnx/plot_examples.py --data data/completion --ckpt models_onnx/checkpoints/best.pt \\
      --out models_onnx/figures/examples.png
"""
import argparse
import os
import sys

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from completion_data import ShardDataset  # noqa: E402
from export_onnx import load_model  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True)
    ap.add_argument("--ckpt", required=True)
    ap.add_argument("--split", default="val")
    ap.add_argument("--out", default="models_onnx/figures/examples.png")
    ap.add_argument("--pick", type=int, default=3, help="which sample of each class (index within the class)")
    args = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    torch.set_num_threads(2)
    ds = ShardDataset(args.data, args.split)
    model, ck = load_model(args.ckpt)
    seen = {}
    for i in range(len(ds)):
        c = ds.meta_of(i).get("class", "unknown")
        seen.setdefault(c, []).append(i)
    classes = sorted(seen)
    fig = plt.figure(figsize=(10, 2.3 * len(classes)))
    for row, c in enumerate(classes):
        i = seen[c][min(args.pick, len(seen[c]) - 1)]
        part, gt = ds.get([i], model.cfg.num_points)
        with torch.no_grad():
            _, fine = model(torch.from_numpy(part))
        clouds = [("partial (input)", part[0], "tab:blue"), ("prediction", fine[0].numpy(), "tab:red"),
                  ("ground truth", gt[0], "tab:green")]
        lim = np.abs(gt[0]).max() * 0.9
        for col, (title, pts, colour) in enumerate(clouds):
            ax = fig.add_subplot(len(classes), 3, row * 3 + col + 1, projection="3d")
            ax.scatter(pts[:, 0], pts[:, 1], pts[:, 2], s=0.6, c=colour)
            ax.set_xlim(-lim, lim), ax.set_ylim(-lim, lim), ax.set_zlim(-lim, lim)
            ax.view_init(elev=20, azim=-60)
            ax.set_axis_off()
            ax.set_title("%s: %s (%s)" % (c, title, ds.meta_of(i).get("object_id", "")) if col == 0 else title, fontsize=9)
    fig.suptitle("held-out %s samples; model after %d training samples" % (args.split, ck.get("samples", 0)), fontsize=11)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=70)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
