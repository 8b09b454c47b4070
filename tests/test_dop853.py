"""The project's DOP853 tableau (rslip/dop853.py) against scipy's public DOP853 and the order conditions."""
import math

import numpy as np
import pytest
from scipy.integrate import DOP853

from rslip import dop853


def _pendulum(y):
    return np.array([y[1], -math.sin(y[0]) - 0.1 * y[1]])


@pytest.mark.parametrize("h", [0.05, 0.3])
def test_one_step_and_dense_output_equal_scipy(h):
    y0 = np.array([1.0, 0.3])
    s = DOP853(lambda t, y: _pendulum(y), 0.0, y0, 10.0, first_step=h, max_step=h, rtol=1e-2, atol=1e-2)
    s.step()
    assert s.status == "running" and s.t == pytest.approx(h, rel=0, abs=1e-15)
    y1, f1, err, K = dop853.step(_pendulum, y0, _pendulum(y0), h, 1e-2, 1e-2)
    assert err < 1
    np.testing.assert_allclose(y1, s.y, rtol=0, atol=1e-15)
    ours, theirs = dop853.dense(_pendulum, y0, y1, h, K), s.dense_output()
    for frac in (0.1, 0.37, 0.8):
        np.testing.assert_allclose(ours(frac), theirs(frac * h), rtol=0, atol=1e-15)


def test_order_conditions():
    A, B, C = dop853.A, dop853.B, dop853.C
    n = dop853.N_STAGES
    np.testing.assert_allclose(A[:, :].sum(axis=1)[1:n], C[1:n], atol=1e-14)  # row sums are the nodes
    for q in range(8):  # quadrature conditions of order 8: sum b_i c_i^q = 1 / (q + 1)
        assert B @ C[:n] ** q == pytest.approx(1 / (q + 1), abs=1e-13)
    assert dop853.E3[:n] @ np.ones(n) + dop853.E3[n] == pytest.approx(0, abs=1e-14)  # error estimators: zero sum
    assert dop853.E5.sum() == pytest.approx(0, abs=1e-14)
