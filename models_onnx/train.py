#!/usr/bin/env python3
"""Train the completion network on shard data; resumable, time-budgeted, CPU or CUDA.

  /usr/bin/python3 models_onnx/train.py --data DIR --hours 2            # resumes latest.pt if any
  /usr/bin/python3 models_onnx/train.py --data DIR --hours 8 --device cuda --batch-size 32

Runs unchanged on torch 1.13 (CPU) and torch 2.x (CUDA). See README.md.
"""

import argparse
import csv
import io
import json
import math
import os
import platform
import signal
import sys
import time

import numpy as np
import torch

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from completion_data import ShardDataset, yaw_matrices  # noqa: E402
from completion_model import (CompletionNet, ModelConfig, _gather, _nn_index, _nn_one_way,  # noqa: E402
                              chamfer_l2, count_parameters, directional_cd_l2)

CKPT_LIMIT_BYTES = 15 * 1000 * 1000
CURVE_FIELDS = ["samples", "hours", "train_loss", "val_cd_l2_pred", "val_cd_l2_identity",
                "val_cd_l2_sym_pred", "val_cd_l2_coarse", "lr", "alpha", "device", "cpu_hours",
                "gpu_hours", "timestamp"]

# training hyper-parameters that are stored in the checkpoint; on resume the stored values are
# used unless given explicitly on the command line
TRAIN_DEFAULTS = dict(
    batch_size=16,
    lr=5e-4,
    lr_schedule="step",          # step | cosine
    lr_warmup_samples=2000,
    lr_decay=0.7,                # step: lr *= lr_decay every lr_step_samples
    lr_step_samples=250000,
    cosine_samples=2000000,      # cosine: lr -> lr_min over this many samples, then lr_min
    lr_min=1e-5,
    alpha_schedule="0:0.1,20000:0.5,60000:1.0",  # fine-loss weight (samples:alpha, linear ramps)
    jitter=0.0,                  # std of Gaussian jitter on the partial (normalised units)
    stretch=0.25,                # anisotropic scale augmentation: per-axis factor exp(U(-s, s)), then renormalised
    missing_weight=2.0,          # extra weight of ground-truth points far from the partial (what is missing)
    missing_radius=0.05,         # normalised distance at which a ground-truth point counts as missing
    error_weight=0.05,           # weight of the error head's loss (log distance of each point to the surface)
    val_every=5000,              # samples between validations
    val_max=1000,                # validation samples used (first val_max of the split)
    save_every_min=10.0,
    weight_decay=0.0,
)


def load_checkpoint(path):
    try:
        return torch.load(path, map_location="cpu", weights_only=False)
    except TypeError:  # torch without weights_only
        return torch.load(path, map_location="cpu")


def parse_alpha(spec):
    pts = []
    for item in spec.split(","):
        s, a = item.split(":")
        pts.append((float(s), float(a)))
    pts.sort()
    return pts


def alpha_at(pts, samples):
    if samples <= pts[0][0]:
        return pts[0][1]
    for (s0, a0), (s1, a1) in zip(pts[:-1], pts[1:]):
        if samples <= s1:
            return a0 + (a1 - a0) * (samples - s0) / max(s1 - s0, 1.0)
    return pts[-1][1]


def lr_at(tc, samples):
    base = tc["lr"]
    warm = tc["lr_warmup_samples"]
    f = min(1.0, (samples + 1) / warm) if warm > 0 else 1.0
    if tc["lr_schedule"] == "cosine":
        t = min(1.0, samples / float(tc["cosine_samples"]))
        lr = tc["lr_min"] + 0.5 * (base - tc["lr_min"]) * (1 + math.cos(math.pi * t))
    else:
        lr = max(tc["lr_min"], base * tc["lr_decay"] ** (samples // tc["lr_step_samples"]))
    return lr * f


def renormalize(part, gt):
    """Normalise both clouds again with the partial's bounding-box centre and max radius (as the
    C++ predictor does, completion/normalization.h), after an augmentation changed them."""
    c = 0.5 * (part.min(1, keepdim=True)[0] + part.max(1, keepdim=True)[0])
    s = (part - c).norm(dim=-1).max(1, keepdim=True)[0].unsqueeze(-1).clamp_min(1e-9)
    return (part - c) / s, (gt - c) / s


def fmt_time(sec):
    sec = max(0, int(sec))
    return "%d:%02d:%02d" % (sec // 3600, sec % 3600 // 60, sec % 60)


class Trainer:
    def __init__(self, args):
        self.args = args
        self.out = args.out
        os.makedirs(self.out, exist_ok=True)
        if args.device == "auto":
            dev = "cuda" if torch.cuda.is_available() else "cpu"
        else:
            dev = args.device
        if dev == "cuda" and not torch.cuda.is_available():
            raise SystemExit("--device cuda but CUDA is not available")
        self.device = torch.device(dev)
        self.dev_kind = "gpu" if dev == "cuda" else "cpu"
        if dev == "cuda":
            torch.backends.cudnn.benchmark = True  # fixed shapes; GPU runs are not bit-deterministic anyway
        torch.set_num_threads(args.threads)
        if args.threads < 2 and dev == "cpu":
            print("warning: torch with 1 thread uses a very slow conv path on this stack; use --threads 2")

        ckpt_path = self._resume_path()
        ck = load_checkpoint(ckpt_path) if ckpt_path else None
        # ---- configs
        tc = dict(TRAIN_DEFAULTS)
        if ck is not None:
            tc.update(ck.get("train_config", {}))
        for k in TRAIN_DEFAULTS:
            v = getattr(args, k, None)
            if v is not None:
                if ck is not None and k in ck.get("train_config", {}) and ck["train_config"][k] != v:
                    print("override %s: %r -> %r" % (k, ck["train_config"][k], v))
                tc[k] = v
        self.tc = tc
        self.alpha_pts = parse_alpha(tc["alpha_schedule"])
        if ck is not None:
            mcfg = ModelConfig.from_dict(ck["model_config"])
            self.seed = int(ck["seed"]) if args.seed is None else args.seed
        else:
            mcfg = ModelConfig()
            mcfg.error_head = not args.no_error_head
            for k in ("num_points", "num_coarse", "grid_size", "folding_width", "folding_layers"):
                v = getattr(args, k)
                if v is not None:
                    setattr(mcfg, k, v)
            for k in ("enc1", "enc2", "coarse_hidden"):
                v = getattr(args, k)
                if v is not None:
                    setattr(mcfg, k, tuple(int(t) for t in v.split(",")))
            self.seed = 0 if args.seed is None else args.seed
        self.mcfg = mcfg
        if mcfg.folding_width > 256:
            print("warning: folding width > 256 makes OpenCV inference ~4x slower per doubling")

        torch.manual_seed(self.seed)
        np.random.seed(self.seed)
        self.model = CompletionNet(mcfg).to(self.device)
        self.opt = torch.optim.Adam(self.model.parameters(), lr=tc["lr"], weight_decay=tc["weight_decay"])
        self.samples, self.step = 0, 0
        self.hours = {"cpu_hours": 0.0, "gpu_hours": 0.0}
        self.best_val, self.best_val_samples = float("inf"), -1
        self.sessions = []
        ck_val_set = ck.get("val_set") if ck is not None else None
        self.warmup_from = 0  # samples at which the lr warm-up starts (again)
        if ck is not None:
            self.model.load_state_dict(ck["model"])
            self.samples, self.step = int(ck["samples"]), int(ck["step"])
            self.hours = {"cpu_hours": float(ck.get("cpu_hours", 0.0)), "gpu_hours": float(ck.get("gpu_hours", 0.0))}
            self.best_val = float(ck.get("best_val_cd_l2", float("inf")))
            self.best_val_samples = int(ck.get("best_val_samples", -1))
            self.sessions = list(ck.get("sessions", []))
            if "torch_rng" in ck:
                torch.set_rng_state(ck["torch_rng"])
            opt_state = ck.get("optimizer")
            if opt_state is None:
                op = os.path.join(os.path.dirname(ckpt_path), "optimizer.pt")
                if os.path.exists(op):
                    oc = load_checkpoint(op)
                    if int(oc.get("samples", -1)) == self.samples and int(oc.get("step", -1)) == self.step:
                        opt_state = oc["optimizer"]
                    else:
                        print("optimizer.pt is from another point (samples %s); starting fresh Adam moments"
                              % oc.get("samples"))
                else:
                    print("no optimizer state found; starting fresh Adam moments")
            if opt_state is not None:
                self.opt.load_state_dict(opt_state)
            else:
                # Fresh moments make Adam's first steps sign steps of the full lr on every weight:
                # warm up again from here, as from sample 0.
                self.warmup_from = self.samples
            print("resumed %s: samples %d, step %d, cpu_hours %.3f, gpu_hours %.3f, best val %.6g"
                  % (ckpt_path, self.samples, self.step, self.hours["cpu_hours"], self.hours["gpu_hours"],
                     self.best_val))
        print("model: %d parameters, %d -> %d points, config %s"
              % (count_parameters(self.model), mcfg.num_points, mcfg.output_points, json.dumps(mcfg.to_dict())))
        print("train config:", json.dumps(tc))
        print("device %s, torch %s, threads %d" % (self.device, torch.__version__, torch.get_num_threads()))

        self.train_ds = ShardDataset(args.data, "train")
        try:
            self.val_ds = ShardDataset(args.data, "val")
        except FileNotFoundError:
            self.val_ds = None
            print("warning: no val split; validation skipped")
        # Leave one source out (e.g. --exclude-source flightgear: train on procedural objects only).
        self.train_idx = self._indices(self.train_ds)
        self.val_idx = self._indices(self.val_ds) if self.val_ds else None
        print("train samples %d of %d (N=%d, M=%d), val samples %s%s"
              % (len(self.train_idx), len(self.train_ds), self.train_ds.num_partial_points, self.train_ds.num_gt_points,
                 len(self.val_idx) if self.val_ds else 0,
                 ", excluding source %s" % args.exclude_source if args.exclude_source else ""))
        # Validation values of different sets do not compare: best.pt is the best on the set it
        # records, and tracking starts again when the set changes.
        self.val_set = "%s | %d samples%s" % (
            ",".join(sorted(os.path.basename(os.path.normpath(d)) for d in args.data.split(",") if d)),
            len(self.val_idx) if self.val_ds else 0,
            " | without %s" % args.exclude_source if args.exclude_source else "")
        if ck is not None and ck_val_set != self.val_set:
            print("validation set differs from the checkpoint's (%s, now %s): best-checkpoint tracking "
                  "starts again on this one (was %.6g at %d)" % (ck_val_set or "not recorded", self.val_set,
                                                                self.best_val, self.best_val_samples))
            self.best_val, self.best_val_samples = float("inf"), -1
        self._val_cache = None
        self.stop_flag = False

    def _indices(self, ds):
        if not self.args.exclude_source:
            return np.arange(len(ds))
        keep = [i for i in range(len(ds)) if ds.meta_of(i).get("source", "") != self.args.exclude_source]
        if not keep:
            raise SystemExit("no samples left in %s after --exclude-source %s" % (ds.split, self.args.exclude_source))
        return np.array(keep)

    def _resume_path(self):
        r = self.args.resume
        if r in ("none", "no", "false"):
            latest = os.path.join(self.out, "latest.pt")
            if os.path.exists(latest) and not self.args.force:
                raise SystemExit("%s exists; --resume none would overwrite it (add --force, or use "
                                 "another --out)" % latest)
            return None
        if r == "auto":
            p = os.path.join(self.out, "latest.pt")
            return p if os.path.exists(p) else None
        if not os.path.exists(r):
            raise SystemExit("resume checkpoint %s not found" % r)
        return r

    # ------------------------------------------------------------------ data
    def _batch(self, bs):
        n = len(self.train_idx)
        epoch, off = divmod(self.samples, n)
        perm = np.random.default_rng([self.seed, 7, epoch]).permutation(n)
        idx = perm[off: off + bs]
        if len(idx) < bs:  # wrap into the next epoch
            perm2 = np.random.default_rng([self.seed, 7, epoch + 1]).permutation(n)
            idx = np.concatenate([idx, perm2[: bs - len(idx)]])
        rng = np.random.default_rng([self.seed, 11, self.step])
        part, gt = self.train_ds.get(self.train_idx[idx], self.mcfg.num_points, rng)
        R = yaw_matrices(rng.uniform(0, 2 * math.pi, bs))
        if self.tc["stretch"] > 0:  # anisotropic scale along world x, y, z, applied to both clouds
            S = np.exp(rng.uniform(-self.tc["stretch"], self.tc["stretch"], (bs, 3))).astype(np.float32)
            R = R * S[:, :, None]
        jit = rng.normal(0, 1, part.shape).astype(np.float32) if self.tc["jitter"] > 0 else None
        d = self.device
        Rt = torch.from_numpy(R).to(d).transpose(1, 2)
        part = torch.bmm(torch.from_numpy(part).to(d), Rt)
        gt = torch.bmm(torch.from_numpy(gt).to(d), Rt)
        if self.tc["stretch"] > 0:
            part, gt = renormalize(part, gt)
        if jit is not None:
            part = part + self.tc["jitter"] * torch.from_numpy(jit).to(d)
        return part, gt

    def _loss(self, part, gt, alpha):
        """Coarse and fine Chamfer (ground-truth points far from the partial weigh more: the
        missing part is what the planner needs), plus the error head's log-distance loss."""
        tc = self.tc
        coarse, fine, log_err = self.model(part, with_error=True)
        c1, c2 = chamfer_l2(coarse, gt)
        with torch.no_grad():
            d_gp = ((gt - _gather(part, _nn_one_way(gt, part))) ** 2).sum(-1).sqrt()
            w = 1.0 + tc["missing_weight"] * torch.clamp(d_gp / tc["missing_radius"], max=1.0)
            w = w / w.mean(1, keepdim=True)
            i_fg, i_gf = _nn_index(fine, gt)
        f_pg = ((fine - _gather(gt, i_fg)) ** 2).sum(-1)            # fine -> gt, [B, M]
        f_gp = ((gt - _gather(fine, i_gf)) ** 2).sum(-1)            # gt -> fine, [B, Mgt]
        lc = (c1 + c2).mean()
        lf = (f_pg.mean(1) + (w * f_gp).mean(1)).mean()
        loss = lc + alpha * lf
        le = torch.zeros((), device=part.device)
        if self.mcfg.error_head:
            target = torch.log(f_pg.detach().sqrt() + 0.005)
            le = torch.nn.functional.smooth_l1_loss(log_err, target)
            loss = loss + tc["error_weight"] * le
        return loss, lc, lf, le

    # ------------------------------------------------------------------ validation
    def validate(self):
        if self.val_ds is None:
            return None
        # an even spread over the (filtered) split, so every class and source is in it
        take = np.linspace(0, len(self.val_idx) - 1, min(len(self.val_idx), int(self.tc["val_max"]))).astype(int)
        vidx = np.unique(self.val_idx[take])
        n = len(vidx)
        bs = 32 if self.dev_kind == "gpu" else 16
        self.model.eval()
        pred_d, sym, coarse_d, ident = [], [], [], []
        with torch.no_grad():
            for s in range(0, n, bs):
                idx = vidx[s: s + bs]
                part, gt = self.val_ds.get(idx, self.mcfg.num_points)
                part, gt = torch.from_numpy(part).to(self.device), torch.from_numpy(gt).to(self.device)
                coarse, fine = self.model(part)
                d_gp, d_pg = chamfer_l2(gt, fine)
                pred_d.append(d_gp.cpu())
                sym.append((d_gp + d_pg).cpu())
                coarse_d.append(directional_cd_l2(gt, coarse).cpu())
                if self._val_cache is None:
                    ident.append(directional_cd_l2(gt, part).cpu())
        self.model.train()
        if self._val_cache is None:
            self._val_cache = float(torch.cat(ident).mean())
        return dict(pred=float(torch.cat(pred_d).mean()), sym=float(torch.cat(sym).mean()),
                    coarse=float(torch.cat(coarse_d).mean()), identity=self._val_cache, n=n)

    # ------------------------------------------------------------------ checkpoints
    def _account(self):
        now = time.time()
        self.hours[self.dev_kind + "_hours"] += (now - self._last_account) / 3600.0
        self._last_account = now

    def _state(self):
        return dict(
            format="mapnbv-completion-v1",
            model={k: v.detach().float().cpu() if v.is_floating_point() else v.detach().cpu()
                   for k, v in self.model.state_dict().items()},
            model_config=self.mcfg.to_dict(),
            train_config=dict(self.tc),
            samples=self.samples, step=self.step,
            cpu_hours=self.hours["cpu_hours"], gpu_hours=self.hours["gpu_hours"],
            seed=self.seed, torch_rng=torch.get_rng_state(),
            best_val_cd_l2=self.best_val, best_val_samples=self.best_val_samples, val_set=self.val_set,
            sessions=self.sessions + [self._session_info()],
            torch_version=torch.__version__, saved_at=time.strftime("%Y-%m-%d %H:%M:%S"),
        )

    def _session_info(self):
        return dict(start=self._t0_str, device=str(self.device), torch=torch.__version__,
                    host=platform.node(), samples_start=self._samples_start, samples_end=self.samples,
                    threads=torch.get_num_threads())

    @staticmethod
    def _atomic_save(obj, path):
        tmp = path + ".tmp"
        torch.save(obj, tmp)
        os.replace(tmp, path)

    def save(self, name="latest.pt", with_optimizer=True):
        self._account()
        st = self._state()
        path = os.path.join(self.out, name)
        if with_optimizer:
            opt = self.opt.state_dict()
            st["optimizer"] = opt
            buf = io.BytesIO()
            torch.save(st, buf)
            if buf.tell() <= CKPT_LIMIT_BYTES:
                tmp = path + ".tmp"
                with open(tmp, "wb") as f:
                    f.write(buf.getvalue())
                os.replace(tmp, path)
                return path
            del st["optimizer"]
            self._atomic_save(dict(optimizer=opt, samples=self.samples, step=self.step),
                              os.path.join(self.out, "optimizer.pt"))
        self._atomic_save(st, path)
        return path

    def _curve(self, train_loss, val, lr, alpha):
        path = os.path.join(self.out, "learning_curve.csv")
        new = not os.path.exists(path)
        with open(path, "a", newline="") as f:
            w = csv.writer(f)
            if new:
                w.writerow(CURVE_FIELDS)
            hrs = self.hours["cpu_hours"] + self.hours["gpu_hours"]
            w.writerow([self.samples, "%.5f" % hrs, "" if train_loss is None else "%.6g" % train_loss,
                        "%.6g" % val["pred"], "%.6g" % val["identity"], "%.6g" % val["sym"],
                        "%.6g" % val["coarse"], "%.3g" % lr, "%.3g" % alpha, self.dev_kind,
                        "%.5f" % self.hours["cpu_hours"], "%.5f" % self.hours["gpu_hours"],
                        time.strftime("%Y-%m-%d %H:%M:%S")])

    def _do_val(self, train_loss, lr, alpha):
        t = time.time()
        val = self.validate()
        if val is None:
            return 0.0
        self._account()
        self._curve(train_loss, val, lr, alpha)
        tag = ""
        if val["pred"] < self.best_val:
            self.best_val, self.best_val_samples = val["pred"], self.samples
            self.save("best.pt", with_optimizer=False)
            tag = " (best, saved best.pt)"
        dt = time.time() - t
        print("val @%d: CD-l2 gt->pred %.6f | identity %.6f | sym %.6f | coarse %.6f | n %d | %.1f s%s"
              % (self.samples, val["pred"], val["identity"], val["sym"], val["coarse"], val["n"], dt, tag),
              flush=True)
        return dt

    # ------------------------------------------------------------------ loop
    def run(self):
        a, tc = self.args, self.tc
        budget = a.hours * 3600.0
        t0 = time.time()
        self._t0_str = time.strftime("%Y-%m-%d %H:%M:%S")
        self._last_account = t0
        self._samples_start = self.samples

        def handler(signum, frame):
            print("signal %d: stopping after this step" % signum, flush=True)
            self.stop_flag = True
        signal.signal(signal.SIGINT, handler)
        signal.signal(signal.SIGTERM, handler)

        bs = int(tc["batch_size"])
        self.model.train()
        val_time = 0.0
        if self.samples == 0:
            val_time = self._do_val(None, lr_at(tc, 0), alpha_at(self.alpha_pts, 0))
        next_val = (self.samples // tc["val_every"] + 1) * tc["val_every"]
        last_save = time.time()
        last_print, print_samples, print_t = time.time(), self.samples, time.time()
        loss_acc, loss_n, c_acc, f_acc, e_acc = 0.0, 0, 0.0, 0.0, 0.0
        since_val_loss, since_val_n = 0.0, 0
        lr = alpha = 0.0
        while not self.stop_flag:
            elapsed = time.time() - t0
            if elapsed + val_time + 10.0 >= budget:
                break
            if a.max_samples and self.samples >= a.max_samples:
                break
            lr = lr_at(tc, self.samples)
            if self.samples - self.warmup_from < tc["lr_warmup_samples"] and self.warmup_from > 0:
                lr *= (self.samples - self.warmup_from + 1) / float(tc["lr_warmup_samples"])
            alpha = alpha_at(self.alpha_pts, self.samples)
            for g in self.opt.param_groups:
                g["lr"] = lr
            part, gt = self._batch(bs)
            loss, lc, lf, le = self._loss(part, gt, alpha)
            self.opt.zero_grad()
            loss.backward()
            self.opt.step()
            self.samples += bs
            self.step += 1
            lv = float(loss)
            if not math.isfinite(lv):
                raise SystemExit("non-finite loss at step %d" % self.step)
            loss_acc += lv
            c_acc += float(lc)
            f_acc += float(lf)
            e_acc += float(le)
            loss_n += 1
            since_val_loss += float(lf)
            since_val_n += 1
            now = time.time()
            if now - last_print >= a.print_every:
                rate = (self.samples - print_samples) / (now - print_t)
                el = now - t0
                print("samples %d | %.2f samples/s | loss %.6f (coarse %.6f, fine %.6f, error %.4f) | alpha %.2f"
                      " | lr %.2e | %s / %s, ETA %s" % (self.samples, rate, loss_acc / loss_n, c_acc / loss_n,
                                                        f_acc / loss_n, e_acc / loss_n, alpha, lr, fmt_time(el),
                                                        fmt_time(budget), fmt_time(budget - el)), flush=True)
                last_print, print_samples, print_t = now, self.samples, now
                loss_acc, loss_n, c_acc, f_acc, e_acc = 0.0, 0, 0.0, 0.0, 0.0
            if self.samples >= next_val:
                val_time = self._do_val(since_val_loss / max(since_val_n, 1), lr, alpha)
                since_val_loss, since_val_n = 0.0, 0
                next_val = (self.samples // tc["val_every"] + 1) * tc["val_every"]
            if time.time() - last_save >= tc["save_every_min"] * 60.0:
                self.save()
                last_save = time.time()
        if since_val_n > 0 and self.val_ds is not None:
            self._do_val(since_val_loss / since_val_n, lr, alpha)
        p = self.save()
        print("done: samples %d, step %d, session %.1f min, cpu_hours %.3f, gpu_hours %.3f, best val %.6g @%d; "
              "saved %s" % (self.samples, self.step, (time.time() - t0) / 60.0, self.hours["cpu_hours"],
                            self.hours["gpu_hours"], self.best_val, self.best_val_samples, p), flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True, help="shard folder (train_NNN_*.npy, val_NNN_*.npy)")
    ap.add_argument("--out", default=os.path.join(HERE, "checkpoints"))
    ap.add_argument("--hours", type=float, required=True, help="wall-time budget of this session")
    ap.add_argument("--resume", default="auto", help="auto (out/latest.pt if it exists) | none | PATH")
    ap.add_argument("--force", action="store_true", help="with --resume none: overwrite out/latest.pt")
    ap.add_argument("--device", default="auto", choices=["auto", "cpu", "cuda"])
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=None, help="default 0 (fresh) / the checkpoint's seed")
    ap.add_argument("--max-samples", type=int, default=0,
                    help="also stop once this many total samples are seen (0 = time budget only)")
    ap.add_argument("--print-every", type=float, default=30.0, help="seconds between progress lines")
    ap.add_argument("--exclude-source", default="",
                    help="leave one source out: drop samples whose meta 'source' is this (e.g. flightgear)")
    ap.add_argument("--no-error-head", action="store_true", help="fresh start: no error head (3 output channels)")
    # training hyper-parameters (None = checkpoint's value on resume, else TRAIN_DEFAULTS)
    for k, v in TRAIN_DEFAULTS.items():
        ap.add_argument("--" + k.replace("_", "-"), type=type(v), default=None, help="default %r" % (v,))
    # model (fresh start only)
    ap.add_argument("--num-points", type=int, default=None)
    ap.add_argument("--num-coarse", type=int, default=None)
    ap.add_argument("--grid-size", type=int, default=None, help="fine points per coarse point")
    ap.add_argument("--folding-width", type=int, default=None)
    ap.add_argument("--folding-layers", type=int, default=None)
    ap.add_argument("--enc1", default=None, help="comma list, default 128,256")
    ap.add_argument("--enc2", default=None, help="comma list, default 256,512")
    ap.add_argument("--coarse-hidden", default=None, help="comma list, default 1024,512")
    args = ap.parse_args(argv)
    tr = Trainer(args)
    tr.run()


if __name__ == "__main__":
    main()
