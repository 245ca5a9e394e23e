"""Section geometry of the immersed hull: per station, the waterline breadth, draught, area coefficient and bilge.

The input of every strip-wise method: strip theory's Lewis sections (Salvesen, Tuck & Faltinsen 1970) and Ikeda's
roll damping components (Himeno 1981). At each station below a waterline:

    B_s (waterline breadth),  T_s (draught from the section's keel),  σ_s = S_s/(B_s T_s),  S_s = σ_s B_s T_s,

the depth of the immersed area's centroid below the waterline where the hull gives it, and the bilge radius R_s
of a rounded rectangular section with that σ (:func:`bilge_radius_estimate`). Dry and degenerate stations have
zeros. The stations ``x`` are in the frame of the caller: the hull frame (from the aft perpendicular) for the roll
damping of a ship upright at even keel (:func:`section_geometry_from_hull`), the body frame (from G) for strip
theory at the calm-water equilibrium (``physics.hydrodynamics.strip_theory.section_geometry``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .hull import Hull, ImmersedSections

__all__ = ["SectionGeometry", "bilge_radius_estimate", "section_geometry_from_hull"]

_Array = NDArray[np.float64]

_FIELDS = ("x", "breadth", "draught", "area_coefficient", "bilge_radius")


def bilge_radius_estimate(breadth: ArrayLike, draught: ArrayLike, area_coefficient: ArrayLike) -> _Array:
    """Bilge radius of a rounded rectangular section with the given area coefficient.

    A rectangle ``B × d`` whose two bilge corners are rounded with radius R has the area
    ``B d − (2 − π/2) R²``, so (Ikeda's estimate, Himeno 1981; ITTC 7.5-02-07-04.5)

        R = 2d sqrt(H0 (σ − 1)/(π − 4)),   H0 = B/(2d),

    limited to ``R ≤ min(d, B/2)`` (a semicircle-like bilge). Sections with σ ≥ 1 have R = 0 (sharp or
    bulbous); degenerate sections (B or d zero) have R = 0.

    Args:
        breadth: waterline breadths B [m].
        draught: section draughts d [m].
        area_coefficient: σ = S/(B d) [-].

    Returns:
        Bilge radii [m], same shape as the broadcast inputs.
    """
    b, d, s = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (breadth, draught, area_coefficient)))
    ok = (b > 0.0) & (d > 0.0)
    h0 = np.where(ok, b / np.where(ok, 2.0 * d, 1.0), 0.0)
    arg = np.clip(h0 * (s - 1.0) / (math.pi - 4.0), 0.0, None)
    radius = 2.0 * d * np.sqrt(arg)
    return np.where(ok, np.minimum(radius, np.minimum(d, 0.5 * b)), 0.0)


@dataclass(frozen=True)
class SectionGeometry:
    """Per-station geometry of the underwater hull: the input of strip theory and of the strip-wise Ikeda components.

    Attributes:
        x: (n,) increasing longitudinal positions [m], in the caller's frame (module docstring).
        breadth: (n,) waterline breadths B_s [m].
        draught: (n,) section draughts T_s from the local keel to the waterline [m].
        area_coefficient: (n,) σ_s = S_s/(B_s T_s) [-] (0 for dry or degenerate sections).
        bilge_radius: (n,) bilge radii R_s [m].
        centroid_depth: (n,) depth of the immersed area's centroid below the waterline [m], or ``None``
            for sections given by their coefficients only (:meth:`from_arrays`).
    """

    x: _Array
    breadth: _Array
    draught: _Array
    area_coefficient: _Array
    bilge_radius: _Array
    centroid_depth: _Array | None = None

    def __post_init__(self) -> None:
        arrays = [np.asarray(getattr(self, name), dtype=float).ravel() for name in _FIELDS]
        if self.centroid_depth is not None:
            arrays.append(np.asarray(self.centroid_depth, dtype=float).ravel())
        if len({a.size for a in arrays}) != 1 or arrays[0].size < 2:
            raise ValueError("section arrays must have the same length, at least 2")
        if np.any(np.diff(arrays[0]) <= 0.0):
            raise ValueError("section positions x must be strictly increasing")
        if any(np.any(~np.isfinite(a)) for a in arrays) or any(np.any(a < 0.0) for a in arrays[1:len(_FIELDS)]):
            raise ValueError("section geometry must be finite, breadths, draughts, sigma and radii >= 0")
        for name, value in zip(_FIELDS + ("centroid_depth",), arrays):
            object.__setattr__(self, name, value)

    @classmethod
    def from_arrays(cls, x: ArrayLike, breadth: ArrayLike, draught: ArrayLike, area_coefficient: ArrayLike,
                    bilge_radius: ArrayLike | None = None) -> SectionGeometry:
        """Sections from arrays; the bilge radius defaults to :func:`bilge_radius_estimate`."""
        radius = bilge_radius_estimate(breadth, draught, area_coefficient) if bilge_radius is None else bilge_radius
        return cls(np.asarray(x, float), np.asarray(breadth, float), np.asarray(draught, float),
                   np.asarray(area_coefficient, float), np.asarray(radius, float))

    @classmethod
    def from_immersed(cls, x: ArrayLike, immersed: ImmersedSections) -> SectionGeometry:
        """Sections at stations ``x`` from the immersed-section properties of a hull (:meth:`Hull.immersed_sections`).

        ``σ_s = S_s/(B_s T_s)`` (0 where the section is dry), the bilge radius estimated
        (:func:`bilge_radius_estimate`) and the centroid depth kept.
        """
        breadth, draught = immersed.breadth, immersed.draught
        ok = (breadth > 0.0) & (draught > 0.0)
        sigma = np.where(ok, immersed.area / np.where(ok, breadth * draught, 1.0), 0.0)
        radius = bilge_radius_estimate(breadth, draught, sigma)
        return cls(np.asarray(x, float), np.asarray(breadth, float), np.asarray(draught, float), sigma, radius,
                   np.asarray(immersed.centroid_depth, float))

    @property
    def area(self) -> _Array:
        """Sectional areas S_s = σ B T [m²]."""
        return self.area_coefficient * self.breadth * self.draught

    @property
    def volume(self) -> float:
        """Displaced volume ∇ = ∫ S dx (trapezoidal rule) [m³]."""
        return float(np.trapezoid(self.area, self.x))


def section_geometry_from_hull(hull: Hull, draught: float) -> SectionGeometry:
    """Section geometry of a hull floating upright at even keel with the waterline ``draught`` above the baseline.

    For every station: the waterline breadth ``B_s = 2 y(T)``, the local draught ``T_s = T − z_keel`` (z_keel the
    lowest point of the section, above the baseline where the keel rises aft), the area below the waterline by
    Green's theorem on the offsets polyline (:meth:`Hull.immersed_sections`), ``σ_s = S_s/(B_s T_s)`` and the
    bilge radius of a rounded section with that σ (:func:`bilge_radius_estimate`). Dry stations and those of
    zero breadth get zeros.

    Args:
        hull: the hull (hull frame: x from the AP, z up from the keel).
        draught: height of the waterline above the baseline [m].

    Returns:
        :class:`SectionGeometry` at the hull's stations (x from the AP).
    """
    if not (math.isfinite(draught) and draught > 0.0):
        raise ValueError(f"draught must be positive, found {draught!r}")
    return SectionGeometry.from_immersed(hull.stations, hull.immersed_sections(draught))
