import math

import numpy as np
import pytest


@pytest.fixture
def rng():
    return np.random.default_rng(20140723)


def deg(x):
    return math.radians(x)
