"""A small exact dataset shared by the ground-truth tests (a few dozen records, built once)."""
import pytest

from p3p_classify.groundtruth.datasets import dataset


@pytest.fixture(scope="session")
def small():
    """6 generic, 4 danger-cylinder (double true pose), 3 a0=0 and 2 circumcircle (curve) scenes, with rounding."""
    return (dataset(["generic"], n=6, seed=3) + dataset(["danger-cylinder"], n=4, seed=3)
            + dataset(["a0=0"], n=3, seed=3) + dataset(["circumcircle"], n=2, seed=3))
