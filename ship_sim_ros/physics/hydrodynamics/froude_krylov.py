"""Nonlinear Froude-Krylov and restoring forces by pressure integration over the instantaneous wetted hull.

Koskinen (2012, §4.1.2) obtains the Froude-Krylov and restoring forces "through integration of the static and
dynamic fluid pressure in the normal direction over the momentary wetted surface of the ship hull":

    F = −∬_{S_w(t)} p n dS,        M_G = −∬_{S_w(t)} p (r × n) dS,

with ``p = −ρ g z + p_dyn`` the undisturbed incident-wave pressure (Wheeler-stretched above the mean surface,
docs/conventions.md) and ``S_w(t)`` the part of the closed hull mesh below the incident-wave surface at the
hull's instantaneous position. Gravity is a separate force model.

The integral is that of :class:`ship_sim_ros.physics.geometry.wetted_surface.WettedSurfaceIntegrator`, exact for a
pressure linear over each triangle; in a regular wave or a sea of components the pressure at the vertices and the
integral are one compiled call (:func:`_regular_wave_loads`, :func:`_irregular_wave_loads`).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..common.kinematics import PITCH, POSITION, ROLL, YAW, rotation_matrix
from ..common.vector_math import COS_ARGUMENT_LIMIT, vector_cos
from ..geometry.hull import TriangleMesh
from ..geometry.wetted_surface import WettedSurfaceIntegrator, wetted_loads
from ..sea.waves import (
    component_phase_constants,
    component_sums,
    regular_wave_depth_factor,
    regular_wave_phase_constant,
)

__all__ = ["FroudeKrylovRestoring"]


@numba.njit(cache=True, fastmath={"contract"})
def _regular_wave_loads(vertices: np.ndarray, radius: float, rotation: np.ndarray, position: np.ndarray, t: float,
                        wave: np.ndarray, rho_g: float, vertex_loads: np.ndarray, normals: np.ndarray,
                        areas: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Froude-Krylov and restoring loads in a regular wave (or calm sea), world positions to loads in one kernel.

    ``p = ρ g (ζ − z) + ρ g ζ (F − 1)`` at each vertex (``WaveField.elevation_and_pressure``'s pressure,
    :func:`waves.regular_wave_depth_factor`), then :func:`wetted_loads`. The phase at a vertex is taken relative
    to G, ``(Rᵀk)·r + θ(G)``, with θ(G) modulo 2π, so that its cosine (:func:`vector_math.vector_cos`) sees
    arguments of at most ``k·radius + 2π``; ``radius`` bounds |r| over the vertices (libm's cosine beyond the
    reduction's range). Each loop is branch-free arithmetic over contiguous arrays that LLVM vectorises, with
    fused multiply-adds (``contract``: the results change by rounding only). A calm sea (a = 0) skips the wave terms.
    """
    n = vertices.shape[0]
    a, kx, ky, k, depth, e2 = wave[0], wave[1], wave[2], wave[3], wave[6], wave[7]
    constant = regular_wave_phase_constant(t, position[0], position[1], wave)
    bx = kx * rotation[0, 0] + ky * rotation[1, 0]
    by = kx * rotation[0, 1] + ky * rotation[1, 1]
    bz = kx * rotation[0, 2] + ky * rotation[1, 2]
    hx, hy, hz, z_g = rotation[2, 0], rotation[2, 1], rotation[2, 2], position[2]
    zeta = np.empty(n)
    height = np.empty(n)
    for v in range(n):
        rx, ry, rz = vertices[v, 0], vertices[v, 1], vertices[v, 2]
        zeta[v] = bx * rx + by * ry + bz * rz + constant  # the phase, overwritten by ζ below
        height[v] = hx * rx + hy * ry + hz * rz + z_g
    submergence = height  # reused in place: ζ − z
    if a == 0.0:  # calm water: p = −ρ g z
        pressure = np.empty(n)
        for v in range(n):
            submergence[v] = -height[v]
            pressure[v] = submergence[v] * rho_g
        return wetted_loads(vertex_loads, vertices, normals, areas, triangles, submergence, pressure)
    if k * radius + 7.0 <= COS_ARGUMENT_LIMIT:
        for v in range(n):
            zeta[v] = a * vector_cos(zeta[v])
    else:
        for v in range(n):
            zeta[v] = a * math.cos(zeta[v])
    pressure = np.empty(n)
    if depth == 0.0:  # the cases of waves.regular_wave_depth_factors, inlined here to fuse the multiply-adds
        for v in range(n):
            pressure[v] = zeta[v] * regular_wave_depth_factor(height[v], zeta[v], k, 0.0, 0.0)
    elif e2 == 0.0:
        for v in range(n):
            pressure[v] = zeta[v] * regular_wave_depth_factor(height[v], zeta[v], k, depth, 0.0)
    else:
        for v in range(n):
            pressure[v] = zeta[v] * regular_wave_depth_factor(height[v], zeta[v], k, depth, e2)
    for v in range(n):
        submergence[v] = zeta[v] - height[v]
        pressure[v] = (submergence[v] + pressure[v]) * rho_g
    return wetted_loads(vertex_loads, vertices, normals, areas, triangles, submergence, pressure)


@numba.njit(cache=True)
def _irregular_wave_loads(vertices: np.ndarray, rotation: np.ndarray, position: np.ndarray, t: float, wave: tuple,
                          rho_g: float, vertex_loads: np.ndarray, normals: np.ndarray, areas: np.ndarray,
                          triangles: np.ndarray) -> np.ndarray:
    """Froude-Krylov and restoring loads in a sea of N ≥ 2 components (``WaveField.component_parameters``).

    The pressure of ``WaveField.elevation_and_pressure`` (its component sums, :func:`waves.component_sums`, in the
    field's working precision) with phases relative to G, at the vertices, then :func:`wetted_loads`; one compiled
    call from the ship's position to the loads.
    """
    phase, omega, kx, ky, kx_w, ky_w, a_w, k_w, near_w, far_w, k_far_w, has_far, depth = wave
    n = vertices.shape[0]
    relative_x = np.empty(n, dtype=kx_w.dtype)
    relative_y = np.empty(n, dtype=kx_w.dtype)
    height = np.empty(n)
    for v in range(n):
        rx, ry, rz = vertices[v, 0], vertices[v, 1], vertices[v, 2]
        relative_x[v] = rotation[0, 0] * rx + rotation[0, 1] * ry + rotation[0, 2] * rz
        relative_y[v] = rotation[1, 0] * rx + rotation[1, 1] * ry + rotation[1, 2] * rz
        height[v] = rotation[2, 0] * rx + rotation[2, 1] * ry + rotation[2, 2] * rz + position[2]
    constants = component_phase_constants(t, position[0], position[1], phase, omega, kx, ky, kx_w)
    zeta, correction = component_sums(kx_w, ky_w, constants, a_w, k_w, near_w, far_w, k_far_w, has_far, depth,
                                       relative_x, relative_y, height, True)
    submergence = np.empty(n)
    pressure = np.empty(n)
    for v in range(n):
        submergence[v] = zeta[v] - height[v]
        pressure[v] = ((zeta[v] - height[v]) + correction[v]) * rho_g
    return wetted_loads(vertex_loads, vertices, normals, areas, triangles, submergence, pressure)

class FroudeKrylovRestoring:
    """Force model: incident-wave (Froude-Krylov) plus hydrostatic restoring pressure loads, body frame, about G.

    ``force(state, t)`` integrates ``p = −ρ g z + p_dyn`` (``wave.elevation_and_pressure``) over the hull
    below the local incident-wave surface at the body's instantaneous position (Koskinen 2012, §4.1.2, eq. 8).
    """

    name = "froude_krylov"

    def __init__(self, surface: TriangleMesh | WettedSurfaceIntegrator, wave, rho: float) -> None:
        """``surface``: the closed body-frame hull mesh (origin at G), or its integrator when the model assembly
        shares one with the hydrostatics."""
        self.integrator = surface if isinstance(surface, WettedSurfaceIntegrator) else WettedSurfaceIntegrator(surface)
        self.wave = wave
        self.rho = float(rho)
        regular = getattr(wave, "regular_parameters", None)
        self._regular = regular() if regular is not None else None
        components = getattr(wave, "component_parameters", None)
        self._components = components() if components is not None and self._regular is None else None
        self._rho_g = self.rho * getattr(wave, "g", 0.0)
        self._vertices = self.integrator.vertices
        self._radius = self.integrator.radius
        self._kernel_data = self.integrator.kernel_data

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        rotation = rotation_matrix(state[ROLL], state[PITCH], state[YAW])
        if self._regular is not None:
            return _regular_wave_loads(self._vertices, self._radius, rotation, state[POSITION], t, self._regular,
                                       self._rho_g, *self._kernel_data)
        if self._components is not None:
            return _irregular_wave_loads(self._vertices, rotation, state[POSITION], t, self._components, self._rho_g,
                                         *self._kernel_data)
        x, y, z = self.integrator.world_coordinates(rotation, state[POSITION])
        elevation, pressure = self.wave.elevation_and_pressure(x, y, z, t, self.rho)
        return self.integrator.loads(elevation - z, pressure)
