"""Benchmark: cost of the compiled bearing force + Jacobian and of the full right-hand side.

The right-hand side is the paper's rotor's structure (``structure_of`` in Table 1's units) as
the forced problem's compiled ``structure_forced_rhs`` integrates it (eq. 15a at constant
omega_bar, time tau = omega t).

Baseline, measured in the same run: the same formulas executed by the Python
interpreter with numpy for the matrix algebra (``bearing_kernel.py_func``, the
undecorated source of the compiled kernel), i.e. what a plain Python/numpy code
of this model costs per call. Medians of repeated timings.

Run:  python bench/bench_core.py
"""

from __future__ import annotations

import math
import statistics
import time

import numpy as np

import liquidrotor as lr
from liquidrotor.analyses.periodic import paper_setup
from liquidrotor.analyses.structure_periodic import _args_at, structure_forced_rhs
from liquidrotor.bearings.short import bearing_kernel


def per_call_ns(fn, n_inner: int, repeats: int = 7) -> float:
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter_ns()
        fn(n_inner)
        samples.append((time.perf_counter_ns() - t0) / n_inner)
    return statistics.median(samples)


def main() -> None:
    p = lr.presets.paper().to_dimensionless()
    w = 4.0
    sys = lr.ConstantSpeedSystem(p, w)
    rng = np.random.default_rng(0)
    z = np.concatenate([rng.uniform(-0.3, 0.3, 6), rng.uniform(-0.1, 0.1, 6)])
    args = _args_at(paper_setup(p), w)
    dz = np.empty(12)
    jac = np.empty((12, 12))
    x, y, u, v = z[0], z[1], z[6], z[7]

    import numba as nb

    @nb.njit(cache=False)
    def loop_force(n, x, y, u, v):
        s = 0.0
        for i in range(n):
            r = bearing_kernel(x + 1e-12 * i, y, u, v, 1.0)
            s += r[0] + r[9]
        return s

    @nb.njit(cache=False)
    def loop_rhs(n, z, args, dz, jac, want):
        s = 0.0
        for i in range(n):
            structure_forced_rhs(1e-9 * i, z, args, dz, jac, want)
            s += dz[7]
        return s

    loop_force(10, x, y, u, v)
    loop_rhs(10, z, args, dz, jac, True)

    # the interpreted baseline: the undecorated source, its helper interpreted too (the
    # compiled loops above were compiled already, so patching the module's globals is safe)
    from liquidrotor.bearings import short as _bearing

    lr.short_bearing_force(0.1, 0.1, 0.0, 0.0)  # compile the batch entry point before patching
    _bearing._antiderivatives = _bearing._antiderivatives.py_func

    def py_kernel(x, y, u, v, w):
        return _bearing._kernel.py_func(x, y, u, v, w, True)

    A, c, minv, b = sys.A, sys.c, sys.minv, sys.imbalance_forcing()
    fb = p.sigma * w  # S_m: the film's force in m g with velocities d/dtau

    def numpy_rhs(tau, z):
        r = py_kernel(z[0], z[1], z[6], z[7], 1.0)
        dz = A @ z + c + (b * complex(math.cos(tau), math.sin(tau))).real
        dz[6:] += minv[:, :2] @ (fb * np.array(r[:2]))
        J = A.copy()
        J[6:, :2] += minv[:, :2] @ (fb * np.array([r[2:4], r[6:8]]))
        J[6:, 6:8] += minv[:, :2] @ (fb * np.array([r[4:6], r[8:10]]))
        return dz, J

    # both implementations agree
    a, Ja = numpy_rhs(0.0, z)
    structure_forced_rhs(0.0, z, args, dz, jac, True)
    assert np.allclose(a, dz) and np.allclose(Ja, jac)

    t_force_nb = per_call_ns(lambda n: loop_force(n, x, y, u, v), 200_000)
    t_force_py = per_call_ns(lambda n: [py_kernel(x, y, u, v, 1.0) for _ in range(n)], 20_000)
    t_rhs_nb = per_call_ns(lambda n: loop_rhs(n, z, args, dz, jac, True), 200_000)
    t_rhs_np = per_call_ns(lambda n: [numpy_rhs(0.0, z) for _ in range(n)], 5_000)
    states = rng.uniform(-0.6, 0.6, (100_000, 4))
    t_batch = per_call_ns(lambda n: lr.short_bearing_force(*states.T), 1, repeats=5) / len(states)

    print("liquidrotor core benchmark (median of repeats, ns per call)")
    print(f"{'':42s}{'compiled':>12s}{'baseline':>12s}{'ratio':>9s}")
    print(
        f"{'bearing force + Jacobian (scalar)':42s}{t_force_nb:12.1f}{t_force_py:12.1f}"
        f"{t_force_py / t_force_nb:8.0f}x"
    )
    print(
        f"{'right-hand side + Jacobian (12 states)':42s}{t_rhs_nb:12.1f}{t_rhs_np:12.1f}"
        f"{t_rhs_np / t_rhs_nb:8.0f}x"
    )
    print(f"{'numpy entry point, per state (1e5 batch)':42s}{t_batch:12.1f}")
    print("baseline: same formulas run by the interpreter, numpy for the matrix algebra")


if __name__ == "__main__":
    main()
