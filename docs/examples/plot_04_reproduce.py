"""
Reproducing the paper
=====================

``reproduce`` recomputes the paper's eigenfrequencies and figs. 2-4 for the three variants,
compares every reported number with the reproduced one and writes a report with the figures
and the NetCDF files of every computation. The full reproduction takes about 40 s on two
cores (``liquidrotor reproduce --out results/reproduce``; ``--quick`` about 30 s).

This tutorial runs a **much shorter** version: run-ups of 0.3 s, the branches over
omega_bar 2.0 to 2.4 and the two-parameter curves within 5 % of sigma, in one process
(``jobs=1``). The table therefore mostly says "n/a" or disagrees where the full run agrees:
:doc:`/reproduction` has the full table and why some of the paper's numbers conflict.
"""

# %%
# Run it
# ------
# The run-ups of the full version run in worker processes that import the calling script,
# hence the ``if __name__ == "__main__":`` guard in a script of your own.
import tempfile
from pathlib import Path

import liquidrotor as lr

out = Path(tempfile.mkdtemp()) / "reproduce"
table = None  # the comparison, filled in below (in the main process only)
if __name__ == "__main__":
    res = lr.reproduce(out=out, quick=True, t_end_quick=0.3, omega_range=(2.0, 2.4),
                       sigma_factor_quick=1.05, jobs=1)  # fmt: skip

# %%
# The comparison
# --------------
# One row per reported number: the paper's value, the reproduced one, the residual, whether
# it agrees and how it was measured. ``res.table()`` is the Markdown table of the report;
# here it is read into a pandas DataFrame to show it as a table.
import pandas as pd

if __name__ == "__main__":
    head, *body = ([c.strip().strip("*") for c in line.strip("|").split("|")]
                   for line in res.table().splitlines() if not line.startswith("|---"))  # fmt: skip
    table = pd.DataFrame(body, columns=head)
    pd.set_option("display.max_colwidth", 120)
    print(f"{res.agreeing} of {len(res.rows)} agree in this short run")
table

# %%
# What was written
# ----------------
# ``report.md`` (the table, the figures and the notes), ``comparison.json`` and the figures
# and NetCDF files of every run-up, branch and curve.
if __name__ == "__main__":
    for f in sorted(p.name for p in res.files):
        print(f)

# %%
# The report's figures
# --------------------
# The figures ``reproduce`` wrote (the computed objects are returned as well: ``res.runs``,
# ``res.branches``, ``res.curves``). In this short run the run-ups end before the speeds of
# fig. 3's orbit snapshots, so ``fig3_orbits.png`` is left out.
import matplotlib.image as mpimg
from matplotlib.figure import Figure

if __name__ == "__main__":
    names = [n for n in ("fig2_envelopes.png", "fig3_orbits.png", "fig4_left_branches.png",
                         "fig4_right_curves.png") if (out / n).exists()]  # fmt: skip
    fig_report = Figure(figsize=(11, 3.8 * ((len(names) + 1) // 2)), layout="constrained")
    axes = fig_report.subplots((len(names) + 1) // 2, 2, squeeze=False).ravel()
    for ax in axes:
        ax.set_axis_off()
    for ax, name in zip(axes, names, strict=False):
        ax.imshow(mpimg.imread(out / name))
        ax.set_title(name, fontsize=9)
