r"""ROSS models in and out: the tables of ``ross.Rotor.save`` as a :class:`Structure`, and back.

ROSS (petrobras/ross) saves a rotor as TOML: ``ross_version``, a ``[parameters]`` table, and
one table per element named ``"<Class>_<tag>"``. This module maps those tables (or the
elements of a ``ross.Rotor`` object, read by their attributes) onto the package's elements:

* ``ShaftElement`` (L, idl, odl, idr, odr, n, shear_effects, rotary_inertia, gyroscopic,
  shear_method_calc and a ``material`` subtable {name, rho, E, G_s or Poisson}) becomes a
  :class:`ShaftElement` between nodes ``n<n>`` and ``n<n+1>``; elements with the same ``n``
  are parallel layers whose matrices add (as in ROSS). The node positions are the running sum
  of the element lengths from z = 0.
* ``DiskElement`` (n, m, Id, Ip) becomes a :class:`Disk`; ``PointMass`` (n, m or mx, my) a
  :class:`PointMass`.
* ``BearingElement`` and ``SealElement`` (kxx ... cyy as numbers or lists against
  ``frequency``, ROSS 3.x: ``speed``, in rad/s) become :class:`BearingElement` stations. A
  bearing whose ``n_link`` names a node that no shaft element reaches stands on a pedestal:
  the point mass at that node and the bearing from it to the ground become a :class:`Support`.

Axes
----
ROSS has x horizontal and y up (gravity along -y), and the rotor turns from x to y. Here x
points down (gravity along +x), y is horizontal, and the rotor turns from x towards y. The two
frames differ by a proper rotation about the shaft axis,

.. math::

    \begin{bmatrix} x \\ y \end{bmatrix}_\text{ours} = R
    \begin{bmatrix} x \\ y \end{bmatrix}_\text{ROSS},\qquad
    R = \begin{bmatrix} 0 & -1 \\ 1 & 0 \end{bmatrix},

i.e. x_ours = -y_ROSS and y_ours = x_ROSS (det R = 1, and R turns x_ROSS into y_ours and
y_ROSS into -x_ours, so the sense of rotation is kept). A force f = -K q transforms as
f_ours = R f_ROSS, hence K_ours = R K_ROSS R^T:

.. math::

    K_\text{ours} = \begin{bmatrix} k_{yy} & -k_{yx} \\ -k_{xy} & k_{xx} \end{bmatrix}_\text{ROSS},

kxx_ours = kyy_ROSS, kyy_ours = kxx_ROSS, kxy_ours = -kyx_ROSS, kyx_ours = -kxy_ROSS, and the
same for the damping. Masses swap like the direct terms (m_ours = my_ROSS, m_y,ours = mx_ROSS).
Rotations follow: theta_x,ours = -beta_ROSS, theta_y,ours = alpha_ROSS; shaft elements and
disks are isotropic, so they are rebuilt from their geometry and inertia unchanged.

Tables
------
Bearing and seal tables are interpolated exactly through their points (monotone cubic by
default, or linear), and the end values hold beyond the table. ROSS 2.x smooths its tables
with ``scipy.interpolate.UnivariateSpline`` at its default smoothing (and extrapolates the
spline), so the coefficients it uses drift slightly from its own table: for the compressor
example's bearing cxy at 8000 rpm it uses -76.14 N s/m where the table says -75.18. A model
read here therefore matches ROSS run on the table values, and ROSS's own results to about
1e-4.

What is refused
---------------
Everything that has no counterpart is refused with a :class:`~liquidrotor.errors.ParameterError`
naming the element's table, never dropped: couplings, gears, magnetic, ball, roller and thrust
bearings, any element class but the five above, added-mass coefficients (mxx ... myy),
axial coefficients of a bearing (kzz, czz, mzz), axial forces, torques and proportional
damping (alpha, beta) of shaft elements, ROSS's "hutchinson" shear coefficient (ROSS 2.x
writes (1 + nu) where Hutchinson's formula has (1 + nu)^2), a bearing between two shaft
nodes, and keys this reader does not know. Cosmetic keys (``color``, ``scale_factor``), a
seal's ``seal_leakage`` (a flow, no force), a material's thermal data and a point mass's axial
mass ``mz`` have no effect on the lateral model and are not used.
"""

from __future__ import annotations

import math
from inspect import signature

import numpy as np

from ..errors import ParameterError
from .assembly import Structure
from .masses import Disk, PointMass
from .material import STEEL, Material
from .shaft import ShaftElement
from .stations import BearingElement, Support

__all__ = ["ROSS_VERSION", "ross_rotor_to_dict", "structure_from_ross", "structure_to_ross"]

#: The ROSS version whose file format :func:`structure_to_ross` writes.
ROSS_VERSION = "2.3.0"

_COSMETIC = {"color", "scale_factor", "tag"}
_SHAFT_KEYS = {"L", "idl", "odl", "idr", "odr", "material", "n", "axial_force", "torque",
               "shear_effects", "rotary_inertia", "gyroscopic", "shear_method_calc", "alpha",
               "beta"} | _COSMETIC  # fmt: skip
_ZERO_SHAFT = {"axial_force": "an axial force", "torque": "a torque",
               "alpha": "mass-proportional damping", "beta": "stiffness-proportional damping"}
_MATERIAL_KEYS = {"name", "rho", "E", "G_s", "Poisson", "specific_heat", "thermal_conductivity",
                  "color"}  # fmt: skip
_DISK_KEYS = {"n", "m", "Id", "Ip"} | _COSMETIC
_POINT_KEYS = {"n", "m", "mx", "my", "mz"} | _COSMETIC
_LATERAL = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")
_ZERO_BEARING = ("mxx", "mxy", "myx", "myy", "kzz", "czz", "mzz")
_BEARING_KEYS = ({"n", "n_link", "frequency", "speed", "seal_leakage", *_LATERAL,
                  *_ZERO_BEARING} | _COSMETIC)  # fmt: skip
#: ROSS -> ours: each of our coefficients is (sign, ROSS key) (module docstring: R K R^T).
_TO_OURS = {"kxx": (1, "kyy"), "kxy": (-1, "kyx"), "kyx": (-1, "kxy"), "kyy": (1, "kxx"),
            "cxx": (1, "cyy"), "cxy": (-1, "cyx"), "cyx": (-1, "cxy"), "cyy": (1, "cxx")}
_REFUSED = {
    "CouplingElement": "a coupling (its torsional and lateral springs between two shafts)",
    "GearElement": "a gear (a mesh between shafts)",
    "GearElementTVMS": "a gear (a mesh between shafts)",
    "MagneticBearingElement": "a magnetic bearing (an active control loop)",
    "BallBearingElement": "a ball bearing (ROSS's rolling-element model)",
    "RollerBearingElement": "a roller bearing (ROSS's rolling-element model)",
    "ThrustBearingElement": "a thrust bearing (axial)",
}


def _node(n: int) -> str:
    return f"n{n}"


def _int(where: str, v) -> int:
    if isinstance(v, bool) or not isinstance(v, int | float | np.integer) or v != int(v) or v < 0:
        raise ParameterError(f"{where}: must be a node number (an integer >= 0), got {v!r}")
    return int(v)


def _float(where: str, v) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float | np.integer | np.floating):
        raise ParameterError(f"{where}: must be a number, got {v!r}")
    v = float(v)
    if not math.isfinite(v):
        raise ParameterError(f"{where}: must be finite, got {v!r}")
    return v


def _floats(where: str, v) -> list[float]:
    if isinstance(v, list | tuple | np.ndarray):
        return [_float(f"{where}[{i}]", x) for i, x in enumerate(v)]
    return [_float(where, v)]


def _known(where: str, t: dict, allowed: set) -> None:
    for k in t:
        if k not in allowed:
            raise ParameterError(f"{where}: key {k!r} has no counterpart in this package's "
                                 "lateral model (refused, not dropped)")  # fmt: skip


def _build(where: str, make):
    try:
        return make()
    except ParameterError as exc:
        raise ParameterError(f"{where}: {exc}") from None


class _Materials:
    """ROSS materials by value, each with a unique name (renamed when ROSS reuses one)."""

    def __init__(self) -> None:
        self.by_name: dict[str, Material] = {"steel": STEEL}

    def get(self, where: str, t) -> Material:
        if not isinstance(t, dict):
            raise ParameterError(f"{where}: the material must be a table {{name, rho, E, G_s}}")
        _known(where, t, _MATERIAL_KEYS)
        name = str(t.get("name", "material")) or "material"
        kw = {"E": _float(f"{where}.E", t.get("E")), "rho": _float(f"{where}.rho", t.get("rho"))}
        if "G_s" in t and t["G_s"] is not None:
            kw["G_s"] = _float(f"{where}.G_s", t["G_s"])
        else:
            kw["poisson"] = _float(f"{where}.Poisson", t.get("Poisson"))
        base, k = name, 1
        while True:
            m = _build(where, lambda name=name: Material(name, **kw))
            old = self.by_name.get(name)
            if old is None or old == m:
                self.by_name[name] = m
                return m
            k += 1
            name = f"{base}_{k}"


def _tables(source: str, data: dict) -> dict[str, list[tuple[str, dict]]]:
    if not isinstance(data, dict):
        raise ParameterError(f"{source}: a ROSS file holds tables, got {type(data).__name__}")
    if "ross_version" not in data:
        raise ParameterError(f"{source}: no ross_version: not a file written by ross.Rotor.save")
    out: dict[str, list] = {"ShaftElement": [], "DiskElement": [], "Bearing": [], "PointMass": []}
    for key, t in data.items():
        if key in ("ross_version", "parameters") or key.startswith("_"):
            continue
        cls = key.split("_")[0]
        where = f"{source}: [{key!r}]"
        if cls in _REFUSED:
            raise ParameterError(f"{where}: ROSS {cls} is {_REFUSED[cls]}, which this package "
                                 "cannot map (refused, not dropped)")  # fmt: skip
        if cls not in ("ShaftElement", "DiskElement", "BearingElement", "SealElement",
                       "PointMass"):  # fmt: skip
            raise ParameterError(f"{where}: ROSS element type {cls!r} cannot be mapped; this "
                                 "package reads ShaftElement, DiskElement, BearingElement, "
                                 "SealElement and PointMass")  # fmt: skip
        if not isinstance(t, dict):
            raise ParameterError(f"{where}: must be a table")
        group = "Bearing" if cls in ("BearingElement", "SealElement") else cls
        out[group].append((where, t))
    if not out["ShaftElement"]:
        raise ParameterError(f"{source}: no ShaftElement tables")
    return out


def _shaft(where: str, t: dict, mats: _Materials) -> tuple[int, float, dict]:
    _known(where, t, _SHAFT_KEYS)
    for k, what in _ZERO_SHAFT.items():
        if _float(f"{where}.{k}", t.get(k, 0.0)) != 0.0:
            raise ParameterError(f"{where}: {k} = {t[k]!r}: {what} cannot be mapped (refused)")
    method = t.get("shear_method_calc", "cowper")
    if method != "cowper":
        raise ParameterError(
            f"{where}: shear_method_calc = {method!r} cannot be mapped: ROSS's 'hutchinson' has "
            "(1 + nu) where Hutchinson's shear coefficient has (1 + nu)^2; only 'cowper' agrees"
        )
    n = _int(f"{where}.n", t.get("n"))
    L = _float(f"{where}.L", t.get("L"))
    odl = _float(f"{where}.odl", t.get("odl"))
    idl = _float(f"{where}.idl", t.get("idl", 0.0))
    kw = {"d_out": odl, "d_in": idl,
          "d_out_right": _float(f"{where}.odr", t.get("odr", odl)),
          "d_in_right": _float(f"{where}.idr", t.get("idr", idl)),
          "material": mats.get(f"{where}.material", t.get("material"))}  # fmt: skip
    for ours, theirs in (("shear", "shear_effects"), ("rotary_inertia", "rotary_inertia"),
                         ("gyroscopic", "gyroscopic")):  # fmt: skip
        v = t.get(theirs, True)
        if not isinstance(v, bool | np.bool_):
            raise ParameterError(f"{where}.{theirs}: must be true or false, got {v!r}")
        kw[ours] = bool(v)
    return n, L, kw


def _coefficients(where: str, t: dict) -> tuple[dict, list | None]:
    for k in _ZERO_BEARING:
        v = t.get(k, 0.0)
        if v is not None and any(x != 0.0 for x in _floats(f"{where}.{k}", v)):
            what = "added mass" if k[0] == "m" and k != "mzz" else "axial (thrust) data"
            raise ParameterError(f"{where}: {k} is not zero: {what} cannot be mapped (refused)")
    freq = t.get("speed", t.get("frequency"))
    raw = {}
    for k in _LATERAL:
        v = t.get(k)
        if v is None and k in ("kyy", "cyy"):
            v = t.get(k[0] + "xx")
        raw[k] = _floats(f"{where}.{k}", 0.0 if v is None else v)
    sizes = {len(v) for v in raw.values() if len(v) > 1}
    if freq is not None:
        freq = _floats(f"{where}.frequency", freq)
        if len(freq) == 1:
            freq = None
    if len(sizes) > 1 or (sizes and (freq is None or sizes != {len(freq)})):
        raise ParameterError(f"{where}: the coefficient lists and the frequency list differ in "
                             "length")  # fmt: skip
    if freq is not None and not sizes:
        freq = None
    if freq is not None and np.any(np.diff(freq) <= 0.0):
        raise ParameterError(f"{where}: frequency must increase strictly, got {freq}")
    ours = {}
    for k, (sign, theirs) in _TO_OURS.items():
        v = [sign * x for x in raw[theirs]]
        ours[k] = v[0] if len(v) == 1 else v
    return ours, freq


def structure_from_ross(data: dict, source: str = "ROSS file",
                        interpolation: str = "pchip") -> Structure:  # fmt: skip
    """A structure from the tables of a ROSS rotor file (module docstring: axes, refusals).

    Parameters
    ----------
    data : dict
        The parsed TOML that ``ross.Rotor.save`` writes (or :func:`ross_rotor_to_dict` of a
        ``ross.Rotor``).
    source : str, optional
        Where it came from, for the messages.
    interpolation : {"pchip", "linear"}, optional
        How bearing and seal tables are interpolated between their points.

    Returns
    -------
    Structure
        Nodes ``n0``, ``n1``, ... (ROSS's node numbers) at the running sum of the element
        lengths; supports named by their ROSS node.

    Raises
    ------
    ParameterError
        Naming the element's table: an element or key that cannot be mapped, layers of
        different lengths, a gap in the node numbers, or a value out of range.

    Examples
    --------
    >>> data = {"ross_version": "2.3.0", "parameters": {},
    ...         "ShaftElement_0": {"L": 0.5, "idl": 0.0, "odl": 0.05, "n": 0,
    ...             "material": {"name": "steel", "rho": 7810.0, "E": 211e9, "G_s": 81.2e9}},
    ...         "BearingElement_A": {"n": 0, "kxx": 1e6, "kyy": 2e6, "cxx": 0.0},
    ...         "BearingElement_B": {"n": 1, "kxx": 1e6, "cxx": 0.0}}
    >>> s = structure_from_ross(data)
    >>> s.node_order, s.bearings[0].kxx, s.bearings[0].kyy  # x_ours = -y_ROSS
    (('n0', 'n1'), 2000000.0, 1000000.0)
    """
    groups = _tables(source, data)
    shaft, nodes, last = _shaft_and_nodes(source, groups)

    disks = []
    for where, t in groups["DiskElement"]:
        _known(where, t, _DISK_KEYS)
        n = _int(f"{where}.n", t.get("n"))
        kw = {k: _float(f"{where}.{k}", t.get(k)) for k in ("m", "Id", "Ip")}
        tag = t.get("tag")
        disks.append(_build(where, lambda n=n, kw=kw, tag=tag: Disk(
            _node(n), tag=None if tag is None else str(tag), **kw)))

    masses: dict[int, list] = {}
    for where, t in groups["PointMass"]:
        _known(where, t, _POINT_KEYS)
        n = _int(f"{where}.n", t.get("n"))
        m = t.get("m")
        mx = _float(f"{where}.mx", t.get("mx", m))
        my = _float(f"{where}.my", t.get("my", m))
        masses.setdefault(n, []).append((where, my, mx))  # ours: m = my_ROSS, m_y = mx_ROSS

    shaft_nodes = set(range(last + 2))
    ground: dict[int, list] = {}
    bearings = []
    for where, t in groups["Bearing"]:
        _known(where, t, _BEARING_KEYS)
        n = _int(f"{where}.n", t.get("n"))
        link = t.get("n_link")
        link = None if link is None else _int(f"{where}.n_link", link)
        coeff, freq = _coefficients(where, t)
        if n not in shaft_nodes:
            if link is not None:
                raise ParameterError(f"{where}: a bearing from the link node {n} to node {link}: "
                                     "chains of pedestals cannot be mapped")  # fmt: skip
            ground.setdefault(n, []).append((where, coeff, freq))
            continue
        if link is not None and link in shaft_nodes:
            raise ParameterError(f"{where}: a bearing between shaft nodes {n} and {link} cannot "
                                 "be mapped (refused)")  # fmt: skip
        tag = t.get("tag")
        bearings.append((where, n, link, coeff, freq, None if tag is None else str(tag)))

    supports = _supports(source, bearings, masses, ground)
    for n, items in ground.items():
        raise ParameterError(f"{items[0][0]}: a bearing at node {n}, which no shaft element "
                             "reaches and no bearing links")  # fmt: skip
    points = []
    for n, items in masses.items():
        if n not in shaft_nodes:
            raise ParameterError(f"{items[0][0]}: a PointMass at node {n}, which no shaft "
                                 "element reaches and no bearing links")  # fmt: skip
        points += [_build(w, lambda n=n, m=m, my=my: PointMass(_node(n), m, my))
                   for w, m, my in items]  # fmt: skip
    stations = []
    for where, n, link, coeff, freq, tag in bearings:
        stations.append(_build(where, lambda n=n, link=link, coeff=coeff, freq=freq, tag=tag:
                               BearingElement(_node(n), speeds=freq, interpolation=interpolation,
                                              link=None if link is None else _node(link),
                                              tag=tag, **coeff)))  # fmt: skip
    try:
        return Structure(nodes, shaft, disks, stations, supports, points)
    except ParameterError as exc:
        raise ParameterError(f"{source}: {exc}") from None


def _shaft_and_nodes(source: str, groups: dict) -> tuple[list, dict, int]:
    """The shaft elements (layers at one ``n`` share its span), node positions, last ``n``."""
    mats = _Materials()
    spans: dict[int, float] = {}
    shaft = []
    for where, t in groups["ShaftElement"]:
        n, L, kw = _shaft(where, t, mats)
        if L <= 0.0:
            raise ParameterError(f"{where}: L must be > 0 m, got {L:g} m")
        if n in spans and abs(spans[n] - L) > 1e-9 * L:
            raise ParameterError(f"{where}: a layer at n = {n} of length {L:g} m, another one "
                                 f"there is {spans[n]:g} m long")  # fmt: skip
        spans.setdefault(n, L)
        shaft.append(_build(where, lambda n=n, kw=kw: ShaftElement(_node(n), _node(n + 1), **kw)))
    last = max(spans)
    gaps = sorted(set(range(last + 1)) - set(spans))
    if gaps:
        raise ParameterError(f"{source}: no ShaftElement starts at node(s) {gaps}: the shaft "
                             "must run without gaps from node 0")  # fmt: skip
    z = [0.0]
    for n in range(last + 1):
        z.append(z[-1] + spans[n])
    nodes = {_node(n): zn for n, zn in enumerate(z)}
    return shaft, nodes, last


def _supports(source: str, bearings: list, masses: dict, ground: dict) -> list:
    """Pedestals: each linked node's point masses and its constant bearings to the ground
    (``masses`` and ``ground`` lose the entries used)."""
    supports = []
    for p in sorted({b[2] for b in bearings if b[2] is not None}):
        ms = masses.pop(p, [])
        if not ms:
            raise ParameterError(f"{source}: the bearings linked to node {p} need a PointMass "
                                 "there (a massless pedestal cannot be mapped)")  # fmt: skip
        k = {"kxx": 0.0, "kyy": 0.0, "cxx": 0.0, "cyy": 0.0}
        for where, coeff, freq in ground.pop(p, []):
            if freq is not None or any(isinstance(v, list) for v in coeff.values()):
                raise ParameterError(f"{where}: a pedestal's support must have constant "
                                     "coefficients (no table)")  # fmt: skip
            if any(coeff[c] != 0.0 for c in ("kxy", "kyx", "cxy", "cyx")):
                raise ParameterError(f"{where}: a pedestal's support with cross-coupling "
                                     "cannot be mapped")  # fmt: skip
            for c in k:
                k[c] += coeff[c]
        m = sum(x[1] for x in ms)
        m_y = sum(x[2] for x in ms)
        supports.append(_build(ms[0][0], lambda p=p, m=m, m_y=m_y, k=k: Support(
            _node(p), m=m, m_y=m_y, **k)))
    return supports


def _plain(v):
    """ROSS attribute values as TOML values (numpy arrays and scalars as lists and floats)."""
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, list | tuple):
        return [_plain(x) for x in v]
    return v


def ross_rotor_to_dict(rotor) -> dict:
    """The tables ``ross.Rotor.save`` would write, read from a ``ross.Rotor``'s attributes.

    Duck-typed: ROSS is not imported. Each element gives the arguments of its class's
    ``__init__`` that it has as attributes (as ROSS's own ``save`` does), a shaft element's
    material its name, rho, E and G_s.

    Parameters
    ----------
    rotor : ross.Rotor
        Anything with a list ``elements`` of ROSS elements (``n``, ``tag`` and their data).

    Returns
    -------
    dict
        ``{"ross_version": ..., "parameters": {}, "<Class>_<tag>": {...}, ...}``.

    Raises
    ------
    ParameterError
        For an object without ROSS elements.

    Examples
    --------
    >>> class Disk:  # a stand-in for ross.DiskElement
    ...     def __init__(self, n, m, Id, Ip, tag=None):
    ...         self.n, self.m, self.Id, self.Ip, self.tag = n, m, Id, Ip, tag
    >>> class Rotor:
    ...     elements = [Disk(2, 10.0, 0.1, 0.2, "D")]
    >>> ross_rotor_to_dict(Rotor())["Disk_D"]
    {'n': 2, 'm': 10.0, 'Id': 0.1, 'Ip': 0.2, 'tag': 'D'}
    """
    elements = getattr(rotor, "elements", None)
    if elements is None or not hasattr(elements, "__iter__"):
        raise ParameterError(f"read_ross: expected a path or a ross.Rotor, got "
                             f"{type(rotor).__name__}")  # fmt: skip
    out: dict = {"ross_version": str(getattr(rotor, "ross_version", "object")), "parameters": {}}
    for i, el in enumerate(elements):
        cls = type(el).__name__
        args = [a for a in signature(type(el).__init__).parameters
                if a not in ("self", "kwargs", "args")]  # fmt: skip
        d = {}
        for a in args:
            if not hasattr(el, a):
                continue
            v = getattr(el, a)
            if a == "material" and v is not None and not isinstance(v, dict):
                v = {k: getattr(v, k) for k in ("name", "rho", "E", "G_s") if hasattr(v, k)}
            v = _plain(v)
            if v is not None:
                d[a] = v
        out[f"{cls}_{getattr(el, 'tag', None) or i}"] = d
    return out


def _unique(tag: str, used: set) -> str:
    t, k = tag, 1
    while t in used:
        k += 1
        t = f"{tag} {k}"
    used.add(t)
    return t


def structure_to_ross(structure: Structure) -> dict:
    """The tables of a ROSS rotor file for a structure (``ross.Rotor.load`` reads them).

    Parameters
    ----------
    structure : Structure
        The structure; every shaft element must join neighbouring nodes.

    Returns
    -------
    dict
        ``ross_version``, ``parameters`` and one table per element, in ROSS's axes (module
        docstring); a support becomes a PointMass on a link node and a BearingElement from
        it to the ground.

    Raises
    ------
    ParameterError
        For what ROSS cannot hold: a shaft element that skips a node, Hutchinson's shear
        coefficient (ROSS's differs), a disk's imbalance (ROSS takes imbalances as
        arguments of its unbalance response, not in the rotor), or a point mass of unequal
        x and y masses away from a bearing (ROSS places point masses at bearings only; one
        of equal masses is written as a DiskElement without inertia, the same lateral model).

    Examples
    --------
    >>> from liquidrotor.structure import Structure, ShaftElement, BearingElement
    >>> s = Structure({"a": 0.0, "b": 1.0}, [ShaftElement("a", "b", d_out=0.05)],
    ...               bearings=[BearingElement("a", kxx=1e6, kyy=2e6, kxy=5e5)])
    >>> t = structure_to_ross(s)["BearingElement_bearing@a"]
    >>> t["kxx"], t["kyy"], t["kyx"]  # kxx_ROSS = kyy_ours, kyx_ROSS = -kxy_ours
    (2000000.0, 1000000.0, -500000.0)
    """
    structure._refuse_lumped("ROSS")
    order = {n: i for i, n in enumerate(structure.node_order)}
    z = structure.positions
    out: dict = {"ross_version": ROSS_VERSION, "parameters": {}}
    used: set[str] = set()
    for i, e in enumerate(structure.shaft):
        where = f"shaft[{i}]"
        n = order[e.left]
        if order[e.right] != n + 1:
            raise ParameterError(f"{where}: ROSS elements join neighbouring nodes; this one "
                                 f"spans {e.left!r} to {e.right!r}")  # fmt: skip
        if e.shear_method != "cowper":
            raise ParameterError(f"{where}: shear_method {e.shear_method!r} cannot be written: "
                                 "ROSS's 'hutchinson' differs from Hutchinson's")  # fmt: skip
        m = e.material
        tag = _unique(f"ShaftElement {i}", used)
        out[f"ShaftElement_{tag}"] = {
            "L": z[e.right] - z[e.left], "idl": e.d_in, "odl": e.d_out, "idr": e.d_in_right,
            "odr": e.d_out_right, "n": n, "axial_force": 0.0, "torque": 0.0,
            "shear_effects": e.shear, "rotary_inertia": e.rotary_inertia,
            "gyroscopic": e.gyroscopic, "shear_method_calc": "cowper", "tag": tag,
            "alpha": 0.0, "beta": 0.0,
            "material": {"name": m.name, "rho": m.rho, "E": m.E, "G_s": m.G_s},
        }  # fmt: skip
    for i, d in enumerate(structure.disks):
        if d.imbalance != 0.0:
            raise ParameterError(f"disks[{i}] ({d.tag}): an imbalance cannot be written to a "
                                 "ROSS rotor (give it to run_unbalance_response)")  # fmt: skip
        tag = _unique(d.tag, used)
        out[f"DiskElement_{tag}"] = {"n": order[d.node], "m": d.m, "Id": d.Id, "Ip": d.Ip,
                                     "tag": tag}  # fmt: skip
    link = {s.name: len(order) + k for k, s in enumerate(structure.supports)}
    for b in structure.bearings:
        tag = _unique(b.tag, used)
        t: dict = {"n": order[b.node], "tag": tag}
        for ours, (sign, theirs) in _TO_OURS.items():  # the map is its own inverse
            v = getattr(b, ours)
            t[theirs] = [sign * x for x in v] if isinstance(v, tuple) else sign * v
        if b.speeds is not None:
            t["frequency"] = list(b.speeds)
        if b.link is not None:
            t["n_link"] = link[b.link]
        out[f"BearingElement_{tag}"] = t
    for s in structure.supports:
        p = link[s.name]
        tag = _unique(s.name, used)
        out[f"PointMass_{tag}"] = {"n": p, "m": s.m, "mx": s.m_y, "my": s.m, "mz": s.m,
                                   "tag": tag}  # mz: ROSS needs an axial mass too
        tag = _unique(f"{s.name} support", used)
        out[f"BearingElement_{tag}"] = {"n": p, "kxx": s.kyy, "kyy": s.kxx, "cxx": s.cyy,
                                        "cyy": s.cxx, "tag": tag}  # fmt: skip
    beared = {b.node for b in structure.bearings}
    for i, p in enumerate(structure.point_masses):
        tag = _unique(f"PointMass {p.node}", used)
        if p.m == p.m_y:  # ROSS places point masses only at bearings: a disk without inertia
            out[f"DiskElement_{tag}"] = {"n": order[p.node], "m": p.m, "Id": 0.0, "Ip": 0.0,
                                         "tag": tag}  # fmt: skip
        elif p.node in beared:
            out[f"PointMass_{tag}"] = {"n": order[p.node], "m": p.m, "mx": p.m_y, "my": p.m,
                                       "mz": p.m, "tag": tag}  # fmt: skip
        else:
            raise ParameterError(f"point_masses[{i}] (at {p.node!r}): ROSS takes a point mass "
                                 "of unequal x and y masses only at a bearing's node")  # fmt: skip
    return out
