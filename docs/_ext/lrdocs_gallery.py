"""Image scraper of the gallery: liquidrotor's figures are ``Figure`` objects built without pyplot.

sphinx-gallery's matplotlib scraper finds only figures that pyplot manages. The package's
result objects return :class:`matplotlib.figure.Figure` instances that pyplot never sees
(``fig = ds.runup.plot_envelope()``), so this scraper looks for figures among the example's
variables after each code block and saves every one it has not saved before.
"""

from __future__ import annotations

from matplotlib.figure import Figure

__all__ = ["figure_scraper", "figures_in"]

_seen: dict[str, list] = {}


def figures_in(namespace: dict) -> list[Figure]:
    """The figures held by the variables of a namespace (directly, or in a dict, list or tuple)."""
    found: list[Figure] = []
    for name, value in namespace.items():
        if name.startswith("__"):
            continue
        items = value.values() if isinstance(value, dict) else (
            value if isinstance(value, list | tuple) else (value,)
        )
        for v in items:
            if isinstance(v, Figure) and not any(v is f for f in found):
                found.append(v)
    return found


def figure_scraper(block, block_vars, gallery_conf, **kwargs):
    """Save the figures that appeared since the previous block; return their reST."""
    from sphinx_gallery.scrapers import figure_rst

    src = str(block_vars.get("src_file", ""))
    seen = _seen.setdefault(src, [])
    if len(_seen) > 1:  # a new example: forget the figures of the others
        for key in [k for k in _seen if k != src]:
            del _seen[key]
    new = [f for f in figures_in(block_vars["example_globals"]) if not any(f is s for s in seen)]
    paths = []
    for fig, path in zip(new, block_vars["image_path_iterator"], strict=False):
        fig.savefig(path, dpi=110, bbox_inches="tight")
        paths.append(path)
        seen.append(fig)
    return figure_rst(paths, gallery_conf["src_dir"])
