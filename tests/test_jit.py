"""The compiled kernels' elementary functions (driveirl/planning/jit.py) on known values."""
import numpy as np

from driveirl.planning.jit import exp_inplace
from driveirl.planning.scoring import _tanh


def test_exp_float32_is_accurate_and_clamped():
    x = np.concatenate([np.linspace(-87.0, 87.0, 200_001), [0.0, -1e-8, 1e-8, np.log(2.0)]]).astype(np.float32)
    got = x.copy()
    exp_inplace(got.reshape(1, 1, -1))  # the kernel takes the LSTM's (features, gates, rows)
    want = np.exp(x.astype(np.float64))
    assert np.abs(got / want - 1.0).max() < 2.5e-7
    assert got[-4] == 1.0
    big = np.array([-200.0, 200.0], np.float32)
    exp_inplace(big.reshape(1, 1, 2))
    np.testing.assert_allclose(big, np.exp([-87.0, 87.0]).astype(np.float32), rtol=1e-6)


def test_exp_float64_is_libm():
    x = np.linspace(-30.0, 30.0, 1001)
    got = x.copy()
    exp_inplace(got.reshape(1, 1, -1))
    np.testing.assert_array_equal(got, np.exp(x))


def test_exp_of_a_3d_array_in_place():
    x = np.arange(24, dtype=np.float32).reshape(2, 3, 4) / 10.0
    got = x.copy()
    exp_inplace(got)
    np.testing.assert_allclose(got, np.exp(x), rtol=3e-7)


def test_tanh_from_exp_keeps_small_values_accurate():
    x = np.concatenate([np.linspace(-12.0, 12.0, 48_001), np.geomspace(1e-30, 0.6, 500)]).astype(np.float32)
    got = np.array([_tanh(v, np.float32(np.exp(2.0 * np.float64(v)))) for v in x], np.float64)
    want = np.tanh(x.astype(np.float64))
    err = np.abs(got - want)
    assert err.max() < 2e-7
    small = np.abs(x) < 0.625
    assert (err[small] / np.maximum(np.abs(want[small]), 1e-300)).max() < 4e-7  # relative, near 0


def test_kernels_are_compiled_at_import_not_at_the_first_call():
    """A lazily compiled kernel made a fresh process's first plan call seconds long (over the
    takeover monitor's planner timeout): every kernel has its signatures compiled already."""
    from driveirl.planning import prediction, safety, scoring, ttc_feature

    for k in (exp_inplace, _tanh, scoring._lstm_cell, prediction._idm_steps, safety._along,
              safety._wrap, ttc_feature._ttc_search, ttc_feature._sep):
        assert k.signatures and k._can_compile is False, k.__name__  # no lazy compilation left
