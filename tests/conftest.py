"""Test configuration: deterministic property tests.

Hypothesis draws the same examples on every run (``derandomize``), so CI does not fail on an edge
case found by chance; explore further with ``pytest --hypothesis-profile=explore``.
"""

import os

# BLAS/LAPACK on one thread in the tests and in the processes they start: with two xdist workers
# on two cores, OpenBLAS's spinning threads multiplied the CPU of a dense eig of 336 states by
# 17 at load 8 (1.3 s against 0.08 s). Set before numpy loads OpenBLAS; threadpoolctl covers
# a numpy imported earlier (by a plugin).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from hypothesis import settings  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

threadpool_limits(1)

settings.register_profile("default", derandomize=True, deadline=None)
settings.register_profile("explore", derandomize=False, deadline=None, max_examples=2000)
settings.load_profile("default")
