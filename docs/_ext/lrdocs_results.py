"""The result files of the command line, produced for real and described (no Sphinx needed).

:data:`COMMANDS` holds one tiny invocation per command (spans of a fraction of a second,
a handful of speeds); :func:`produce` runs it in-process (typer's test runner) in a temporary
folder once per process, and :func:`describe_file` reads back what it wrote: a NetCDF file or
Zarr store as an xarray Dataset (dimensions, coordinates, variables with units, attributes),
a CSV file's header, a JSON file's keys. The reference pages are therefore generated from
files the current code wrote, so they cannot drift from it.

:data:`FILES` names every file pattern the commands write with the command that writes it;
``tests/test_docs.py`` checks it against the ``o.netcdf(...)`` calls of ``liquidrotor.cli``.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

__all__ = ["COMMANDS", "FILES", "describe_file", "produce"]

#: command key -> arguments after ``liquidrotor`` (``{out}`` the output folder, ``{tmp}`` its
#: parent). Tiny on purpose: the files have the same variables as those of a full run.
COMMANDS: dict[str, list[str]] = {
    "runup": ["runup", "--t-end", "0.3", "--f0", "600", "--snapshot", "603Hz", "--jobs", "1",
              "-v", "empty", "--out", "{out}"],
    "runup-contact": ["runup", "--t-end", "0.2", "--f0", "850", "--contact", "--jobs", "1",
                      "-v", "empty", "--out", "{out}"],
    "linear": ["linear", "-v", "empty", "--n", "8", "--out", "{out}"],
    "campbell": ["campbell", "-v", "empty", "--n", "6", "--speed-min", "100Hz", "--speed-max",
                 "800Hz", "--out", "{out}"],
    "unbalance": ["unbalance", "-v", "empty", "--method", "linear", "--n", "8", "--out",
                  "{out}"],
    "unbalance-nonlinear": ["unbalance", "-v", "empty", "--method", "nonlinear", "--speed-min",
                            "2.0", "--speed-max", "2.3", "--out", "{out}"],
    "coefficients": ["coefficients", "--n", "5", "--speed-max", "1000Hz", "--out", "{out}"],
    "bifurcation": ["bifurcation", "-v", "filled", "--omega-max", "2.6", "--out", "{out}"],
    "ns-curve": ["ns-curve", "-v", "filled", "--omega-max", "2.6", "--kind", "PD", "--factor",
                 "1.05", "--out", "{out}"],
    "hysteresis": ["hysteresis", "--f-min", "405", "--f-max", "425", "--rate", "20", "--hold",
                   "0.2", "--out", "{out}"],
    "sweep": ["sweep", "{tmp}/spec.toml", "--workers", "1", "--out", "{out}"],
    "liquid": ["liquid", "{tmp}/water.toml", "--n", "12", "--factor", "1.0", "--evaluations",
               "60", "--out", "{out}"],
    "bearing": ["bearing", "--b-over-r", "0.5", "--out", "{out}"],
    "modes": ["modes", "example:friswell", "--speed", "4000rpm", "--out", "{out}"],
    "stability": ["stability", "example:friswell-journal", "--speed-min", "1000rpm",
                  "--speed-max", "3000rpm", "--n", "2", "--out", "{out}"],
    "equilibrium": ["equilibrium", "example:friswell-journal", "--speed", "1500rpm", "--out",
                    "{out}"],
    "campbell-general": ["campbell", "example:friswell", "--speed-max", "4000rpm", "--n", "3",
                         "--out", "{out}"],
    "unbalance-general": ["unbalance", "example:friswell", "--imbalance", "n2:1e-4",
                          "--speed-max", "3000rpm", "--n", "4", "--out", "{out}"],
    "coefficients-general": ["coefficients", "example:friswell-journal", "--speed-min",
                             "1000rpm", "--speed-max", "2000rpm", "--n", "2", "--out", "{out}"],
    "runup-general": ["runup", "example:friswell-journal", "--t-end", "0.05", "--f0", "25",
                      "--rate", "0", "--fs-out", "2000", "--out", "{out}"],
    "bifurcation-general": ["bifurcation", "{tmp}/rotor.toml", "--speed-min", "120",
                            "--speed-max", "160", "--out", "{out}"],
    "ns-curve-general": ["ns-curve", "{tmp}/rotor.toml", "--kind", "PD", "--param", "film.0.C",
                         "--factor", "1.2", "--speed-min", "120", "--speed-max", "160",
                         "--max-points", "3", "--out", "{out}"],
    "hysteresis-general": ["hysteresis", "example:friswell-journal", "--f-min", "20", "--f-max",
                           "22", "--rate", "10", "--hold", "0.1", "--out", "{out}"],
    "liquid-ring": ["liquid", "{tmp}/ring.toml", "--f-min", "5", "--f-max", "60", "--n", "6",
                    "--out", "{out}"],
}  # fmt: skip

#: A small general rotor with an imbalance on two short journal bearings (its oil-whirl onset
#: near 137 Hz), and one with a liquid ring on a disk.
_ROTOR = ('[nodes]\na = 0.0\nb = "0.5 m"\n[[shaft]]\nleft = "a"\nright = "b"\n'
          'd_out = "100 mm"\n[[disk]]\nnode = "a"\nm = 5.0\nId = 0.01\nIp = 0.02\n'
          'imbalance = 1e-5\n[[point_mass]]\nnode = "b"\nm = 5.0\n'
          + "".join(f'[[film]]\nnode = "{n}"\nR = "50 mm"\nB = "30 mm"\nC = "0.1 mm"\n'
                    'eta = "0.1 Pa*s"\n' for n in "ab"))
_RING = ('[nodes]\na = 0.0\nb = "0.5 m"\n[[shaft]]\nleft = "a"\nright = "b"\n'
         'd_out = "50 mm"\n[[disk]]\nnode = "b"\nm = 10.0\nId = 0.05\nIp = 0.1\n'
         + "".join(f'[[bearing]]\nnode = "{n}"\nkxx = {k}\nkyy = {k}\ncxx = 100.0\n'
                   'cyy = 100.0\n' for n, k in (("a", 1e7), ("b", 1e6)))
         + '[[liquid]]\nkind = "ring"\nnode = "b"\nm = 1.0\nk = 2e5\nxi = 5.0\nzeta = 0.0\n'
           'R = 0.05\n')  # fmt: skip

#: Inputs some commands read, written beside their output folder.
INPUTS = {
    "sweep": ("spec.toml", '[sweep]\nanalysis = "onset"\nvariants = ["empty", "filled"]\n'
              'store = "{tmp}/store.zarr"\n[parameters]\nsigma = [1.0, 3.0]\n'
              "mass_ratio = [0.5, 1.0]\n[options]\nn = 12\n"),
    "liquid": ("water.toml", "[liquid]\nradius = 0.05\nlength = 0.25\nfilling_ratio = 0.8\n"
               "viscosity = 1e-3\nmass = 0.7515\n"),
    "bifurcation-general": ("rotor.toml", _ROTOR),
    "ns-curve-general": ("rotor.toml", _ROTOR),
    "liquid-ring": ("ring.toml", _RING),
}  # fmt: skip

#: file pattern -> (command key, file written by that invocation). Every result file type of
#: the CLI; ``<variant>``, ``<method>`` and ``<model>`` stand for the names in the file name.
FILES: dict[str, tuple[str, str]] = {
    "runup_<variant>.nc": ("runup", "runup_empty.nc"),
    "linear_<variant>.nc": ("linear", "linear_empty.nc"),
    "campbell_<variant>.nc": ("campbell", "campbell_empty.nc"),
    "unbalance_<variant>_<method>.nc": ("unbalance", "unbalance_empty_linear.nc"),
    "coefficients_<variant>_<model>.nc": ("coefficients", "coefficients_filled_short.nc"),
    "coefficients_<variant>_<model>.csv": ("coefficients", "coefficients_filled_short.csv"),
    "branch_<variant>.nc": ("bifurcation", "branch_filled.nc"),
    "curve_<variant>.nc": ("ns-curve", "curve_filled.nc"),
    "hysteresis_<variant>.nc": ("hysteresis", "hysteresis_empty.nc"),
    "branch_<kind>_<variant>.nc": ("hysteresis", "branch_whirl_empty.nc"),
    "sweep.nc": ("sweep", "sweep.nc"),
    "<store>.zarr": ("sweep", "../store.zarr"),
    "continuum.nc": ("liquid", "continuum.nc"),
    "static_<model>.nc": ("bearing", "static_finite.nc"),
    "comparison.json": ("reproduce", "comparison.json"),
    "modes.nc": ("modes", "modes.nc"),
    "stability.nc": ("stability", "stability.nc"),
    "equilibrium.nc": ("equilibrium", "equilibrium.nc"),
    "campbell.nc": ("campbell-general", "campbell.nc"),
    "unbalance.nc": ("unbalance-general", "unbalance.nc"),
    "coefficients.nc": ("coefficients-general", "coefficients.nc"),
    "coefficients.csv": ("coefficients-general", "coefficients.csv"),
    "runup_structure.nc": ("runup-general", "runup_structure.nc"),
    "branch_structure.nc": ("bifurcation-general", "branch_structure.nc"),
    "curve_structure.nc": ("ns-curve-general", "curve_structure.nc"),
    "hysteresis_structure.nc": ("hysteresis-general", "hysteresis_structure.nc"),
    "ring.nc": ("liquid-ring", "ring.nc"),
}

#: Produced through the Python API (the command has no option short enough for a build).
API_RUNS = {
    "reproduce": ("liquidrotor reproduce --quick --out results/reproduce",
                  dict(quick=True, t_end_quick=0.3, omega_range=(2.0, 2.4),
                       sigma_factor_quick=1.05, jobs=1)),
}  # fmt: skip

_done: dict[str, Path] = {}
_root: list[Path] = []


def produce(key: str) -> Path:
    """Run the command :data:`COMMANDS` [key] once per process; its output folder."""
    if key in _done:
        return _done[key]
    from typer.testing import CliRunner

    from liquidrotor.cli import app

    if not _root:
        _root.append(Path(tempfile.mkdtemp(prefix="lrdocs-results-")))
    tmp = _root[0] / key
    tmp.mkdir(parents=True, exist_ok=True)
    out = tmp / "out"
    if key in INPUTS:
        name, text = INPUTS[key]
        (tmp / name).write_text(text.replace("{tmp}", str(tmp)))
    if key in API_RUNS:
        import liquidrotor as lr

        lr.reproduce(out=out, **API_RUNS[key][1])
        _done[key] = out
        return out
    args = [a.replace("{out}", str(out)).replace("{tmp}", str(tmp)) for a in COMMANDS[key]]
    res = CliRunner().invoke(app, args)
    if res.exit_code != 0:
        raise RuntimeError(f"liquidrotor {' '.join(COMMANDS[key])} failed ({res.exit_code}):\n"
                           f"{res.output}\n{res.exception!r}")  # fmt: skip
    _done[key] = out
    return out


def command_line(key: str) -> str:
    """The invocation as a user would type it (output folder ``results/...``)."""
    if key in API_RUNS:
        return API_RUNS[key][0]
    args = [a.replace("{out}", f"results/{key}").replace("{tmp}/", "") for a in COMMANDS[key]]
    return "liquidrotor " + " ".join(args)


def written(key: str) -> list[str]:
    """Names of the files the invocation wrote (sorted)."""
    return sorted(p.name for p in produce(key).iterdir() if not p.name.startswith("."))


def describe_file(path: Path) -> dict:
    """What a result file holds: ``{"kind": "dataset", ...}`` (NetCDF, Zarr), csv or json."""
    import xarray as xr
    from lrdocs_tables import describe_dataset

    path = Path(path)
    if path.suffix == ".nc":
        with xr.open_dataset(path) as ds:
            return {"kind": "dataset", **describe_dataset(ds)}
    if path.suffix == ".zarr":
        return {"kind": "dataset", **describe_store(path)}
    if path.suffix == ".csv":
        return {"kind": "csv", "columns": path.read_text().splitlines()[0].split(",")}
    if path.suffix == ".json":
        data = json.loads(path.read_text())
        first = data[0] if isinstance(data, list) and data else data
        return {"kind": "json", "keys": sorted(first) if isinstance(first, dict) else []}
    raise ValueError(f"no description for {path.name}")


def describe_store(path: Path) -> dict:
    """A sweep's Zarr store (written point by point with zarr, not through xarray): its
    arrays over (variant, point) and the group's attributes."""
    import zarr

    root = zarr.open_group(str(path), mode="r")
    arrays = []
    for name, arr in sorted(root.arrays()):
        dims = "coordinate" if name.startswith("coord_") else "variant, point"
        arrays.append({"name": name, "dims": f"{dims} {tuple(arr.shape)}", "dtype": str(arr.dtype),
                       "units": str(arr.attrs.get("units", "")),
                       "description": ""})  # fmt: skip
    attrs = []
    for k, v in root.attrs.items():
        text = v if isinstance(v, str) else repr(v)
        attrs.append({"name": k, "type": type(v).__name__,
                      "example": text if len(text) <= 90 else text[:87] + "..."})  # fmt: skip
    return {"dims": {}, "coords": [], "data_vars": arrays, "attrs": attrs}
