"""Result files: NetCDF written compressed (zlib with the byte shuffle), values bit for bit."""

import netCDF4
import numpy as np
import xarray as xr

import liquidrotor as lr


def _dataset():
    """A result-like Dataset: smooth and random floats, NaN/inf/-0/subnormals, integers, flags,
    a 2-d block, a string variable, a scalar, and omega_bar with the rotor's clearance."""
    rng = np.random.default_rng(7)
    t = np.linspace(0.0, 1.0, 4001)
    odd = np.array([np.nan, np.inf, -np.inf, -0.0, 5e-324, np.finfo(float).max, 1.0 / 3.0])
    p = lr.presets.paper()
    return xr.Dataset(
        {
            "x": ("t", 1e-5 * np.sin(2 * np.pi * 50 * t)),  # smooth: compresses
            "noise": ("t", rng.normal(size=t.size)),
            "odd": ("k", odd),
            "count": ("t", np.arange(t.size, dtype=np.int64)),
            "flag": ("t", (t > 0.5).astype(np.int8)),
            "touch": ("t", t > 0.25),
            "block": (("t", "j"), rng.normal(size=(t.size, 3)).astype(np.float32)),
            "name": ("j", np.array(["a", "bb", "ccc"])),
            "omega_bar": ("t", 2.0 + t),
            "scalar": ((), 3.5),
        },
        coords={"t": ("t", t, {"units": "s"})},
        attrs={"rotor_C": p.C, "rotor_g": p.g, "status": "completed"},
    )


def test_write_netcdf_compresses_numeric_variables_and_round_trips_exactly(tmp_path):
    ds = _dataset()
    path = lr.io.write_netcdf(ds, tmp_path / "r.nc")
    with netCDF4.Dataset(path) as nc:  # the file's own filters, not xarray's view of them
        for name in ("x", "noise", "odd", "count", "flag", "touch", "block", "omega_bar", "t",
                     "f_D"):  # fmt: skip
            f = nc.variables[name].filters()
            assert f["zlib"] and f["shuffle"] and f["complevel"] == 4, (name, f)
        for name in ("name", "scalar"):  # strings and scalars are stored as they are
            assert not nc.variables[name].filters()["zlib"], name
    with xr.open_dataset(path) as back:
        for name in ds.variables:
            a, b = ds[name].values, back[name].values
            assert a.dtype == b.dtype, name
            if a.dtype.kind == "f":  # bit for bit (NaN, -0.0 and subnormals included)
                assert np.array_equal(a.view(f"u{a.itemsize}"), b.view(f"u{b.itemsize}")), name
            else:
                assert np.array_equal(a, b), name
        assert back.attrs["status"] == "completed"
        # the SI speed beside omega_bar: f = omega_bar / (2 pi sqrt(C / g))
        k = 2 * np.pi * np.sqrt(ds.attrs["rotor_C"] / ds.attrs["rotor_g"])
        np.testing.assert_allclose(back["f_D"].values, ds["omega_bar"].values / k, rtol=1e-15)
        assert back["f_D"].attrs["units"] == "Hz"
    # compression does what it says: the smooth series shrinks; complevel 0 turns it off
    plain = lr.io.write_netcdf(ds, tmp_path / "plain.nc", complevel=0)
    with netCDF4.Dataset(plain) as nc:
        assert not nc.variables["x"].filters()["zlib"]
    smooth = xr.Dataset({"x": ds["x"], "count": ds["count"]})
    small = lr.io.write_netcdf(smooth, tmp_path / "s.nc").stat().st_size
    large = lr.io.write_netcdf(smooth, tmp_path / "l.nc", complevel=0).stat().st_size
    assert small < 0.6 * large
