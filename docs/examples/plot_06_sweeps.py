"""
Parameter sweeps on a local and a remote Dask cluster
=====================================================

A sweep evaluates one named quantity (``onset``, ``first_bifurcation``, ``runup_onset``,
``fixed_frequency``) over a grid, a list or random samples of parameters, for the chosen
variants, as tasks on ``dask.distributed``. The client writes every finished point into a
Zarr store at once; a failing point records its message and the sweep goes on; ``resume=True``
computes only what is missing.

Here a **2 x 2 grid** (sigma and the liquid mass ratio) of the balanced rotor's onset runs on a
local cluster of **one worker**. The README's example is an 8 x 3 grid on all cores; the spec
format is in :doc:`/reference/sweep_spec`.
"""

# %%
# A spec and a local cluster
# --------------------------
# ``sweep`` starts a ``LocalCluster`` on this machine when no scheduler is given. Its worker
# processes import the calling script: in a script of your own keep the call under
# ``if __name__ == "__main__":``.
import tempfile
from pathlib import Path

from liquidrotor import SweepSpec, sweep
from liquidrotor.plots import plot_sweep_map

store = Path(tempfile.mkdtemp()) / "map.zarr"
spec = SweepSpec(
    "onset",
    {"sigma": {"start": 1, "stop": 3, "num": 2, "scale": "log"}, "mass_ratio": [0.5, 1.0]},
    options={"n": 20},
    store=str(store),
)
if __name__ == "__main__":
    ds = sweep(spec, n_workers=1)
    print(ds)

# %%
# The stability map
# -----------------
# For two parameters the onset speed of each variant over the grid (the CLI writes it as
# ``map.png``).
if __name__ == "__main__":
    fig_map = plot_sweep_map(ds)

# %%
# Resuming
# --------
# A finished store is complete: resuming computes nothing and starts no cluster.
if __name__ == "__main__":
    again = sweep(spec, resume=True)
    print(again.attrs["computed_this_run"])

# %%
# A remote cluster
# ----------------
# On an existing Dask cluster only the scheduler's address changes. Start a scheduler and
# workers on the machines (``dask scheduler`` on one, ``dask worker tcp://scheduler:8786`` on
# each, with liquidrotor installed on all of them), then pass the scheduler's address:
#
# .. code-block:: python
#
#     from dask.distributed import Client
#
#     from liquidrotor import sweep
#
#     if __name__ == "__main__":
#         client = Client("tcp://scheduler:8786")  # is it there? its workers, cores, memory
#         print(client)
#         client.close()  # sweep opens its own connection to the scheduler
#         ds = sweep("docs/sweep_example.toml", scheduler="tcp://scheduler:8786")
#
# or on the command line ``liquidrotor sweep docs/sweep_example.toml --scheduler
# tcp://scheduler:8786 --out results/sweep``. A scheduler that cannot be reached within a few
# seconds raises ``ConnectionError`` before anything is written. Dask's protocol unpickles
# what it receives: name only schedulers you trust. The store is written by the client, so
# the workers need no shared file system; a resumed sweep checks that its store was made with
# the same spec, rotor and package version.
