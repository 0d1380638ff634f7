"""The compaction profile below a tractor's wheels (doc/model.md section 16,
(S.9)): the stress per depth and the compaction risk, as the compaction
tools present it; the soil's strength given, or estimated from texture, dry
bulk density and water content (Saffih-Hdadi et al. 2009, (S.10)-(S.15))."""
from __future__ import annotations

import math
from typing import Any, Mapping, NamedTuple, Optional, Sequence, Union

import numpy as np

from ._core import InputError, error_from, new_error
from ._ffi import ffi, lib
from .api import TractorLike, parse_quantity
from .model import Tractor, tractor_arg
from .more import _advice_options, _einval

__all__ = ["compaction_profile", "CompactionProfile", "CompactionAxle",
           "precompression_stress", "texture_eu_class", "TEXTURES_EU",
           "soil_horizons", "SoilHorizons", "Horizon"]

# the library's texture classes (enum drawbar_texture_eu, 1 .. DRAWBAR_TEXTURES_EU)
TEXTURES_EU = tuple(ffi.string(lib.drawbar_texture_eu_name(k)).decode()
                    for k in range(1, lib.DRAWBAR_TEXTURES_EU + 1))
"""The texture classes of the European / FAO classification the soil
strength relation is given for, coarse to very fine
(``drawbar_texture_eu_name``)."""

STRENGTH_SOURCE = ("Saffih-Hdadi et al. (2009), Soil & Tillage Research 105, 96-103: "
                   "a relation of surface layers")


def _quantity(v, dimension: str, key: str, what: str) -> float:
    """v (SI number or text with a unit) in SI; an InputError naming key,
    "KEY: V is not a WHAT" when v is neither."""
    try:
        return parse_quantity(v, dimension)
    except InputError as e:
        raise e._with(f"{key}: {e.message}", key, str(v)) from None
    except (TypeError, ValueError):
        raise _einval(f"{key}: {v!r} is not a {what}", key, str(v)) from None


def _fraction(v, key: str) -> float:
    """A mass fraction (0..1, or "22%") for the library to check."""
    return _quantity(v, "ratio", key, "mass fraction (0..1, or '22%')")


def _texture_class(texture: Union[str, int]) -> int:
    """The library's class of a name ("medium fine", "Medium-Fine") or of an
    enum drawbar_texture_eu value; InputError naming "texture"."""
    if isinstance(texture, str):
        k = lib.drawbar_texture_eu_index(texture.encode())
        if k < 0:
            raise _einval(f"texture: unknown class '{texture}' (the European classes: "
                          f"{', '.join(TEXTURES_EU)})", "texture", texture)
        return k
    if isinstance(texture, bool) or not isinstance(texture, (int, np.integer)):
        raise _einval(f"texture: {texture!r} is not a texture class ("
                      f"{', '.join(TEXTURES_EU)})", "texture", str(texture))
    return int(texture)  # the library checks the range


def texture_eu_class(clay: Union[float, str], sand: Union[float, str]) -> str:
    """The texture class of the European / FAO classification of a soil from
    its clay (< 2 um) and sand (> 50 um) mass fractions
    (``drawbar_texture_eu_class``, doc/model.md section 16): the class the
    soil strength relation of :func:`precompression_stress` takes.

    Parameters
    ----------
    clay, sand : float or str
        Mass fractions of the fine earth, 0..1 (or "22%"), clay + sand <= 1.

    Returns
    -------
    str
        One of :data:`TEXTURES_EU`: "coarse" (clay < 18 %, sand > 65 %),
        "medium", "medium fine" (clay < 35 %, sand < 15 %), "fine" (clay 35
        to 60 %), "very fine" (clay >= 60 %).

    Raises
    ------
    InputError
        A fraction outside 0..1 or clay + sand above 1 (the library's
        message, key "clay" or "sand").

    Examples
    --------
    >>> import drawbar
    >>> drawbar.texture_eu_class("22%", "40%")
    'medium'
    >>> drawbar.texture_eu_class(0.45, 0.10)
    'fine'
    """
    c, s = _fraction(clay, "clay"), _fraction(sand, "sand")
    cls = ffi.new("int *")
    err = new_error()
    rc = lib.drawbar_texture_eu_class(c, s, cls, err)
    if rc != lib.DRAWBAR_OK:
        raise error_from(rc, err)
    return ffi.string(lib.drawbar_texture_eu_name(cls[0])).decode()


def precompression_stress(texture: Union[None, str, int] = None,
                          bulk_density: Union[None, float, str] = None,
                          water_content: Union[None, float, str] = None, *,
                          clay: Union[None, float, str] = None,
                          sand: Union[None, float, str] = None) -> float:
    """The soil's strength, its precompression stress, estimated from the
    texture, the dry bulk density and the water content
    (``drawbar_precompression_stress``, doc/model.md section 16): the linear
    pedotransfer functions of Saffih-Hdadi et al. (2009), Soil & Tillage
    Research 105, 96-103, one per texture class, in kPa with BD in g/cm3
    and w in %::

        coarse       -220 + 191 BD + 2.77 w
        medium       -136 + 155 BD
        medium fine  -223 + 347 BD - 7.93 w
        fine         4.19 + 202.54 BD - 10.92 w
        very fine    7.71 + 112.21 BD - 2.81 w

    The relation was fitted on surface layers: below them the estimate is
    an extrapolation.  Pass the result as ``precompression_stress`` of
    :func:`compaction_profile`, or give the soil there as
    ``soil_strength``.

    Parameters
    ----------
    texture : str or int, optional
        The class, one of :data:`TEXTURES_EU` ("coarse": sandy, "medium":
        loamy, "medium fine": silty, "fine": clayey, "very fine": heavy
        clay; case, '-' and '_' ignored), or ``None`` with ``clay`` and
        ``sand`` (:func:`texture_eu_class`).
    bulk_density : float or str
        Dry bulk density, kg/m^3 (a number), or "1.45g/cm3", "1450 kg/m3"
        (the library's units).
    water_content : float or str
        Gravimetric water content, kg/kg (a number), or "22%".
    clay, sand : float or str, optional
        Mass fractions (0..1 or "22%") that give the class when ``texture``
        is not given.

    Returns
    -------
    float
        The precompression stress, Pa.

    Raises
    ------
    InputError
        A missing or unknown argument (named), or an input the library
        refuses: key "texture", "bulk_density", "water_content" (outside
        the relation's domain, its message gives the allowed range; also
        "bulk_density" when the relation gives no positive stress), "clay"
        or "sand".

    Examples
    --------
    >>> import drawbar
    >>> round(drawbar.precompression_stress("medium", "1.4g/cm3", "18%"), 3)  # -136 + 155 * 1.4 kPa
    81000.0
    >>> round(drawbar.precompression_stress("fine", 1450, 0.22))  # 4.19 + 202.54 * 1.45 - 10.92 * 22
    57633
    >>> round(drawbar.precompression_stress(bulk_density="1.5g/cm3", water_content="20%",
    ...                                     clay="10%", sand="80%"))  # coarse
    121900
    """
    if texture is None:
        if clay is None or sand is None:
            raise _einval("texture: give the texture class, or the clay and sand fractions",
                          "texture", "")
        texture = texture_eu_class(clay, sand)
    elif clay is not None or sand is not None:
        raise _einval(f"texture: give the texture class ('{texture}') or clay and sand, "
                      "not both", "texture", str(texture))
    cls = _texture_class(texture)
    values = []
    for key, v, dim, unit in (("bulk_density", bulk_density, "density", "kg/m^3, or '1.45g/cm3'"),
                              ("water_content", water_content, "ratio", "kg/kg, or '22%'")):
        if v is None:
            raise _einval(f"{key}: needed ({unit})", key, "")
        values.append(_quantity(v, dim, key, f"number ({unit})"))
    out = ffi.new("double *")
    err = new_error()
    rc = lib.drawbar_precompression_stress(cls, values[0], values[1], out, err)
    if rc != lib.DRAWBAR_OK:
        raise error_from(rc, err)
    return out[0]


class Horizon(NamedTuple):
    """One horizon (layer) of the soil's strength (``drawbar_horizon``): it
    holds the depths ``top < z <= bottom`` (a depth on a boundary belongs
    to the horizon above).  SI.

    Attributes
    ----------
    top, bottom : float
        Its upper and lower boundary, m below the surface (``bottom`` inf:
        it reaches down to any depth).
    strength : float
        Its precompression stress, Pa.
    source : str
        ``"given"``, or the estimate's source (Saffih-Hdadi et al. 2009).
    texture : str or None
        The estimate's texture class (None: given).
    bulk_density, water_content : float
        The estimate's dry bulk density (kg/m^3) and gravimetric water
        content (kg/kg); NaN when given.
    """
    top: float
    bottom: float
    strength: float
    source: str
    texture: Optional[str]
    bulk_density: float
    water_content: float


class SoilHorizons(tuple):
    """The soil's strength per horizon, a tuple of :class:`Horizon` from the
    surface down (:func:`soil_horizons`); ``text`` is the library's text
    form of it (``drawbar_soil_strength_format``), which
    ``drawbar compaction --soil-strength`` and the tractor file's
    ``[ballast] soil_strength`` read."""

    text: str
    cdata: Any

    def strength_at(self, depths) -> np.ndarray:
        """The strength at each depth (m, > 0), Pa
        (``drawbar_soil_strength_at``: a depth on a boundary belongs to the
        horizon above); InputError (key "z") below the last horizon."""
        z = np.atleast_1d(np.asarray(depths, dtype="f8"))
        out = np.empty(len(z))
        v = ffi.new("double *")
        for i, d in enumerate(z):
            err = new_error()
            rc = lib.drawbar_soil_strength_at(self.cdata, float(d), v, err)
            if rc != lib.DRAWBAR_OK:
                raise error_from(rc, err)
            out[i] = v[0]
        return out

    def __repr__(self) -> str:
        return f"SoilHorizons({self.text!r})"


def _bottom(v) -> float:
    """A horizon's bottom in m for drawbar_soil_strength_add (None: 0, the
    library's "without end"); an explicit depth must be > 0."""
    if v is None:
        return 0.0
    key = "bottom"
    b = _quantity(v, "length", key, "depth (m, or '30cm'; None: to any depth)")
    if not b > 0.0:  # 0 would be the library's "without end": say so, not silently
        raise _einval(f"{key}: {v!r} is not a depth below the surface (> 0 m; None: to "
                      "any depth)", key, str(v))
    return b


def _estimate_args(d: Mapping[str, Any]):
    """(class, rho_d kg/m^3, w kg/kg) of precompression_stress's arguments."""
    known = {"texture", "bulk_density", "water_content", "clay", "sand"}
    extra = sorted(set(d) - known)
    if extra:
        raise _einval(f"soil_strength: unknown argument '{extra[0]}' (allowed: "
                      f"{', '.join(sorted(known))})", "soil_strength", str(extra[0]))
    precompression_stress(**d)  # its checks and messages, named arguments
    tex = d.get("texture")
    cls = _texture_class(tex) if tex is not None else \
        lib.drawbar_texture_eu_index(texture_eu_class(d["clay"], d["sand"]).encode())
    return cls, parse_quantity(d["bulk_density"], "density"), \
        parse_quantity(d["water_content"], "ratio")


def _strength_struct(spec) -> Any:
    """A ``drawbar_soil_strength *`` of a horizon list: the library's text
    form, a pressure / dict (one horizon to any depth) or (bottom, strength)
    pairs, each horizon added and checked by the library."""
    s = ffi.new("drawbar_soil_strength *")
    err = new_error()
    if isinstance(spec, str):
        rc = lib.drawbar_soil_strength_parse(spec.encode(), s, err)
        if rc != lib.DRAWBAR_OK:
            e = error_from(rc, err)
            if not e.key:  # the parser names the horizon and the bad part, this the argument
                e.key = "soil_strength"
            raise e
        return s
    if isinstance(spec, Mapping) or np.isscalar(spec):
        spec = [(None, spec)]
    try:
        pairs = [tuple(p) for p in spec]
    except TypeError:
        raise _einval(f"soil_strength: {spec!r} is not a horizon list (text, or "
                      "(bottom, strength) pairs)", "soil_strength", str(spec)) from None
    if not pairs or any(len(p) != 2 for p in pairs):
        raise _einval(f"soil_strength: {spec!r}: expected one or more (bottom, strength) "
                      "pairs", "soil_strength", str(spec))
    lib.drawbar_soil_strength_init(s)
    for bottom, strength in pairs:
        b = _bottom(bottom)
        err = new_error()
        if isinstance(strength, Mapping):
            cls, rho, w = _estimate_args(strength)
            rc = lib.drawbar_soil_strength_add_estimate(s, b, cls, rho, w, err)
        else:
            S = _quantity(strength, "pressure", "sigma_pc",
                          "strength (Pa, '80kPa', or a dict of texture, bulk_density, "
                          "water_content)")
            rc = lib.drawbar_soil_strength_add(s, b, S, err)
        if rc != lib.DRAWBAR_OK:
            raise error_from(rc, err)
    err = new_error()
    rc = lib.drawbar_soil_strength_check(s, err)
    if rc != lib.DRAWBAR_OK:
        raise error_from(rc, err)
    return s


def _horizons_of(s) -> SoilHorizons:
    out, top = [], 0.0
    for i in range(s.n):
        h = s.h[i]
        bottom = h.bottom if h.bottom > 0.0 else math.inf
        est = h.texture > 0
        out.append(Horizon(top, bottom, h.sigma_pc, STRENGTH_SOURCE if est else "given",
                           TEXTURES_EU[h.texture - 1] if est else None,
                           h.rho_d if est else math.nan, h.w if est else math.nan))
        top = bottom
    H = SoilHorizons(out)
    buf = ffi.new("char[]", lib.DRAWBAR_SOIL_STRENGTH_TEXT_MAX)
    H.text = ffi.string(buf).decode() \
        if lib.drawbar_soil_strength_format(s, buf, lib.DRAWBAR_SOIL_STRENGTH_TEXT_MAX) >= 0 \
        else ""
    H.cdata = s
    return H


def soil_horizons(spec) -> SoilHorizons:
    """The soil's strength per horizon (topsoil, subsoil, ...), as the
    library reads it (``drawbar_soil_strength_parse`` or
    ``drawbar_soil_strength_add`` / ``_add_estimate``, then
    ``drawbar_soil_strength_check``; doc/model.md (S.16)): pass it, or
    its ``spec``, as ``soil_strength`` of :func:`compaction_profile`.

    Parameters
    ----------
    spec : str or sequence of (bottom, strength)
        The library's text form, horizons from the surface down separated
        by ',', each ``BOTTOM:STRENGTH`` or ``BOTTOM:CLASS:DENSITY:WATER``
        (an estimate), the last without ``BOTTOM:`` reaching down to any
        depth: ``"0.3m:40kPa,90kPa"``, ``"30cm:medium:1.35g/cm3:22%,
        fine:1.5g/cm3:20%"``.  Or pairs ``(bottom, strength)``: bottom in m
        (or "30cm"), None for "to any depth" (the last only); strength in
        Pa (or "40kPa"), or a dict of :func:`precompression_stress`'s
        arguments (``texture``, ``bulk_density``, ``water_content``, or
        ``clay`` and ``sand``) to estimate it.  A single pressure or dict:
        one horizon to any depth.

    Returns
    -------
    SoilHorizons
        A tuple of :class:`Horizon` (top, bottom m, strength Pa, source,
        and the estimate's soil), with ``text`` the library's spelling.

    Raises
    ------
    InputError
        A horizon the library refuses, its key and value: "bottom" (not
        below the one above, deeper than 10 m, or a horizon below one
        without a bottom), "sigma_pc" (not in (0, 10 MPa]), "texture",
        "bulk_density", "water_content" (the estimate's), "horizons" (more
        than 8), "soil_strength" (a text the parser refuses: the message
        names the horizon and the bad part).

    Examples
    --------
    >>> import drawbar
    >>> H = drawbar.soil_horizons("0.3m:40kPa,90kPa")
    >>> [(h.bottom, h.strength, h.source) for h in H]
    [(0.3, 40000.0, 'given'), (inf, 90000.0, 'given')]
    >>> H.strength_at([0.2, 0.3, 0.4]).tolist()  # 0.3 m: the horizon above
    [40000.0, 40000.0, 90000.0]
    >>> S = drawbar.soil_horizons([("30cm", "45kPa"), (None, dict(
    ...     texture="medium", bulk_density="1.5g/cm3", water_content="20%"))])
    >>> round(S[1].strength, 6), S[1].texture  # -136 + 155 * 1.5 kPa
    (96500.0, 'medium')
    """
    if isinstance(spec, SoilHorizons):
        return spec
    return _horizons_of(_strength_struct(spec))


class CompactionAxle:
    """The tyre of one axle as the stress model takes it (Keller's contact
    input, ``drawbar_contact_input``): one wheel at its static load.  SI.

    Attributes
    ----------
    F : float
        Static load of one wheel, N.
    p_i : float
        Inflation pressure, Pa.
    p_i_source : str
        Where ``p_i`` comes from: ``"tyre pressure"`` (the tractor's
        ``tyre_pressure_front/rear``), else ``"operating pressure"``
        (``operating_pressure_front/rear``, the pressure the calibrated rigid
        wheel runs at), else ``"recommended"`` (``p_r``: a rigid wheel of
        unknown pressure).
    p_r : float
        Recommended pressure for the load: the least that carries it, Pa.
    p_r_source : str
        ``"tyre table"`` (the tyre's load/inflation table) or ``"rule"``
        (the ETRTO scaling of doc/model.md section 13, an assumption).
    overloaded : bool
        The tyre cannot carry its load within its table (``p_r`` is then
        the table's largest pressure), or the rule's least pressure is above
        its maximum: the library's ``DRAWBAR_ERANGE``; the stresses are still
        those of the load, as in :func:`drawbar.ballast`.
    b, d : float
        Section width and overall unloaded diameter of the tyre, m (``d``:
        ``d_f``/``d_r``, else twice the wheel radius).
    """

    def __init__(self, used, tr: Tractor, axle: int, from_table: bool, overloaded: bool):
        self.F, self.p_i, self.p_r, self.b, self.d = used.F, used.p_i, used.p_r, used.b, used.d
        # the library's rule (drawbar_axle_pressure_source), its names
        source = lib.drawbar_axle_pressure_source(tr.cdata, axle, 0.0)
        self.p_i_source = ffi.string(lib.drawbar_pressure_source_name(source)).decode()
        self.p_r_source = "tyre table" if from_table else "rule"
        self.overloaded = overloaded

    def __repr__(self) -> str:
        return (f"CompactionAxle(F={self.F * 1e-3:.2f} kN, p_i={self.p_i * 1e-5:.2f} bar "
                f"({self.p_i_source}), p_r={self.p_r * 1e-5:.2f} bar ({self.p_r_source}), "
                f"b={self.b:.3f} m, d={self.d:.3f} m{', overloaded' if self.overloaded else ''})")


class CompactionProfile:
    """Result of :func:`compaction_profile`: per depth the vertical stress
    below the centre of one front and one rear wheel and the compaction risk.

    Attributes
    ----------
    z : numpy.ndarray
        Depths, m.
    sigma_front, sigma_rear : numpy.ndarray
        Vertical stress at ``z`` below one front / rear wheel at its static
        load, Pa ((S.1)-(S.8) of doc/model.md section 16).
    risk_front, risk_rear : numpy.ndarray
        ``sigma / strength`` (S.9), each depth against its own horizon's
        strength (``drawbar_compaction_risk``): above 1 the stress exceeds
        the soil's strength, the depth is at risk of compaction; NaN without
        a strength.
    strength : numpy.ndarray
        The soil's strength at each depth ``z``, Pa (NaN: not known).
    precompression_stress : float
        The soil's strength when it is the same at every depth, Pa (NaN:
        not known, or different per horizon: see ``strength``).
    horizons : SoilHorizons or None
        The horizons of the strength (:func:`soil_horizons`, each with its
        source), None when not known.
    strength_source : str
        Where it comes from: ``"given"`` (``precompression_stress``),
        ``"Saffih-Hdadi et al. (2009), ..."`` (estimated from
        ``soil_strength``), ``"horizons"`` (two or more), ``""`` (not
        known).
    soil_strength : dict or None
        The soil the strength is estimated from, in SI: ``texture`` (the
        class name), ``bulk_density`` (kg/m^3), ``water_content`` (kg/kg);
        None when not one estimated horizon.
    concentration : float
        Soehne's concentration factor used.
    front, rear : CompactionAxle
        The contact input of each axle.
    axles : tuple of CompactionAxle
        (front, rear).
    """

    z: np.ndarray
    sigma_front: np.ndarray
    sigma_rear: np.ndarray
    risk_front: np.ndarray
    risk_rear: np.ndarray
    strength: np.ndarray
    precompression_stress: float
    horizons: Optional[SoilHorizons] = None
    strength_source: str = ""
    soil_strength: Optional[dict] = None
    concentration: float
    front: CompactionAxle
    rear: CompactionAxle

    @property
    def axles(self):
        return (self.front, self.rear)

    def at_risk(self) -> np.ndarray:
        """The depths where either axle's risk exceeds 1 (empty without a
        precompression stress), m."""
        over = (self.risk_front > 1.0) | (self.risk_rear > 1.0)
        return self.z[over]

    def __len__(self) -> int:
        return len(self.z)

    def __repr__(self) -> str:
        s = self.precompression_stress
        est = " estimated" if self.soil_strength is not None else ""
        at = f", at risk {self.at_risk().round(3).tolist()} m"
        lim = f", S={s * 1e-3:.1f} kPa{est}{at}" if not math.isnan(s) else \
            f", S per horizon {self.horizons.text!r}{at}" if self.horizons is not None else ""
        return (f"CompactionProfile({len(self)} depths {self.z[0]:g}..{self.z[-1]:g} m, "
                f"sigma_front {self.sigma_front[0] * 1e-3:.1f}..{self.sigma_front[-1] * 1e-3:.1f}"
                f" kPa, sigma_rear {self.sigma_rear[0] * 1e-3:.1f}.."
                f"{self.sigma_rear[-1] * 1e-3:.1f} kPa{lim})")


def _depths(depths: Union[None, float, Sequence[float], np.ndarray]) -> np.ndarray:
    if depths is None:
        z = ffi.new("double[]", lib.DRAWBAR_COMPACTION_DEPTHS)
        n = lib.drawbar_compaction_depths_default(z, lib.DRAWBAR_COMPACTION_DEPTHS)
        return np.array(list(z)[:n], dtype="f8")
    try:
        z = np.atleast_1d(np.asarray(depths, dtype="f8"))
    except (TypeError, ValueError):
        raise _einval(f"depths: {depths!r} is not a sequence of depths in m", "depths",
                      str(depths)) from None
    if z.ndim != 1 or len(z) == 0:
        raise _einval(f"depths: expected one or more depths (a 1-D sequence), got shape "
                      f"{z.shape}", "depths", str(depths))
    bad = ~(np.isfinite(z) & (z > 0.0))
    if bad.any():
        raise _einval(f"depths: {z[bad][0]:g} m is not a depth > 0 (finite, m)", "depths",
                      str(z[bad][0]))
    return np.ascontiguousarray(z)


def _strength(precompression_stress: Union[None, float, str]) -> float:
    """The precompression stress in Pa, 0 when not given."""
    if precompression_stress is None:
        return 0.0
    key = "precompression_stress"
    S = _quantity(precompression_stress, "pressure", key, "stress (Pa, or '80kPa')")
    if not (S > 0.0 and math.isfinite(S)):
        raise _einval(f"{key}: {S:g} Pa is not a stress > 0 (None: not known)", key,
                      str(precompression_stress))
    return S




def compaction_profile(tractor: TractorLike, depths=None,
                       precompression_stress: Union[None, float, str] = None,
                       concentration: float = 4.5,
                       tyre_table_front: Optional[str] = None,
                       tyre_table_rear: Optional[str] = None, *,
                       reference: TractorLike = None,
                       soil_strength: Any = None) -> CompactionProfile:
    """The stress and the compaction risk per depth below one wheel of each
    axle at its static load (``drawbar_axle_compaction_profile``, doc/model.md
    section 16, (S.9)), with the pressures of the subsoil stress of
    :func:`drawbar.ballast`: the tyre's pressure, else its operating
    pressure, else the recommended one (``CompactionAxle.p_i_source``).

    Works on every tractor, also the options of the advice: the advised
    tractor of :func:`drawbar.tyre_pressure` (``best_tractor``, its tyres at
    the advised pressures) and the ballasted tractors of
    :func:`drawbar.ballast` (``front.tractor``, ``rear.tractor``, with
    ``reference`` the tractor as given, as the advice computes their stress).

    Parameters
    ----------
    tractor : Tractor or str
        A preset name, a tractor file, or a Tractor.
    depths : float or array_like, optional
        Depths, m, each > 0 (default 0.2, 0.3, ... 0.8 m,
        ``drawbar_compaction_depths_default``, the range the tools show).
    precompression_stress : float or str, optional
        The soil's precompression stress (Pa, or "80kPa"), > 0: the risk is
        the stress over it.  Default: not known (nor ``soil_strength``
        given), the risk NaN.
    concentration : float
        Soehne's concentration factor, (1, 20] (3 wet .. 6 dry soil; 3:
        Boussinesq), default 4.5 (the advice's).
    tyre_table_front, tyre_table_rear : str, optional
        Load/inflation table of ONE front (rear) tyre, "0.8bar:3150kg,
        1.2bar:3900kg, ..." (default: the tractor file's [ballast]
        tyre_table_front/_rear): the recommended pressure p_r is the least
        pressure of the table whose load carries the static wheel load
        (linear between the rows), else the ETRTO rule of section 13.
    reference : Tractor or str, optional
        The tractor as given whose static wheel loads fix the rule's
        reference load (``ref`` of ``drawbar_tyre_pressure_range``);
        default the tractor itself.  Pass the unballasted tractor with a
        ballasted one, as :func:`drawbar.ballast` does.
    soil_strength : dict, str, sequence or SoilHorizons, optional
        Instead of ``precompression_stress``: a dict of
        :func:`precompression_stress`'s arguments (the strength estimated
        from the soil, at every depth), or the strength per horizon
        (topsoil, subsoil, ...) as :func:`soil_horizons` takes it --
        ``"0.3m:40kPa,90kPa"``, ``[(0.3, 40e3), (None, dict(texture="fine",
        bulk_density=1500, water_content=0.2))]``: each depth's risk is its
        stress over the strength of its horizon (a depth on a boundary
        belongs to the horizon above); the horizons must reach the deepest
        depth.

    Returns
    -------
    CompactionProfile

    Raises
    ------
    InputError
        Bad input: a depth not > 0, a precompression stress not > 0, both
        it and ``soil_strength``, a soil the strength relation refuses (its
        key: "texture", "bulk_density", "water_content", "clay", "sand"), a
        horizon the library refuses (its key: "bottom", "sigma_pc", ...;
        "z" when the horizons end above a depth), a
        concentration outside (1, 20], a bad tyre table (the message names
        the argument), a tyre the stress model refuses (the library names
        the contact input, e.g. a section width ``b`` of 1.27 m or more).

    Notes
    -----
    The package draws nothing itself; with matplotlib (Debian's
    ``python3-matplotlib``) the figure, stress on x, depth down, is::

        import matplotlib.pyplot as plt
        plt.plot(C.sigma_front / 1e3, C.z, "o-", label="front")
        plt.plot(C.sigma_rear / 1e3, C.z, "o-", label="rear")
        plt.axvline(C.precompression_stress / 1e3, ls=":", label="precompression stress")
        plt.gca().invert_yaxis(); plt.xlabel("stress [kPa]"); plt.ylabel("depth [m]"); plt.legend()

    ``examples/python/compaction_profile.py`` draws
    ``doc/python/compaction_profile.png`` so.

    Examples
    --------
    >>> import drawbar
    >>> C = drawbar.compaction_profile("maxxum-115", precompression_stress="80kPa")
    >>> C.z.round(2).tolist()
    [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]
    >>> C.rear.p_i_source, round(C.rear.p_i * 1e-5, 2)
    ('operating pressure', 1.0)
    >>> bool(C.risk_rear[0] > 1 > C.risk_rear[-1])
    True

    The advised tractor of the tyre-pressure advice, at its pressures:

    >>> P = drawbar.tyre_pressure("maxxum-115", "tilled-loam", "0.35W")
    >>> A = drawbar.compaction_profile(P.best_tractor, depths=0.5)
    >>> A.rear.p_i_source, round(A.rear.p_i * 1e-5, 2)
    ('tyre pressure', 0.96)
    >>> bool(abs(A.sigma_rear[0] - P.rear.sigma_best) < 1e-9 * P.rear.sigma_best)
    True

    The soil's strength estimated from the soil (here -136 + 155 * 1.4 =
    81 kPa, a medium texture):

    >>> E = drawbar.compaction_profile("maxxum-115", soil_strength=dict(
    ...     texture="medium", bulk_density="1.4g/cm3", water_content="18%"))
    >>> round(E.precompression_stress * 1e-3, 6), E.strength_source[:26]
    (81.0, 'Saffih-Hdadi et al. (2009)')

    The strength per horizon, a topsoil of 40 kPa down to 0.3 m on a
    subsoil of 90 kPa (the 0.3 m row is the topsoil's):

    >>> T = drawbar.compaction_profile("maxxum-115", [0.2, 0.3, 0.4],
    ...                                soil_strength="0.3m:40kPa,90kPa")
    >>> (T.strength * 1e-3).tolist(), T.strength_source
    ([40.0, 40.0, 90.0], 'horizons')
    >>> bool(T.risk_rear[2] == T.sigma_rear[2] / 90e3)
    True

    A ballasted tractor of the ballast advice, with the tractor as given:

    >>> B = drawbar.ballast("maxxum-115", "tilled-loam", "0.35W")
    >>> R = drawbar.compaction_profile(B.rear.tractor, depths=0.5, reference="maxxum-115")
    >>> bool(abs(R.sigma_rear[0] - B.rear.sigma[1]) < 1e-9 * B.rear.sigma[1])
    True
    """
    tr = tractor_arg(tractor)
    ref = tr if reference is None else tractor_arg(reference)
    z = _depths(depths)
    S = _strength(precompression_stress)
    horizons = None
    if soil_strength is not None:
        if precompression_stress is not None:
            raise _einval("soil_strength: give the precompression stress or the soil to "
                          "estimate it from, not both", "soil_strength", str(soil_strength))
        horizons = soil_horizons(soil_strength)
    elif S > 0.0:
        horizons = soil_horizons(S)
    soil = None
    if horizons is not None and len(horizons) == 1 and horizons[0].texture is not None:
        h = horizons[0]
        soil = {"texture": h.texture, "bulk_density": h.bulk_density,
                "water_content": h.water_content}
    if isinstance(concentration, bool) or not isinstance(concentration, (int, float, np.number)):
        raise _einval(f"concentration: {concentration!r} is not a number in (1, 20]",
                      "concentration", str(concentration))
    _, po = _advice_options(tr, front_carrier=None, rear_ballast=None, max_mass=None,
                            min_front_share=None, max_subsoil_stress=None, stress_depth=None,
                            concentration=float(concentration),
                            tyre_table_front=tyre_table_front, tyre_table_rear=tyre_table_rear)
    v = po.stress.v
    nz = len(z)
    zc = ffi.from_buffer("double[]", z)
    C = CompactionProfile()
    C.z = z.copy()
    C.horizons = horizons
    C.soil_strength = soil
    if horizons is None:
        C.strength = np.full(nz, math.nan)
        C.strength_source = ""
    else:
        C.strength = horizons.strength_at(z)  # InputError "z" below the last horizon
        C.strength_source = horizons[0].source if len(horizons) == 1 else "horizons"
    uniform = horizons is not None and bool(np.all(C.strength == C.strength[0]))
    C.precompression_stress = float(C.strength[0]) if uniform else math.nan
    C.concentration = v
    for k, side in enumerate(("front", "rear")):
        sig = np.empty(nz)
        risk = np.empty(nz)
        used = ffi.new("drawbar_contact_input *")
        err = new_error()
        rc = lib.drawbar_axle_compaction_profile(
            tr.cdata, ref.cdata, k, po.table + k, 0.0, v, 0.0, zc, nz,
            ffi.from_buffer("double[]", sig), ffi.from_buffer("double[]", risk), used, err)
        if rc not in (lib.DRAWBAR_OK, lib.DRAWBAR_ERANGE):
            raise error_from(rc, err)
        # each depth against its horizon's strength (S.9), the library's
        overloaded = rc == lib.DRAWBAR_ERANGE
        err = new_error()
        rc = lib.drawbar_compaction_risk(horizons.cdata if horizons is not None else ffi.NULL,
                                         zc, ffi.from_buffer("double[]", sig), nz,
                                         ffi.from_buffer("double[]", risk), err)
        if rc != lib.DRAWBAR_OK:
            raise error_from(rc, err)
        setattr(C, "sigma_" + side, sig)
        setattr(C, "risk_" + side, risk)
        setattr(C, side, CompactionAxle(used, tr, k, po.table[k].npoints > 0, overloaded))
    return C
