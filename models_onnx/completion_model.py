"""PCN-style point-cloud completion network for the MAP-NBV stack.

Architecture (after PCN, Yuan et al. 2018), sized for CPU training and OpenCV 4.6 dnn inference:

  encoder   partial [B, N, 3] -> shared MLP 3-128-256 -> max over points -> g1 (256)
            [local 256 ; g1 broadcast] -> shared MLP 256-512 -> max over points -> g (512)
  coarse    MLP 512 -> 1024 -> 512 -> 3*C  (C coarse points)
  folding   each coarse point c_i is expanded into G fine points with a 2-D grid u_k:
            h = relu(BN(W_g g + W_c c_i + W_u u_k + b))   (the first layer of PCN's folding MLP on
            [g ; u_k ; c_i], split by input block), h -> F -> 3, fine = c_i + offset.
            Output M = C * G points.

Sizing: PCN's second encoder stage (512-1024 per point) trains ~5x slower on 2 CPU cores than the
256-512 used here (2 vs ~10-14 samples/s at batch 16); the capacity is moved into the coarse MLP,
whose cost does not grow with the number of points.  Default: 2.34M parameters, 2048 -> 2048.

Everything runs in a [B, channels, points, 1] layout with 1x1 Conv2d, so the ONNX graph uses only
operators OpenCV 4.6 imports correctly (see ``ExportWrapper``): Conv 1x1 (+BatchNorm folded or
BatchNormalization), ReLU, MaxPool over points, Gemm, Reshape, Transpose, Add, Mul and Resize
(nearest) for every broadcast.  No Expand/Tile/Concat-with-constant/Gather/TopK/softmax/LayerNorm.

Training uses ``CompletionNet.forward(points [B, N, 3]) -> (coarse [B, C, 3], fine [B, M, 3])``, or
with ``with_error=True`` also the error head's ``log_error [B, M]``: the network's own estimate of
the log distance of each fine point to the true surface (normalised units), so the planner's
filter can drop the points the network is unsure of (error_head, on by default for new models).
Inference/export uses ``ExportWrapper(model)(x [1, 1, N, 3]) -> [1, 1, M, 3 or 4]`` (the 4th channel
is log_error); both paths compute the same function (broadcasting in training, nearest Resize in
the export graph).
"""

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F


@dataclass
class ModelConfig:
    num_points: int = 2048          # input points N (partial cloud)
    num_coarse: int = 512           # coarse points C
    grid_size: int = 4              # fine points per coarse point G (grid is gx x gy, gx*gy = G)
    grid_scale: float = 0.05        # half-extent of the folding grid (normalised units)
    enc1: Tuple[int, ...] = (128, 256)       # first shared MLP (last = width of g1)
    enc2: Tuple[int, ...] = (256, 512)       # second shared MLP (last = global feature width)
    coarse_hidden: Tuple[int, ...] = (1024, 512)
    folding_width: int = 256        # <= 256 keeps OpenCV latency ~M * width
    folding_layers: int = 2         # hidden layers in the folding MLP (first one is the split layer)
    use_bn: bool = True
    error_head: bool = False        # a 4th output channel: log distance of each point to the surface

    @property
    def output_points(self) -> int:
        return self.num_coarse * self.grid_size

    def grid_dims(self) -> Tuple[int, int]:
        gx = int(math.floor(math.sqrt(self.grid_size)))
        while self.grid_size % gx:
            gx -= 1
        return gx, self.grid_size // gx

    def to_dict(self) -> Dict:
        d = dataclasses.asdict(self)
        for k, v in d.items():
            if isinstance(v, tuple):
                d[k] = list(v)
        return d

    @staticmethod
    def from_dict(d: Dict) -> "ModelConfig":
        names = {f.name for f in dataclasses.fields(ModelConfig)}
        kw = {}
        for k, v in d.items():
            if k in names:
                kw[k] = tuple(v) if isinstance(v, (list, tuple)) else v
        return ModelConfig(**kw)


def folding_grid(cfg: ModelConfig) -> torch.Tensor:
    """[2, G] grid coordinates, index k = ix * gy + iy."""
    gx, gy = cfg.grid_dims()
    s = cfg.grid_scale
    xs = torch.linspace(-s, s, gx) if gx > 1 else torch.zeros(1)
    ys = torch.linspace(-s, s, gy) if gy > 1 else torch.zeros(1)
    gxx = xs.view(gx, 1).repeat(1, gy).reshape(-1)
    gyy = ys.view(1, gy).repeat(gx, 1).reshape(-1)
    return torch.stack([gxx, gyy], 0)


class ConvBlock(nn.Module):
    """1x1 Conv2d (+BN) (+ReLU) over a [B, C, P, 1] tensor."""

    def __init__(self, cin, cout, bn=True, relu=True, bias=None):
        super().__init__()
        if bias is None:
            bias = not bn
        self.conv = nn.Conv2d(cin, cout, 1, bias=bias)
        self.bn = nn.BatchNorm2d(cout) if bn else None
        self.relu = relu

    def forward(self, x):
        x = self.conv(x)
        if self.bn is not None:
            x = self.bn(x)
        return F.relu(x) if self.relu else x


class CompletionNet(nn.Module):
    def __init__(self, cfg: ModelConfig = None):
        super().__init__()
        cfg = cfg or ModelConfig()
        self.cfg = cfg
        bn = cfg.use_bn
        assert cfg.folding_layers >= 1
        # encoder stage 1
        layers, cin = [], 3
        for w in cfg.enc1:
            layers.append(ConvBlock(cin, w, bn))
            cin = w
        self.enc1 = nn.ModuleList(layers)
        g1 = cin
        # encoder stage 2: first layer on [local ; g1] is split into W_f f + W_g g1 + b
        w0 = cfg.enc2[0]
        self.enc2_local = nn.Conv2d(g1, w0, 1, bias=False)
        self.enc2_global = nn.Conv2d(g1, w0, 1, bias=True)
        self.enc2_bn0 = nn.BatchNorm2d(w0) if bn else None
        layers, cin = [], w0
        for i, w in enumerate(cfg.enc2[1:]):
            last = i == len(cfg.enc2) - 2
            # the last layer before the max-pool has no ReLU/BN (as in PCN)
            layers.append(ConvBlock(cin, w, bn=bn and not last, relu=not last, bias=True if last else None))
            cin = w
        self.enc2 = nn.ModuleList(layers)
        gdim = cin
        # coarse decoder
        layers, cin = [], gdim
        for w in cfg.coarse_hidden:
            layers.append(nn.Linear(cin, w))
            cin = w
        self.coarse_hidden = nn.ModuleList(layers)
        self.coarse_out = nn.Linear(cin, 3 * cfg.num_coarse)
        # folding decoder: first layer split into global / coarse point / grid parts
        fw = cfg.folding_width
        self.fold_global = nn.Conv2d(gdim, fw, 1, bias=True)
        self.fold_center = nn.Conv2d(3, fw, 1, bias=False)
        self.fold_grid = nn.Conv2d(2, fw, 1, bias=False)
        self.fold_bn0 = nn.BatchNorm2d(fw) if bn else None
        self.fold_hidden = nn.ModuleList([ConvBlock(fw, fw, bn) for _ in range(cfg.folding_layers - 1)])
        self.fold_out = nn.Conv2d(fw, 4 if cfg.error_head else 3, 1, bias=True)
        self.register_buffer("grid", folding_grid(cfg).view(1, 2, 1, cfg.grid_size), persistent=False)

    # ---------------------------------------------------------------- shared pieces
    def _bn(self, bn, x):
        return bn(x) if bn is not None else x

    def _encode_local(self, x):
        for layer in self.enc1:
            x = layer(x)
        return x

    def _decode_coarse(self, g):  # g [B, gdim]
        h = g
        for layer in self.coarse_hidden:
            h = F.relu(layer(h))
        return self.coarse_out(h)  # [B, 3*C], channel-major: view(B, 3, C)

    # ---------------------------------------------------------------- training path
    def forward(self, pts: torch.Tensor, with_error: bool = False):
        """pts [B, N, 3] -> coarse [B, C, 3], fine [B, M, 3] (and log_error [B, M] with with_error)."""
        cfg = self.cfg
        B = pts.shape[0]
        x = pts.transpose(1, 2).unsqueeze(-1)              # [B, 3, N, 1]
        f = self._encode_local(x)                           # [B, 256, N, 1]
        g1 = f.max(dim=2, keepdim=True)[0]                  # [B, 256, 1, 1]
        h = self.enc2_local(f) + self.enc2_global(g1)       # broadcast over points
        h = F.relu(self._bn(self.enc2_bn0, h))
        for layer in self.enc2:
            h = layer(h)
        g = h.max(dim=2, keepdim=True)[0]                   # [B, gdim, 1, 1]
        coarse = self._decode_coarse(g.flatten(1)).view(B, 3, cfg.num_coarse, 1)
        # folding: [B, F, C, G] = global (B,F,1,1) + center (B,F,C,1) + grid (1,F,1,G)
        t = self.fold_global(g) + self.fold_center(coarse) + self.fold_grid(self.grid)
        M = cfg.output_points
        t = t.reshape(B, cfg.folding_width, M, 1)
        t = F.relu(self._bn(self.fold_bn0, t))
        for layer in self.fold_hidden:
            t = layer(t)
        center = coarse.expand(B, 3, cfg.num_coarse, cfg.grid_size).reshape(B, 3, M, 1)
        out = self.fold_out(t)
        fine = out[:, :3] + center                          # [B, 3, M, 1]
        coarse, fine = coarse.squeeze(-1).transpose(1, 2), fine.squeeze(-1).transpose(1, 2)
        if not with_error:
            return coarse, fine
        log_error = out[:, 3, :, 0] if cfg.error_head else torch.zeros_like(fine[..., 0])
        return coarse, fine, log_error


def _rep(x, sh: int, sw: int):
    """Nearest-neighbour repeat of every element sh x sw times along (H, W): an ONNX Resize with
    constant integer scales (no Shape/Slice/Concat in the graph); identity when sh = sw = 1."""
    if sh == 1 and sw == 1:
        return x
    return F.interpolate(x, scale_factor=(float(sh), float(sw)), mode="nearest")


class ExportWrapper(nn.Module):
    """[1, 1, N, 3] -> [1, 1, M, 3] (or [1, 1, M, 4] with the error head: x, y, z, log_error) with
    OpenCV-4.6-friendly operators only.

    Shapes are Python ints (no Shape/Gather in the graph); every broadcast is a nearest Resize
    (F.interpolate) to the exact target shape followed by a same-shape Add; the folding grid is a
    computed tensor (global feature * 0 + grid constant), never a constant concatenated with data.
    """

    def __init__(self, model: CompletionNet):
        super().__init__()
        self.m = model
        self.register_buffer("grid_const", model.grid.clone(), persistent=False)  # [1, 2, 1, G]
        gdim = model.fold_global.in_channels
        # zero-weight 1x1 conv: a [1, 2, 1, 1] zero tensor computed from the data (no Slice op)
        self.register_buffer("zero_w", torch.zeros(2, gdim, 1, 1), persistent=False)
        # identity on x, y, z and a zero 4th channel: [1, 3, M, 1] -> [1, 4, M, 1]
        self.register_buffer("pad_w", torch.eye(4, 3).view(4, 3, 1, 1), persistent=False)

    def forward(self, x):  # x [1, 1, N, 3]
        m, cfg = self.m, self.m.cfg
        N, C, G, M, Fw = cfg.num_points, cfg.num_coarse, cfg.grid_size, cfg.output_points, cfg.folding_width
        x = x.permute(0, 3, 2, 1)                            # [1, 3, N, 1]
        f = m._encode_local(x)
        g1 = F.max_pool2d(f, kernel_size=(N, 1))             # [1, 256, 1, 1]
        gg = _rep(m.enc2_global(g1), N, 1)
        h = m.enc2_local(f) + gg
        h = F.relu(m._bn(m.enc2_bn0, h))
        for layer in m.enc2:
            h = layer(h)
        g = F.max_pool2d(h, kernel_size=(N, 1))              # [1, gdim, 1, 1]
        gdim = m.fold_global.in_channels
        coarse = m._decode_coarse(g.reshape(1, gdim)).reshape(1, 3, C, 1)
        # folding first layer in [1, F, C, G] layout
        tg = m.fold_global(g)                                              # [1, F, 1, 1]
        tc = m.fold_center(coarse) + _rep(tg, C, 1)                        # [1, F, C, 1]
        tc = _rep(tc, 1, G)                                                # [1, F, C, G]
        zeros = _rep(F.conv2d(g, self.zero_w), 1, G)                       # [1, 2, 1, G]
        grid = zeros + self.grid_const
        tu = _rep(m.fold_grid(grid), C, 1)                                 # [1, F, C, G]
        t = (tc + tu).reshape(1, Fw, M, 1)
        t = F.relu(m._bn(m.fold_bn0, t))
        for layer in m.fold_hidden:
            t = layer(t)
        center = _rep(coarse, 1, G).reshape(1, 3, M, 1)
        if cfg.error_head:
            # add the centre to x, y, z only: a zero-padded centre, [c; 0] (a 1x1 conv, no Concat)
            center = F.conv2d(center, self.pad_w)            # [1, 4, M, 1]
        fine = m.fold_out(t) + center                        # [1, 3 or 4, M, 1]
        return fine.permute(0, 3, 2, 1)                      # [1, 1, M, 3 or 4]


def count_parameters(model: nn.Module) -> int:
    return sum(p.numel() for p in model.parameters())


# ---------------------------------------------------------------- chamfer (pure torch)
def _aug(a: torch.Tensor, b: torch.Tensor):
    """Augmented coordinates so that bmm(A, B^T) = |a|^2 + |b|^2 - 2 a.b in one product."""
    oa, ob = torch.ones_like(a[..., :1]), torch.ones_like(b[..., :1])
    A = torch.cat([-2.0 * a, (a * a).sum(-1, keepdim=True), oa], -1)
    B = torch.cat([b, ob, (b * b).sum(-1, keepdim=True)], -1)
    return A, B


try:  # on CPU a k-d tree finds nearest neighbours ~10x faster than a dense distance matrix
    from scipy.spatial import cKDTree
except ImportError:  # pragma: no cover - e.g. a GPU image without scipy: the matrix path below
    cKDTree = None


def _kd_nn(a: torch.Tensor, b: torch.Tensor):
    """[B, P] index into b of each a's nearest neighbour, per sample with a k-d tree (CPU)."""
    an, bn = a.detach().numpy(), b.detach().numpy()
    out = np.empty(an.shape[:2], dtype=np.int64)
    for i in range(an.shape[0]):
        out[i] = cKDTree(bn[i]).query(an[i], k=1, workers=2)[1]
    return torch.from_numpy(out)


def _nn_one_way(a: torch.Tensor, b: torch.Tensor, chunk: int = 0):
    """[B, P] index into b of the nearest neighbour of each point of a (no grad).  Distance matrices
    are built `chunk` samples at a time (default: 4 on CPU, where small blocks are faster; 64 on GPU);
    on CPU with scipy a k-d tree per sample is used instead."""
    if not a.is_cuda and cKDTree is not None:
        return _kd_nn(a, b)
    if chunk <= 0:
        chunk = 64 if a.is_cuda else 4
    out = []
    with torch.no_grad():
        for s in range(0, a.shape[0], chunk):
            A, Bm = _aug(a[s:s + chunk], b[s:s + chunk])
            out.append(torch.bmm(A, Bm.transpose(1, 2)).min(2)[1])
    return torch.cat(out, 0)


def _nn_index(a: torch.Tensor, b: torch.Tensor, chunk: int = 0):
    """For a [B, P, 3], b [B, Q, 3]: index in b of each a's nearest neighbour and vice versa, from
    one distance matrix per chunk of samples (no grad; on CPU with scipy, k-d trees)."""
    if not a.is_cuda and cKDTree is not None:
        return _kd_nn(a, b), _kd_nn(b, a)
    if chunk <= 0:
        chunk = 64 if a.is_cuda else 4
    ab, ba = [], []
    with torch.no_grad():
        for s in range(0, a.shape[0], chunk):
            A, Bm = _aug(a[s:s + chunk], b[s:s + chunk])
            D = torch.bmm(A, Bm.transpose(1, 2))
            ab.append(D.min(2)[1])
            ba.append(D.min(1)[1])
    return torch.cat(ab, 0), torch.cat(ba, 0)


def _gather(b: torch.Tensor, idx: torch.Tensor):
    return torch.gather(b, 1, idx.unsqueeze(-1).expand(-1, -1, 3))


def chamfer_l2(a: torch.Tensor, b: torch.Tensor):
    """Per-sample directional CD-l2 terms (differentiable): returns (a->b, b->a), each [B]:
    mean over a of the squared distance to the nearest point of b, and vice versa."""
    ia, ib = _nn_index(a, b)
    d_ab = ((a - _gather(b, ia)) ** 2).sum(-1).mean(1)
    d_ba = ((b - _gather(a, ib)) ** 2).sum(-1).mean(1)
    return d_ab, d_ba


def directional_cd_l2(src: torch.Tensor, dst: torch.Tensor):
    """CD-l2 from src to dst per sample [B] (no grad): the project metric with src = ground truth."""
    with torch.no_grad():
        idx = _nn_one_way(src, dst)
        return ((src - _gather(dst, idx)) ** 2).sum(-1).mean(1)


if __name__ == "__main__":
    import argparse
    argparse.ArgumentParser(description="Prints the default model configuration and its size.").parse_args()
    cfg = ModelConfig()
    net = CompletionNet(cfg)
    print(cfg)
    print("parameters:", count_parameters(net), "output points:", cfg.output_points)
