"""The seams of the architecture: the layer rule, and a bearing model added through its protocol.

The layer rule lives in pyproject.toml ([tool.importlinter]) and is checked by import-linter; the
checker itself is tested once on a synthetic package that breaks its contract. The bearing model
defined here uses nothing but the protocol of :mod:`liquidrotor.bearings.base` and runs through
equilibrium, linear analysis, continuation and a run-up without any edit to the package.
"""

import math
import subprocess
import sys
import textwrap
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.bearings import ShortBearing, codes
from liquidrotor.bearings.base import BearingModel, registered_models

ROOT = Path(__file__).resolve().parents[1]


def _lint(config: Path, cwd: Path, pythonpath: Path) -> subprocess.CompletedProcess:
    env = {"PYTHONPATH": str(pythonpath), "PATH": "/usr/bin:/bin"}
    return subprocess.run(
        [sys.executable, "-c", "from importlinter.cli import lint_imports_command as c; c()",
         "--config", str(config), "--no-cache"],
        cwd=cwd, env=env, capture_output=True, text=True, timeout=120,
    )  # fmt: skip


def test_the_package_keeps_its_layer_contract():
    res = _lint(ROOT / "pyproject.toml", ROOT, ROOT / "src")
    assert res.returncode == 0, res.stdout + res.stderr
    assert "BROKEN" not in res.stdout and "KEPT" in res.stdout


def test_the_layer_checker_fails_when_a_lower_layer_imports_a_higher_one(tmp_path):
    pkg = tmp_path / "fakepkg"
    for sub in ("high", "low"):
        (pkg / sub).mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "high" / "__init__.py").write_text("from ..low import thing\n")
    (pkg / "low" / "__init__.py").write_text("thing = 1\n")
    cfg = tmp_path / "contract.toml"
    cfg.write_text(
        textwrap.dedent(
            """
            [tool.importlinter]
            root_package = "fakepkg"
            [[tool.importlinter.contracts]]
            name = "high above low"
            type = "layers"
            layers = ["fakepkg.high", "fakepkg.low"]
            """
        )
    )
    ok = _lint(cfg, tmp_path, tmp_path)
    assert ok.returncode == 0, ok.stdout + ok.stderr
    # now the lower layer imports the higher one (a lazy import inside a function counts too)
    (pkg / "low" / "__init__.py").write_text("thing = 1\n\n\ndef f():\n    from .. import high\n")
    bad = _lint(cfg, tmp_path, tmp_path)
    assert bad.returncode == 1
    assert "BROKEN" in bad.stdout and "fakepkg.low -> fakepkg.high" in bad.stdout


# ------------------------------------------------------------ a model written through the protocol
@dataclass(frozen=True)
class ScaledShortBearing(BearingModel):
    """The short bearing with its film force multiplied by ``factor``.

    Physically the same as the short bearing with the viscosity times ``factor`` (the force is
    eta_B R_B B_B^3 / (2 C^2) f), which is what the tests compare with.
    """

    factor: float = 2.0
    model = "scaled_short_for_tests"
    code = codes.SHORT
    dimensional_parameters = False  # the factor is dimensionless

    def kernel_data(self, *, force_scale, lscale, velocity_scale):
        return np.array([self.factor])

    def static_journal(self, S_m):
        return ShortBearing().static_journal(self.factor * S_m)


@pytest.fixture(scope="module")
def rotors():
    p = lr.presets.paper().variant("empty")
    k = 1.7
    return p.replace(bearing=ScaledShortBearing(k)), p.replace(eta_B=p.eta_B * k)


def test_new_model_equilibrium_and_linear_analysis(rotors):
    scaled, thick = rotors
    for w in (1.5, 3.0, 6.0):
        a, b = lr.equilibrium(scaled, w), lr.equilibrium(thick, w)
        np.testing.assert_allclose(a.x, b.x, rtol=1e-10, atol=1e-13)
        np.testing.assert_allclose(
            lr.linear_eigenvalues(scaled, w), lr.linear_eigenvalues(thick, w), rtol=1e-9
        )
    sa = lr.balanced_stability(scaled, 1.0, 8.0, n=30)
    sb = lr.balanced_stability(thick, 1.0, 8.0, n=30)
    assert sa.omega == pytest.approx(sb.omega, rel=1e-8)
    np.testing.assert_allclose(
        lr.bearing_coefficients(scaled, 3.0).K, lr.bearing_coefficients(thick, 3.0).K, rtol=1e-8
    )


def test_new_model_continuation(rotors):
    scaled, thick = rotors
    ba = lr.continue_periodic(scaled, 2.0, 4.0)
    bb = lr.continue_periodic(thick, 2.0, 4.0)
    assert ba.status == bb.status == "completed"
    assert [b.kind for b in ba.bifurcations] == [b.kind for b in bb.bifurcations]
    for x, y in zip(ba.bifurcations, bb.bifurcations, strict=True):
        assert x.omega == pytest.approx(y.omega, abs=1e-7)
    ds = ba.to_dataset()
    assert "scaled_short_for_tests" in ds.attrs["rotor_bearing"]


def test_new_model_runup_and_toml(rotors, tmp_path):
    scaled, thick = rotors
    kw = dict(t_end=0.05, f0=300.0, rate=100.0, fs_out=2000.0, snapshots=())
    da, db = lr.runup(scaled, **kw), lr.runup(thick, **kw)
    assert da.attrs["status"] == db.attrs["status"] == "completed"
    np.testing.assert_allclose(da.runup["x_B_bar"], db.runup["x_B_bar"], atol=1e-8)
    assert float(da["eps_B"].max()) < 1.0
    # the registry gives the model a [bearing] table
    path = lr.save_rotor(scaled, tmp_path / "scaled.toml")
    back = lr.load_rotor(path)
    assert back.bearing == scaled.bearing and math.isclose(back.eta_B, scaled.eta_B)


def test_a_model_the_dispatcher_does_not_know_fails_loudly():
    @dataclass(frozen=True)
    class Unknown(BearingModel):
        model = "unknown_for_tests"
        code = 97
        dimensional_parameters = False

        def kernel_data(self, *, force_scale, lscale, velocity_scale):
            return np.zeros(1)

        def static_journal(self, S_m):
            return 0.0, 0.0

    p = lr.presets.paper().variant("empty").replace(bearing=Unknown())
    with pytest.raises(TypeError, match="not implemented by the compiled dispatcher"):
        lr.ConstantSpeedSystem(p.to_dimensionless(), 2.0).args()


def test_a_model_without_its_methods_cannot_be_made():
    @dataclass(frozen=True)
    class Incomplete(BearingModel):
        model = "incomplete_for_tests"
        code = codes.SHORT
        dimensional_parameters = False

        def kernel_data(self, *, force_scale, lscale, velocity_scale):
            return np.ones(1)

    with pytest.raises(TypeError, match="static_journal"):
        Incomplete()


def test_a_model_that_does_not_declare_its_conversion_is_refused_at_definition():
    """A model that forgets ``to_dimensionless`` must not hand SI numbers to Table 1's equations.

    Before, it inherited ``return self`` and the dimensionless path read its SI coefficients as
    Table 1's groups (x_B = 2.8e-7 C, an eigenvalue of 6293i). Now the class itself is refused,
    by name, when it is defined.
    """
    with pytest.raises(TypeError, match=r"Forgetful.*dimensional_parameters"):

        @dataclass(frozen=True)
        class Forgetful(BearingModel):
            K: float = 1e7  # N/m, never converted
            model = "forgetful_for_tests"
            code = codes.LINEAR

            def kernel_data(self, *, force_scale, lscale, velocity_scale):
                return np.array([self.K])

            def static_journal(self, S_m):
                return 0.0, 0.0

    with pytest.raises(TypeError, match=r"HalfDone.*does not define rescaled"):

        class HalfDone(BearingModel):
            model = "half_done_for_tests"
            dimensional_parameters = True

            def to_dimensionless(self, m, C, g):
                return self

    assert "forgetful_for_tests" not in registered_models()
    assert "half_done_for_tests" not in registered_models()
    # every model of the package declares it, and those with SI coefficients convert them
    for cls in registered_models().values():
        if cls.dimensional_parameters:
            assert cls.to_dimensionless is not BearingModel.to_dimensionless, cls
