"""Shared fixtures of the cavoid pytest suite: the memo's regimes and NumPy
re-implementations of the Clohessy-Wiltshire closed forms (independent of the C++)."""

import numpy as np
import pytest

import cavoid


@pytest.fixture(scope="session")
def leo():
    return cavoid.find_regime("leo")


@pytest.fixture(scope="session")
def geo():
    return cavoid.find_regime("geo")


def np_phi_rv(n, t):
    """Memo Eq. (1), position-from-velocity block, written out directly (1 - cos, not the
    half-angle form the C++ uses)."""
    s, c = np.sin(n * t), np.cos(n * t)
    return np.array(
        [
            [s / n, 2 * (1 - c) / n, 0.0],
            [-2 * (1 - c) / n, (4 * s - 3 * n * t) / n, 0.0],
            [0.0, 0.0, s / n],
        ]
    )


def np_phi_vv(n, t):
    s, c = np.sin(n * t), np.cos(n * t)
    return np.array([[c, 2 * s, 0.0], [-2 * s, 4 * c - 3, 0.0], [0.0, 0.0, c]])


def np_phi_rr(n, t):
    s, c = np.sin(n * t), np.cos(n * t)
    return np.array([[4 - 3 * c, 0.0, 0.0], [6 * (s - n * t), 1.0, 0.0], [0.0, 0.0, c]])


def np_phi_vr(n, t):
    s, c = np.sin(n * t), np.cos(n * t)
    return np.array([[3 * n * s, 0.0, 0.0], [-6 * n * (1 - c), 0.0, 0.0], [0.0, 0.0, -n * s]])


def np_box_exit_min_dv(n, t, half_size_m):
    """The box-exit minimum min_i p_i / |a_i| (a_i row i of Phi_rv) and its axis."""
    rows = np.linalg.norm(np_phi_rv(n, t), axis=1)
    cost = np.asarray(half_size_m) / rows
    return cost.min(), int(cost.argmin())
