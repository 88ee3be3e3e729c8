"""Numpy inference of the base ``ScoringNetwork`` in eval mode (the planner's scorer).

The same function as ``ScoringNetwork.forward`` in eval mode, without torch's per-op dispatch
(about 1.7 ms per plan call even for one proposal). ``NumpyScorer`` rearranges the weights
once:

* BatchNorm (eval: an affine map per input channel) is x - mean, the rest folded into the
  LSTM input weights; the biases are folded into the recurrent and feed-forward weights (the
  state carries a row of ones).
* All feature LSTMs run in one loop, right-aligned in time: features sorted by length, a
  feature of length L joins at step T - L from the zero state (T the longest length), so a
  step is one stacked (n, 4H, H + 1) x (n, H + 1, B) matmul over the n features active by
  then, batch last (the gates are contiguous blocks). The input projections x W_ih of all
  steps are one matmul per feature before the loop. Gates use sigmoid(z) = 1 / (1 + exp(-z))
  and tanh(z) = 2 sigmoid(2 z) - 1 with the signs and factors in the weights: one exp for
  the four gates. The gates and the cell update are one compiled kernel (``_lstm_cell``,
  ``jit.exp_inplace``'s vectorised float32 exp; the cell's tanh from exp(2 c) where |c| >= 0.625,
  Cephes' polynomial below, so small values keep their relative accuracy).
* Steps whose inputs are the same in every row so far (past_coupling's ego past) run on one
  row; identical proposals are scored once (exact ties stay ties: a BLAS result can depend
  on the row's position in the batch).
* Attention and heads use the reassociated form of ``ScoringNetwork._forward_fused`` (weight
  products precomputed), generalised to unmasked queries (a query reads every embedding
  channel); the query bias and the residual's head terms ride along as extra columns of the
  value-side matmul.

Supported: arch "base" with any ``FeatureConfig`` (disabled features, other lengths),
``input_norm``, ``attention_mask`` and ``residual`` on or off, other widths and head counts.
``supports(cfg)`` is False for the "monofeature_fc" and "siloed_fc" ablations: the planner
scores those with torch. float32 like torch: on the tests' random features (scores of
magnitude ~10) ours is up to 6.7e-6 off the float64 network, torch's float32 up to 5.6e-6; in
float64 (``dtype``) it gives the float64 torch model's scores to ~1e-14. No torch import: the
planner builds it from ``checkpoint.read_checkpoint``'s arrays.

The planner calls ``limit_blas_threads`` (its ``torch_threads``): numpy's BLAS would otherwise
spread the larger matmuls over every core.
"""
from __future__ import annotations

import numpy as np
from threadpoolctl import threadpool_limits

from driveirl.planning.checkpoint import BN_EPS, ModelConfig
from driveirl.planning.features import FeatureConfig
from driveirl.planning.jit import exp_inplace, kernel


def limit_blas_threads(n: int) -> None:
    """Cap numpy's BLAS threads process-wide (threadpoolctl), like ``torch.set_num_threads``:
    the scorer's matmuls are small, and on a busy machine a multi-threaded one waits for
    descheduled workers (measured: scoring 3-4x slower)."""
    threadpool_limits(limits=int(n), user_api="blas")


def supports(cfg: ModelConfig) -> bool:
    """Whether ``NumpyScorer`` can run this architecture."""
    return cfg.arch == "base"


class _Params:
    """A state dict's float64 arrays, each checked against the shape the architecture needs
    (a checkpoint of another shape fails here with the parameter's name, as torch's
    ``load_state_dict`` would)."""

    def __init__(self, state: dict):
        self.state = state

    def __call__(self, key: str, *shape: int) -> np.ndarray:
        if key not in self.state:
            raise ValueError(f"parameter {key!r} is missing")
        x = np.asarray(self.state[key], np.float64)
        if x.shape != shape:
            raise ValueError(f"parameter {key!r}: shape {x.shape}, expected {shape}")
        return x


def _norm_affine(p: _Params, cfg: ModelConfig, name: str, d: int):
    """Eval-mode input normalisation of one feature as (x - mean) * scale + shift, each (D,)."""
    if not cfg.input_norm:
        return np.zeros(d), np.ones(d), np.zeros(d)
    key = f"norm.{name}.bn."
    scale = p(key + "weight", d) / np.sqrt(p(key + "running_var", d) + BN_EPS)
    return p(key + "running_mean", d), scale, p(key + "bias", d)


def _lstm_weights(p: _Params, name: str, H: int, d: int, scale: np.ndarray, shift: np.ndarray):
    """One LSTM in the form ``NumpyScorer._step`` runs, on x - mean with the rest of the
    normalisation folded in: W_ih (4H, D) and (W_hh | b) (4H, H + 1), for the state (h, 1);
    gate rows (i, f, o, g) times (-1, -1, -1, -2), so that 1 / (1 + exp(row)) is sigmoid(z) for
    i, f, o and sigmoid(2 z) = (1 + tanh(z)) / 2 for g. (Folding the mean in too would cancel
    badly in float32 where the variance is ~0: scale ~ 1 / sqrt(eps).)"""
    key = f"lstm.{name}."
    order = np.r_[0:2 * H, 3 * H:4 * H, 2 * H:3 * H]  # torch's (i, f, g, o) -> (i, f, o, g)
    k = np.r_[np.full(3 * H, -1.0), np.full(H, -2.0)][:, None]
    w_ih = p(key + "weight_ih_l0", 4 * H, d)[order]
    b = (p(key + "bias_ih_l0", 4 * H) + p(key + "bias_hh_l0", 4 * H))[order] + w_ih @ shift
    return k * w_ih * scale, k * np.c_[p(key + "weight_hh_l0", 4 * H, H)[order], b]


def _common_steps(xt: np.ndarray) -> int:
    """How many leading steps of a (D, L, B) sequence are the same in all B rows."""
    differs = (xt != xt[..., :1]).any(axis=2).any(axis=0)  # (L,)
    return int(np.argmax(np.append(differs, True)))


def _attention_weights(p: _Params, c: ModelConfig, model_names: tuple[str, ...], names: tuple[str, ...]):
    """Weight products of the reassociated attention + heads (model.py), features in ``names``
    order: query channels (F, S), A (F, S, H*E), G (E, F*H + H [+ F]): the value side g, the
    query bias side a, then the heads' weights when residual; const (F,)."""
    F = len(names)
    E, H = c.embed_dim, c.num_heads
    d = E // H
    pos = [model_names.index(n) for n in names]  # each feature's query slot
    slot = E // F
    chans = np.array([np.arange(i * slot, (i + 1) * slot) if c.attention_mask else np.arange(E)
                      for i in pos])  # (F, S)
    W, b = p("attn.in_proj_weight", 3 * E, E), p("attn.in_proj_bias", 3 * E)
    Wq, Wk, Wv = (W[k * E:(k + 1) * E].reshape(H, d, E) for k in range(3))
    bq, bv = b[:E].reshape(H, d), b[2 * E:].reshape(H, d)
    scale = 1.0 / np.sqrt(d)
    # A[i, s, h, e] = (Wk^h^T Wq^h)[e, chans_i[s]] / sqrt(d); a[h] = Wk^h^T bq^h / sqrt(d)
    A = np.einsum("hde,hdfs->fshe", Wk, Wq[:, :, chans]) * scale
    a = np.einsum("hde,hd->he", Wk, bq) * scale
    hw = np.stack([p(f"head.{n}.weight", 1, E)[0] for n in names])  # (F, E)
    hb = np.array([p(f"head.{n}.bias", 1)[0] for n in names])
    u = hw @ p("attn.out_proj.weight", E, E)  # (F, E): W_o^T h_i
    g = np.einsum("fhd,hde->fhe", u.reshape(F, H, d), Wv).reshape(F * H, E)
    const = hw @ p("attn.out_proj.bias", E) + hb + (u.reshape(F, H, d) * bv).sum((1, 2))
    G = np.concatenate([g, a, hw] if c.residual else [g, a])
    return chans, A.reshape(F, -1, H * E), G.T, const


def _ff_weights(p: _Params, c: ModelConfig, names: tuple[str, ...], chans: np.ndarray) -> np.ndarray:
    """The feed-forward layers on (h, 1), each with its query channels again: (F, H + 1, E + S)."""
    H, E = c.lstm_hidden, c.embed_dim
    w = np.stack([np.r_[p(f"ff_in.{n}.0.weight", E, H).T, p(f"ff_in.{n}.0.bias", E)[None]] for n in names])
    return np.concatenate([w, np.take_along_axis(w, chans[:, None], 2)], 2)


class NumpyScorer:
    """Eval-mode rewards of a base ``ScoringNetwork``: ``scorer(features) -> (B,) float64``
    for a dict of (B, L_i, D_i) arrays or CPU tensors (``compute_features``' output).

    Built from the architecture, the features and a state dict of numpy arrays (e.g.
    ``checkpoint.read_checkpoint``'s: no torch needed), or from a torch model (``from_model``).
    """

    def __init__(self, cfg: ModelConfig, feature_cfg: FeatureConfig, state: dict, dtype=np.float32):
        if not supports(cfg):
            raise ValueError(f"NumpyScorer: arch {cfg.arch!r} is not supported")
        shapes = feature_cfg.shapes()
        model_names = tuple(shapes)
        self.names = tuple(sorted(model_names, key=lambda n: -shapes[n][0]))  # stable: ties keep order
        T = shapes[self.names[0]][0]
        self.starts = np.array([T - shapes[n][0] for n in self.names])  # (F,) step each feature joins
        self.active = np.searchsorted(self.starts, np.arange(T), side="right")  # (T,) features live
        p = _Params(state)
        norm = [_norm_affine(p, cfg, n, shapes[n][1]) for n in self.names]
        lstm = [_lstm_weights(p, n, cfg.lstm_hidden, shapes[n][1], scale, shift)
                for n, (_, scale, shift) in zip(self.names, norm)]
        chans, A, G, const = _attention_weights(p, cfg, model_names, self.names)
        self.dtype = dtype
        self.mean = [self._cast(mean[:, None, None]) for mean, _, _ in norm]  # (D, 1, 1)
        self.w_ih = [self._cast(w) for w, _ in lstm]  # (4H, D)
        self.w_hb = self._cast(np.stack([w for _, w in lstm]))  # (F, 4H, H + 1)
        self.w_ff = self._cast(_ff_weights(p, cfg, self.names, chans))
        self.A, self.G, self.const = self._cast(A), self._cast(G), self._cast(const)
        self.w = self._cast(p("w", len(model_names))[[model_names.index(n) for n in self.names]])
        self.embed_dim, self.heads, self.residual = cfg.embed_dim, cfg.num_heads, cfg.residual

    @classmethod
    def from_model(cls, model, dtype=np.float32) -> "NumpyScorer":
        """A snapshot of a torch ``ScoringNetwork``'s weights (rebuild it after changing them)."""
        state = {k: v.detach().cpu().double().numpy() for k, v in model.state_dict().items()}
        return cls(model.cfg, model.feature_cfg, state, dtype)

    def _cast(self, x: np.ndarray) -> np.ndarray:
        return np.ascontiguousarray(x, dtype=self.dtype)

    def __call__(self, features: dict) -> np.ndarray:
        xs, inverse = self._distinct_rows(features)
        with np.errstate(over="ignore"):  # exp overflowing to inf is a gate saturating: 0
            r = np.tanh(self._pre_activation(self._embed(self._lstm_last(xs)))) @ self.w
        return r.astype(np.float64)[inverse]

    def _distinct_rows(self, features: dict) -> tuple[list[np.ndarray], np.ndarray]:
        """The distinct proposals' features, in ``names`` order, and each proposal's index among
        them: identical proposals score identically (ties stay exact ties, while a BLAS result
        may depend on the row's position in the batch)."""
        xs = [np.asarray(features[n], self.dtype) for n in self.names]
        rows = np.concatenate([x.reshape(len(x), x.shape[1] * x.shape[2]) for x in xs], axis=1)
        keys = rows.view(np.dtype((np.void, rows.shape[1] * rows.itemsize))).ravel()
        _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
        if len(first) == len(keys):  # all distinct: keep the order, skip the copies
            return xs, np.arange(len(keys))
        return [x[first] for x in xs], inverse

    def _lstm_last(self, xs: list[np.ndarray]) -> np.ndarray:
        """Last hidden state of every feature's LSTM, with a row of ones: (h, 1) (F, H + 1, B),
        from the (B, L, D) inputs. While every row has had the same inputs (the ego's past in
        past_coupling) only row 0 is run."""
        F, H4, H1 = self.w_hb.shape
        H, T, B = H1 - 1, len(self.active), len(xs[0])
        xz = np.empty((F, H4, T * B), self.dtype)  # x W_ih, columns (step, row)
        common = T  # steps with the same inputs in every row
        for k, x in enumerate(xs):
            xt = np.subtract(x.transpose(2, 1, 0), self.mean[k], order="C")  # (D, L, B)
            np.matmul(self.w_ih[k], xt.reshape(len(xt), -1), out=xz[k, :, self.starts[k] * B:])
            if self.starts[k] < common:
                common = min(common, self.starts[k] + _common_steps(xt))
        h = np.zeros((F, H1, B), self.dtype)
        h[:, H] = 1.0
        c = np.zeros((F, H, B), self.dtype)
        steps = list(enumerate(self.active))
        for t, n in steps[:common]:
            self._step(xz[:n, :, t * B:t * B + 1], h[:n, :, :1], c[:n, :, :1])
        h[..., 1:], c[..., 1:] = h[..., :1], c[..., :1]
        for t, n in steps[common:]:
            self._step(xz[:n, :, t * B:(t + 1) * B], h[:n], c[:n])
        return h

    def _step(self, xz: np.ndarray, h: np.ndarray, c: np.ndarray) -> None:
        """One LSTM step of n features in place on (h, 1) (n, H + 1, b) and the half cell state
        c / 2 (n, H, b); xz (n, 4H, b): the recurrent matmul here, the rest in ``_lstm_cell``."""
        _lstm_cell(np.matmul(self.w_hb[:len(h)], h), xz, c, h)

    def _embed(self, h: np.ndarray) -> np.ndarray:
        """Attention embeddings e_i = ReLU(h_i W_ff + b), then e_i's query channels, from (h, 1)
        (F, H + 1, B): (F, B, E + S)."""
        e = np.matmul(h.transpose(0, 2, 1), self.w_ff)
        return np.maximum(e, 0.0, out=e)

    def _pre_activation(self, eq: np.ndarray) -> np.ndarray:
        """Every head's input h_i . z_i + c_i (B, F) (model.py's fused form); eq from ``_embed``."""
        F, B, _ = eq.shape
        E, H = self.embed_dim, self.heads
        e, q = eq[..., :E], eq[..., E:]
        qk = np.empty((B, F, H * E), self.dtype)  # [b, i, h*E + e]
        np.matmul(q, self.A, out=qk.transpose(1, 0, 2))
        # [j, b, i*H + h] = g_ih . e_j, then a_h . e_j, then head_j . e_j
        ge = (e.reshape(F * B, E) @ self.G).reshape(F, B, self.G.shape[1])
        scores = np.empty((F, B, F * H), self.dtype)  # [j, b, i*H + h]: the softmax axis first
        np.matmul(e.transpose(1, 0, 2), qk.reshape(B, F * H, E).transpose(0, 2, 1),
                  out=scores.transpose(1, 0, 2))
        by_head = scores.reshape(F, B, F, H)
        by_head += ge[:, :, None, F * H:F * H + H]
        scores -= scores.max(axis=0)
        np.exp(scores, out=scores)
        scores /= scores.sum(axis=0)
        scores *= ge[..., :F * H]
        pre = by_head.sum(axis=(0, 3))
        pre += self.const
        if self.residual:
            i = np.arange(F)
            pre += ge[i, :, F * H + H + i].T  # e_i . head_i
        return pre


@kernel("float32(float32, float32)", "float64(float64, float64)")
def _tanh(x, e2x):
    """tanh(x) given exp(2 x): 1 - 2 / (1 + exp(2 x)) where |x| >= 0.625, and below it Cephes'
    tanhf polynomial (x + x^3 P(x^2), accurate to float32 rounding; the first form loses the
    relative accuracy of small values). Both are computed: a select, so that loops vectorise."""
    z = x * x
    small = x + x * z * ((((np.float32(-5.70498872745e-3) * z + np.float32(2.06390887954e-2)) * z
                           - np.float32(5.37397155531e-2)) * z + np.float32(1.33314422036e-1)) * z
                         - np.float32(3.33332819422e-1))
    big = np.float32(1.0) - np.float32(2.0) / (np.float32(1.0) + e2x)
    return small if abs(x) < np.float32(0.625) else big


@kernel(*(f"void({t}[:, :, ::1], {t}[:, :, :], {t}{s}, {t}{s})" for t in ("float32", "float64")
          for s in ("[:, :, ::1]", "[:, :, :]")))  # the state contiguous (every row), or not (one)
def _lstm_cell(u, xz, c, h):
    """The gates and the cell update of one LSTM step, fused (one pass instead of ten numpy
    calls): u (n, 4H, b) the recurrent pre-activations, plus xz; then i, f, o = 1 / (1 + exp(u))
    and sigmoid(2 z_g) = (1 + g) / 2 likewise (the signs and factors are in the weights),
    c / 2 <- f c / 2 + i g / 2 and h = o tanh(c) (``_tanh``, from exp(4 c / 2))."""
    n, H4, b = u.shape
    H = H4 // 4
    for k in range(n):
        for j in range(H4):
            for r in range(b):
                u[k, j, r] += xz[k, j, r]
    exp_inplace(u)
    e = np.empty_like(c)
    one, half = np.float32(1.0), np.float32(0.5)
    for k in range(n):
        for j in range(H):
            for r in range(b):
                i = one / (one + u[k, j, r])
                f = one / (one + u[k, H + j, r])
                g = one / (one + u[k, 3 * H + j, r]) - half
                cn = c[k, j, r] * f + g * i
                c[k, j, r] = cn
                e[k, j, r] = np.float32(4.0) * cn
    exp_inplace(e)
    exact = c.itemsize != 4  # float64, the reference mode: libm's tanh
    for k in range(n):
        for j in range(H):
            for r in range(b):
                x = c[k, j, r] * np.float32(2.0)
                t = np.tanh(x) if exact else _tanh(x, e[k, j, r])
                h[k, j, r] = t / (one + u[k, 2 * H + j, r])
