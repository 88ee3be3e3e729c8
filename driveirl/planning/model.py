"""The DriveIRL trajectory scoring network (paper Sec. 3.4, "Model architecture").

Base architecture, per feature i (input (B, L_i, D_i) from ``driveirl.planning.features``)::

    BatchNorm1d(D_i)          over the D_i channels of the (B, D_i, L_i) sequence
    LSTM(D_i -> 20), 1 layer  last hidden state h_i (B, 20)
    e_i = ReLU(Linear(20 -> 120)(h_i))        the feed-forward "to the attention embedding"

then one self-attention shared by all features over the sequence (e_1 .. e_F) (F = number of
enabled features, 6), 2 heads, embedding 120, with *zero-masking of the queries* (below),
and a residual: z_i = e_i + Attn(q_i, e, e)_i (the "corrected" embedding); per feature
y_i = tanh(Linear(120 -> 1)(z_i)); r = sum_i w_i y_i with learned w_i (initialised to 1).

Zero-masking of the queries to encode position (our reading): the 120 embedding channels are
split into F slots of 120 // F channels (20 each for the six features: 120 = 6 x 20, the LSTM
width). Feature i's query is e_i with every channel outside slot i set to zero, so its query
projection only sees W_q's columns of slot i: each position has its own query map, and the
attention knows which feature asks without any positional embedding. Keys and values are
the unmasked e_j. ``attention_mask=False`` uses the plain e_i as queries.

Trainable parameters of the base model (the paper: about 88,700), with D = (1, 5, 22, 27,
5, 2), sum D = 62, F = 6:

    BatchNorm1d  2 * sum D                              =    124
    LSTM         sum (4*20*(D_i + 20) + 2*4*20)
               = 80 * sum D + F * 1760                 = 15,520
    FF in        F * (20*120 + 120)                     = 15,120
    attention    in-proj 3*120*120 + 3*120 + out 120*120 + 120 = 58,080
    head         F * (120 + 1)                          =    726
    w_i          F                                      =      6
    total                                               = 89,576   (+1.0 % of 88,700)

The single Linear layers are what the budget allows (a hidden layer anywhere would leave it).
For the two single-tuple features (L = 1) the LSTM runs one step from the zero state, so
their W_hh (2 x 1,600) and forget-gate rows (2 x 20 x D + 2 x 40 = 1,060) are inert: they
count as trainable, as an LSTM's weights do, but never get a gradient; the effective count
is 85,316. The paper's architecture (an LSTM per feature) has the same property.

Sequence lengths with the default ``FeatureConfig`` (6, 6, 1, 1, 16, 6): 36 LSTM steps.
In eval mode without autograd the base model uses a reassociated, cheaper evaluation of the
attention and heads (``_forward_fused``, same function; see the comment there). The planner
scores base models with ``driveirl.planning.scoring`` (numpy, the same function again).

Ablation variants (``ModelConfig.arch``): "monofeature_fc" - per-feature BatchNorm, all
features flattened and concatenated, one fully connected network (widths 256, 112, 1,
chosen so its size is close to the base model's) whose output is r; "siloed_fc" - per
feature BatchNorm, flattened, its own fully connected network (64 hidden, 1) -> tanh -> y_i,
r = sum_i w_i y_i (no LSTM, no attention). ``input_norm=False`` removes every BatchNorm;
dropping a feature follows ``FeatureConfig.enabled``.

``forward`` takes a dict of (B, L_i, D_i) tensors - one scene's P proposals, or many scenes'
proposals stacked (B = sum of P); rows never interact except through BatchNorm's batch
statistics in training mode, so in eval mode the scores do not depend on the batch.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch import nn

from driveirl.api import PlannerConfigError
from driveirl.planning.checkpoint import BN_EPS, CHECKPOINT_FORMAT, ModelConfig, read_checkpoint
from driveirl.planning.features import FeatureConfig

class _SeqNorm(nn.Module):
    """BatchNorm1d over the D channels of a (B, L, D) sequence (identity when disabled)."""

    def __init__(self, d: int, enabled: bool):
        super().__init__()
        self.bn = nn.BatchNorm1d(d, eps=BN_EPS) if enabled else None

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if self.bn is None:
            return x
        return self.bn(x.transpose(1, 2)).transpose(1, 2)


def _mlp(sizes: list[int]) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2:
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)


class ScoringNetwork(nn.Module):
    """Reward r(tau) for every proposal from its features."""

    def __init__(self, cfg: ModelConfig | None = None, feature_cfg: FeatureConfig | None = None):
        super().__init__()
        self.cfg = cfg or ModelConfig()
        self.feature_cfg = feature_cfg or FeatureConfig()
        self.shapes = self.feature_cfg.shapes()
        self.names = tuple(self.shapes)
        F = len(self.names)
        c = self.cfg
        self.norm = nn.ModuleDict(
            {n: _SeqNorm(d, c.input_norm) for n, (_, d) in self.shapes.items()})
        if c.arch == "base":
            self.lstm = nn.ModuleDict(
                {n: nn.LSTM(d, c.lstm_hidden, num_layers=1, batch_first=True)
                 for n, (_, d) in self.shapes.items()})
            self.ff_in = nn.ModuleDict(
                {n: nn.Sequential(nn.Linear(c.lstm_hidden, c.embed_dim), nn.ReLU())
                 for n in self.names})
            self.attn = nn.MultiheadAttention(c.embed_dim, c.num_heads, batch_first=True)
            self.head = nn.ModuleDict({n: nn.Linear(c.embed_dim, 1) for n in self.names})
            slot = c.embed_dim // F
            mask = torch.zeros(F, c.embed_dim)
            for i in range(F):
                mask[i, i * slot:(i + 1) * slot] = 1.0
            self.register_buffer("query_mask", mask, persistent=False)
        elif c.arch == "siloed_fc":
            self.silo = nn.ModuleDict(
                {n: _mlp([l * d, c.silo_hidden, 1]) for n, (l, d) in self.shapes.items()})
        else:  # monofeature_fc
            flat = sum(l * d for l, d in self.shapes.values())
            self.mono = _mlp([flat, *c.mono_hidden, 1])
        if c.arch != "monofeature_fc":
            self.w = nn.Parameter(torch.ones(F))

    def forward(self, features: dict) -> torch.Tensor:
        xs = [self.norm[n](torch.as_tensor(features[n])) for n in self.names]
        arch = self.cfg.arch
        if arch == "monofeature_fc":
            return self.mono(torch.cat([x.flatten(1) for x in xs], dim=1)).squeeze(-1)
        if arch == "siloed_fc":
            y = torch.stack([torch.tanh(self.silo[n](x.flatten(1))).squeeze(-1)
                             for n, x in zip(self.names, xs)], dim=1)
            return y @ self.w
        if not torch.is_grad_enabled() and self.cfg.attention_mask:
            return self._forward_fused(xs)
        emb = []
        for n, x in zip(self.names, xs):
            _, (h, _) = self.lstm[n](x)
            emb.append(self.ff_in[n](h[-1]))
        e = torch.stack(emb, dim=1)  # (B, F, E)
        q = e * self.query_mask if self.cfg.attention_mask else e
        att, _ = self.attn(q, e, e, need_weights=False)
        z = e + att if self.cfg.residual else att
        y = torch.cat([torch.tanh(self.head[n](z[:, i])) for i, n in enumerate(self.names)], 1)
        return y @ self.w

    # -- inference path (no autograd): the same function, reassociated -------------------
    #
    # With masked queries, y_i's pre-activation is
    #   h_i . (e_i + W_o att_i + b_o) + c_i,   att_i^h = sum_j a_ihj (W_v^h e_j + b_v^h),
    #   a_ihj = softmax_j((W_q^h m_i e_i + b_q^h) . (W_k^h e_j + b_k^h) / sqrt(d)).
    # Moving the weight products to the weights side (cached until the weights change):
    #   scores_ihj = (A_ih e_i[slot_i] + a_h) . e_j   (b_k's term is constant over j: dropped)
    #   h_i . W_o att_i = sum_h sum_j a_ihj (g_ih . e_j) + u_i . b_v,   u_i = W_o^T h_i,
    #   g_ih = W_v^h^T u_i^h,
    # which replaces the (B*F, 120) x (120, 480) projections by ~1/8 of the work.
    # tests/test_model.py checks it against the plain path.

    def _fused_weights(self):
        mods = [self.attn, *self.head.values()]
        version = tuple((p.data_ptr(), p._version) for m in mods for p in m.parameters())
        cache = getattr(self, "_fused_cache", None)
        if cache is not None and cache[0] == version:
            return cache[1]
        E, H, F = self.cfg.embed_dim, self.cfg.num_heads, len(self.names)
        d, slot = E // H, E // F
        W, b = self.attn.in_proj_weight, self.attn.in_proj_bias
        Wq, Wk, Wv = W[:E].view(H, d, E), W[E:2 * E].view(H, d, E), W[2 * E:].view(H, d, E)
        bq, bv = b[:E].view(H, d), b[2 * E:].view(H, d)
        scale = 1.0 / float(d) ** 0.5
        # A[i, h] = Wk^h^T Wq^h[:, slot_i] (E, slot); a[h] = Wk^h^T bq^h
        Wq_slots = torch.stack([Wq[:, :, i * slot:(i + 1) * slot] for i in range(F)])  # F,H,d,s
        A = torch.einsum("hde,fhds->fhes", Wk, Wq_slots) * scale
        a = torch.einsum("hde,hd->he", Wk, bq) * scale
        hw = torch.stack([self.head[n].weight[0] for n in self.names])  # (F, E)
        hb = torch.stack([self.head[n].bias[0] for n in self.names])  # (F,)
        u = hw @ self.attn.out_proj.weight  # (F, E): W_o^T h_i
        g = torch.einsum("fhd,hde->fhe", u.view(F, H, d), Wv)  # (F, H, E)
        const = hw @ self.attn.out_proj.bias + hb + (u.view(F, H, d) * bv).sum((1, 2))
        out = (A, a, g.reshape(F * H, E), hw, const)
        self._fused_cache = (version, out)
        return out

    def _lstm_last(self, n: str, x: torch.Tensor) -> torch.Tensor:
        if x.shape[1] == 1:  # one step from the zero state: the forget gate drops out
            m = self.lstm[n]
            gates = torch.addmm(m.bias_ih_l0 + m.bias_hh_l0, x[:, 0], m.weight_ih_l0.t())
            i, _, gg, o = gates.chunk(4, dim=1)
            return torch.sigmoid(o) * torch.tanh(torch.sigmoid(i) * torch.tanh(gg))
        _, (h, _) = self.lstm[n](x)
        return h[-1]

    def _forward_fused(self, xs: list[torch.Tensor]) -> torch.Tensor:
        A, a, g, hw, const = self._fused_weights()
        F, H = len(self.names), self.cfg.num_heads
        slot = self.cfg.embed_dim // F
        e = torch.stack([self.ff_in[n](self._lstm_last(n, x)) for n, x in zip(self.names, xs)],
                        dim=1)  # (B, F, E)
        B = e.shape[0]
        e_slot = torch.stack([e[:, i, i * slot:(i + 1) * slot] for i in range(F)], dim=1)
        qk = torch.einsum("bfs,fhes->bfhe", e_slot, A) + a  # (B, F, H, E)
        scores = torch.bmm(qk.reshape(B, F * H, e.shape[2]), e.transpose(1, 2))  # (B, F*H, F)
        alpha = torch.softmax(scores, dim=-1).view(B, F, H, F)
        ge = torch.matmul(e, g.t()).view(B, F, F, H)  # [b, j, i, h] = g_ih . e_j
        pre = torch.einsum("bihj,bjih->bi", alpha, ge) + const
        if self.cfg.residual:
            pre = pre + (e * hw).sum(-1)
        return torch.tanh(pre) @ self.w

    @torch.no_grad()
    def score(self, features: dict[str, torch.Tensor]) -> np.ndarray:
        """Eval-mode rewards (P,) as float64 numpy (leaves the module's mode unchanged)."""
        was = self.training
        self.eval()
        try:
            return self.forward(features).double().numpy()
        finally:
            self.train(was)


def set_torch_threads(n: int | None) -> None:
    """Process-wide torch intra-op threads (None or 0: leave them): the network is tiny, and
    intra-op threads on a busy machine made plan calls 50x slower."""
    if n:
        torch.set_num_threads(int(n))


def count_parameters(model: nn.Module) -> int:
    """Trainable parameters."""
    return int(sum(p.numel() for p in model.parameters() if p.requires_grad))


def untrained_model(seed: int = 0, cfg: ModelConfig | None = None,
                    feature_cfg: FeatureConfig | None = None) -> ScoringNetwork:
    """A deterministic randomly-initialised model in eval mode (global RNG untouched)."""
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        model = ScoringNetwork(cfg, feature_cfg)
    return model.eval()


def _plain(x):
    """meta made loadable with ``weights_only=True``: numpy values, paths, tuples -> Python."""
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, (Path, str)):  # str subclasses too (e.g. torch.__version__)
        return str(x)
    if hasattr(x, "to_dict"):
        return _plain(x.to_dict())
    return x


def save_checkpoint(path, model: ScoringNetwork, cfg: ModelConfig | None = None,
                    feature_cfg: FeatureConfig | None = None, meta: dict | None = None,
                    trained: bool | None = None) -> Path:
    """torch.save a dict: state_dict, model/feature configs as dicts, meta, trained flag.

    ``trained`` defaults to ``meta.get("trained", True)``. ``meta`` is converted to plain
    Python values (numpy scalars / arrays, paths, tuples, configs) since loading uses
    ``weights_only=True``.
    """
    cfg = cfg or model.cfg
    feature_cfg = feature_cfg or model.feature_cfg
    meta = _plain(dict(meta or {}))
    if trained is None:
        trained = bool(meta.pop("trained", True))
    else:
        meta.pop("trained", None)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save({
        "format": CHECKPOINT_FORMAT,
        "state_dict": {k: v.detach().cpu() for k, v in model.state_dict().items()},
        "model_config": cfg.to_dict(),
        "feature_config": feature_cfg.to_dict(),
        "meta": meta,
        "trained": bool(trained),
    }, path)
    return path


def load_checkpoint(path) -> tuple[ScoringNetwork, dict]:
    """The model (eval mode) and meta; meta also gets 'trained', 'model_config' and
    'feature_config' (as ModelConfig / FeatureConfig objects). A file that is not a readable
    checkpoint of this format (truncated, random bytes, another model) is a PlannerConfigError."""
    ck = read_checkpoint(path)
    model = ScoringNetwork(ck.model_config, ck.feature_config)
    try:
        model.load_state_dict({k: torch.from_numpy(v) for k, v in ck.state.items()})
    except RuntimeError as err:  # missing / unexpected keys, other shapes
        raise PlannerConfigError(f"checkpoint {path}: not a readable DriveIRL checkpoint "
                                 f"({type(err).__name__})") from None
    model.eval()
    meta = dict(ck.meta)
    meta.update(trained=ck.trained, model_config=ck.model_config, feature_config=ck.feature_config)
    return model, meta


def collate_features(batch: list[dict]):
    """Concatenate per-scene feature dicts (arrays or tensors) along proposals: (sum P, L, D)
    tensors per feature and the scene index (sum P,) int64 of every row (for the per-scene
    softmax of the trainer)."""
    keys = list(batch[0].keys())
    out = {k: torch.cat([torch.as_tensor(b[k]) for b in batch], dim=0) for k in keys}
    index = torch.cat([torch.full((b[keys[0]].shape[0],), i, dtype=torch.long)
                       for i, b in enumerate(batch)])
    return out, index
