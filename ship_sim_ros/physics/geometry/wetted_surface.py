"""Pressure integration over the wetted part of a closed triangle mesh: the integrator that the hydrostatics and the
nonlinear Froude-Krylov force share.

For a pressure ``p`` given at the vertices of a closed body-frame mesh (origin at G), the loads of the part of the
mesh where the submergence is positive are

    F = −∬_{S_w} p n dS,        M_G = −∬_{S_w} p (r × n) dS.

The integral is exact for a pressure that is linear over each triangle: fully wet triangles are summed through
one precomputed (6 × vertices) matrix, and the few triangles that the waterline cuts are clipped exactly where
the linearly interpolated submergence vanishes. For calm water the pressure is linear in depth, so the
hydrostatics of a polyhedral hull (a box, say) are exact at any mesh resolution.

The cut triangles are found from each triangle's wetness code, which the integrator's triangle table keeps between
evaluations and updates only around the vertices whose wetness changed (:func:`wetted_loads`): the table is
mutable state of the integrator, always consistent with the last evaluation, so the loads never depend on the order
of evaluations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from .hull import TriangleMesh

__all__ = ["WettedSurfaceIntegrator", "WetSurface", "triangle_pressure_loads", "wetted_loads"]


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product, cheaper than ``np.cross`` for the small arrays of the time step."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def triangle_pressure_loads(corners: np.ndarray, pressures: np.ndarray, areas: np.ndarray,
                            normals: np.ndarray) -> np.ndarray:
    """Force and moment about the origin of a linear pressure on flat triangles, ``−∫ p [n, r × n] dA``.

    For ``p`` linear over a triangle with corner values ``p_i`` at ``r_i`` (Zienkiewicz & Taylor, The Finite
    Element Method, vol. 1, area-coordinate integrals):
    ``∫ p dA = A/3 Σ p_i`` and ``∫ p r dA = A/12 (Σ p_i r_i + Σ p_i Σ r_j)``.

    Args:
        corners: (C, 3, 3) corner coordinates.
        pressures: (C, 3) corner pressures.
        areas: (C,) areas.
        normals: (C, 3) outward unit normals.

    Returns:
        (C, 6) loads ``[Fx, Fy, Fz, Mx, My, Mz]``.
    """
    p_sum = pressures.sum(axis=1)
    loads = np.empty((corners.shape[0], 6))
    loads[:, :3] = -(areas * p_sum / 3.0)[:, None] * normals
    first_moment = (areas / 12.0)[:, None] * (
        np.einsum("cv,cvj->cj", pressures, corners) + p_sum[:, None] * corners.sum(axis=1)
    )
    loads[:, 3:] = -_cross(first_moment, normals)
    return loads


@dataclass(frozen=True)
class WetSurface:
    """The wetted part of a mesh as explicit triangles (for hydrostatics, not for the time step).

    Attributes:
        corners: (T, 3, 3) corners of the wet triangles, in the frame of the vertices given.
        areas: (T,) areas.
        normals: (T, 3) outward unit normals in that frame.
        waterline: (W, 2, 3) waterline segments, oriented anticlockwise around the waterplane seen from above
            (the wetted surface to their right... i.e. ``(end − start)·(ẑ × n) > 0``).
    """

    corners: np.ndarray
    areas: np.ndarray
    normals: np.ndarray
    waterline: np.ndarray

# A triangle's wetness code is w0 + 2 w1 + 4 w2 (w_i = 1 when corner i is wet). For the cut ones (codes 1 to 6), the
# lone corner is the only wet one (codes 1, 2, 4) or the only dry one (codes 3, 5, 6).
_LONE_CORNER = np.array([0, 0, 1, 2, 2, 1, 0, 0])
_LONE_IS_WET = np.array([False, True, True, False, True, False, False, False])
# For the compiled loop, per code: the lone corner and the next two in the triangle's orientation, and s = ±1.
_CUT_CORNERS = np.array([[0, 1, 2], [0, 1, 2], [1, 2, 0], [2, 0, 1], [2, 0, 1], [1, 2, 0], [0, 1, 2], [0, 1, 2]])
_CUT_SIGN = np.where(_LONE_IS_WET, 1.0, -1.0)


# Columns of the integrator's int32 triangle table (WettedSurfaceIntegrator.kernel_data's ``triangles``), rows by
# triangle: the corners; the vertex-to-triangle incidences, 3 per row, sorted by vertex (incidence i at row i // 3,
# column _INCIDENCES + i % 3); in the first Nv + 1 rows, the offsets of each vertex's incidences; in the first Nv
# rows, each vertex's wetness at the previous evaluation; each triangle's wetness code at the previous evaluation.
_INCIDENCES = 3
_OFFSETS = 6
_PREVIOUS_WET = 7
_PREVIOUS_CODE = 8
TRIANGLE_TABLE_COLUMNS = 9


@numba.njit(inline="always")
def _table_code(table: np.ndarray, c: int) -> int:
    """Triangle c's wetness code from the wetness stored in the triangle table."""
    return (table[table[c, 0], _PREVIOUS_WET] + 2 * table[table[c, 1], _PREVIOUS_WET]
            + 4 * table[table[c, 2], _PREVIOUS_WET])


@numba.njit(inline="always")
def _compact_cut_triangles(codes: np.ndarray, cut: np.ndarray, cut_codes: np.ndarray) -> int:
    """The indices and codes of the cut triangles (codes 1 to 6) into ``cut``, ``cut_codes``; their number.

    Branch-free: every index is written and the count advances only for a cut triangle."""
    n_cut = 0
    for c in range(codes.size):
        code = codes[c]
        cut[n_cut] = c
        cut_codes[n_cut] = code
        n_cut += 1 if (code != 0) & (code != 7) else 0
    return n_cut


@numba.njit(cache=True, fastmath={"contract"})
def wetted_loads(vertex_loads: np.ndarray, vertices: np.ndarray, normals: np.ndarray, areas: np.ndarray,
                  triangles: np.ndarray, submergence: np.ndarray, pressure: np.ndarray) -> np.ndarray:
    """The loads of :meth:`WettedSurfaceIntegrator.loads`, compiled (numba): one pass over vertices and triangles.

    Written as loops because, for the ~3000 triangles of a hull, numpy's fancy indexing of the few cut ones cost
    more than the arithmetic (60 of the 90 µs of an evaluation, profiled); the cut triangles' vectors are formed
    from the vertices on the fly, which reads far less memory than tables of them would.

    Finding the cut triangles: with the integrator's triangle table (``triangles`` of
    :attr:`WettedSurfaceIntegrator.kernel_data`, ``TRIANGLE_TABLE_COLUMNS`` columns), each triangle's wetness code
    is kept from the previous evaluation and recomputed only for the triangles around the vertices whose wetness
    changed (a few per time step), instead of gathering the three corners of every triangle; the codes are then
    exactly those of the current wetness, whatever the history, so the loads do not depend on it. A plain (K, 3)
    ``triangles`` array gathers every triangle's corners.

    A cut triangle adds ``s·(sub-triangle loads − share of the lone corner)`` (see
    :meth:`WettedSurfaceIntegrator.loads`). With the lone corner r0, edges e1, e2 to the next corners in the
    triangle's orientation, zero crossings at t1, t2 and corner pressures p0, p1', p2' of the sub-triangle (area
    w = A t1 t2), :func:`triangle_pressure_loads` reduces to ``F = −w (Σp)/3 n`` and
    ``M = −(w/12)[4 Σp r0 + (p1' + Σp) t1 e1 + (p2' + Σp) t2 e2] × n``; the share of the lone corner's pressure p0
    in the assembled loads is ``−p0 [A/3 n, A/12 (r0 + r0 + r1 + r2) × n]``.
    """
    n_vertices = submergence.size
    n_triangles = triangles.shape[0]
    wet_pressure = np.empty(n_vertices)
    for v in range(n_vertices):
        wet_pressure[v] = pressure[v] if submergence[v] > 0.0 else 0.0
    loads = np.dot(vertex_loads, wet_pressure)
    cut = np.empty(n_triangles, dtype=np.int32)
    cut_codes = np.empty(n_triangles, dtype=np.int32)
    if triangles.shape[1] >= TRIANGLE_TABLE_COLUMNS:
        changed = np.empty(n_vertices, dtype=np.int32)
        n_changed = 0
        for v in range(n_vertices):
            wet = 1 if submergence[v] > 0.0 else 0
            if wet != triangles[v, _PREVIOUS_WET]:
                triangles[v, _PREVIOUS_WET] = wet
                changed[n_changed] = v
                n_changed += 1
        if 8 * n_changed > n_vertices:  # a new waterline (another caller's pose): every code afresh
            for c in range(n_triangles):
                triangles[c, _PREVIOUS_CODE] = _table_code(triangles, c)
        else:  # only the triangles around the vertices whose wetness changed
            for j in range(n_changed):
                v = changed[j]
                for i in range(triangles[v, _OFFSETS], triangles[v + 1, _OFFSETS]):
                    c = triangles[i // 3, _INCIDENCES + i % 3]
                    triangles[c, _PREVIOUS_CODE] = _table_code(triangles, c)
        n_cut = _compact_cut_triangles(triangles[:, _PREVIOUS_CODE], cut, cut_codes)
    else:
        wet_flags = np.empty(n_vertices, dtype=np.int32)
        for v in range(n_vertices):
            wet_flags[v] = 1 if submergence[v] > 0.0 else 0
        plain_codes = np.empty(n_triangles, dtype=np.int32)
        for c in range(n_triangles):
            plain_codes[c] = (wet_flags[triangles[c, 0]] + 2 * wet_flags[triangles[c, 1]]
                              + 4 * wet_flags[triangles[c, 2]])
        n_cut = _compact_cut_triangles(plain_codes, cut, cut_codes)
    f0 = f1 = f2 = m0 = m1 = m2 = 0.0
    for j in range(n_cut):
        c, code = cut[j], cut_codes[j]
        corners = _CUT_CORNERS[code]
        i0, i1, i2 = triangles[c, corners[0]], triangles[c, corners[1]], triangles[c, corners[2]]
        d0, p0 = submergence[i0], pressure[i0]
        t1 = d0 / (d0 - submergence[i1])
        t2 = d0 / (d0 - submergence[i2])
        p1 = p0 + t1 * (pressure[i1] - p0)
        p2 = p0 + t2 * (pressure[i2] - p0)
        sign = _CUT_SIGN[code]
        area = areas[c]
        weight = sign * area * t1 * t2
        p_sum = p0 + p1 + p2
        share = sign * p0  # the lone corner's pressure, removed with the sign of the correction
        force_coefficient = weight * p_sum / -3.0 + share * area / 3.0
        c0 = weight * p_sum / -3.0 + share * area / 6.0
        c1 = weight * (p1 + p_sum) * t1 / -12.0
        c2 = weight * (p2 + p_sum) * t2 / -12.0
        share_sum = share * area / 12.0
        x0, y0, z0 = vertices[i0, 0], vertices[i0, 1], vertices[i0, 2]
        x1, y1, z1 = vertices[i1, 0], vertices[i1, 1], vertices[i1, 2]
        x2, y2, z2 = vertices[i2, 0], vertices[i2, 1], vertices[i2, 2]
        lx = c0 * x0 + c1 * (x1 - x0) + c2 * (x2 - x0) + share_sum * (x1 + x2)
        ly = c0 * y0 + c1 * (y1 - y0) + c2 * (y2 - y0) + share_sum * (y1 + y2)
        lz = c0 * z0 + c1 * (z1 - z0) + c2 * (z2 - z0) + share_sum * (z1 + z2)
        nx, ny, nz = normals[c, 0], normals[c, 1], normals[c, 2]
        f0 += force_coefficient * nx
        f1 += force_coefficient * ny
        f2 += force_coefficient * nz
        m0 += ly * nz - lz * ny
        m1 += lz * nx - lx * nz
        m2 += lx * ny - ly * nx
    loads[0] += f0
    loads[1] += f1
    loads[2] += f2
    loads[3] += m0
    loads[4] += m1
    loads[5] += m2
    return loads


def triangle_table(triangles: np.ndarray, n_vertices: int) -> np.ndarray:
    """The int32 triangle table of :func:`wetted_loads` for a mesh of ``n_vertices`` (columns: see its comment).

    All vertices and triangles start dry (wetness and codes 0), a consistent state. A mesh with fewer triangles
    than ``n_vertices + 1`` (no closed mesh) gets the plain (K, 3) corners.
    """
    triangles = np.asarray(triangles, dtype=np.int32)
    n_triangles = triangles.shape[0]
    if n_triangles < n_vertices + 1:
        return np.ascontiguousarray(triangles)
    table = np.zeros((n_triangles, TRIANGLE_TABLE_COLUMNS), dtype=np.int32)
    table[:, :3] = triangles
    corners = triangles.ravel()
    order = np.argsort(corners, kind="stable")
    table[:, _INCIDENCES:_INCIDENCES + 3] = (order // 3).astype(np.int32).reshape(n_triangles, 3)
    table[:n_vertices + 1, _OFFSETS] = np.concatenate(([0], np.cumsum(np.bincount(corners, minlength=n_vertices))))
    return table


class WettedSurfaceIntegrator:
    """Pressure integration over the wetted part of a closed body-frame mesh (origin at G).

    Precomputes, once, the linear map from vertex pressures to the 6-vector load of a fully wet mesh. Each
    evaluation then costs one matrix-vector product plus an exact clip of the triangles the waterline cuts.
    """

    def __init__(self, mesh: TriangleMesh) -> None:
        self.mesh = mesh
        self._vertices = np.ascontiguousarray(mesh.vertices)
        # Homogeneous coordinates: world = [R | x_G] @ [r; 1] is one small matrix product.
        self._vertices_h = np.ascontiguousarray(np.vstack([mesh.vertices.T, np.ones(mesh.vertices.shape[0])]))
        self._triangles = mesh.triangles
        self._corner_columns = tuple(np.ascontiguousarray(mesh.triangles[:, i]) for i in range(3))
        # _rolled[k, l] lists triangle k's corners starting at corner l, orientation kept.
        self._rolled = np.stack([np.roll(mesh.triangles, -shift, axis=1) for shift in range(3)], axis=1)
        self._areas = mesh.areas
        self._normals = mesh.normals
        corners = self._vertices[self._triangles]
        corner_sum = corners.sum(axis=1)
        # Per triangle and corner: d(load)/d(p_corner), from triangle_pressure_loads.
        per_corner = np.empty((self._triangles.shape[0], 3, 6))
        per_corner[:, :, :3] = -(self._areas / 3.0)[:, None, None] * self._normals[:, None, :]
        lever = (self._areas / 12.0)[:, None, None] * (corners + corner_sum[:, None, :])
        per_corner[:, :, 3:] = -_cross(lever, self._normals[:, None, :])
        assembled = np.zeros((self._vertices.shape[0], 6))
        np.add.at(assembled, self._triangles.ravel(), per_corner.reshape(-1, 6))
        self._vertex_loads = np.ascontiguousarray(assembled.T)  # (6, Nv): the loads per unit vertex pressure
        self._triangles_c = triangle_table(self._triangles, self._vertices.shape[0])
        self._radius = float(np.sqrt((self._vertices ** 2).sum(axis=1)).max()) if self._vertices.size else 0.0
        self._normals_c = np.ascontiguousarray(self._normals, dtype=np.float64)

    @property
    def vertices(self) -> np.ndarray:
        """(Nv, 3) body-frame vertices."""
        return self._vertices

    def world_vertices(self, rotation: np.ndarray, position: np.ndarray) -> np.ndarray:
        """(Nv, 3) vertices in the world frame for a body at ``position`` with body-to-world ``rotation``."""
        return self._vertices @ rotation.T + position

    def world_coordinates(self, rotation: np.ndarray, position: np.ndarray) -> np.ndarray:
        """(3, Nv) world x, y, z rows of the vertices: the same as :meth:`world_vertices`, laid out for speed."""
        transform = np.empty((3, 4))
        transform[:, :3] = rotation
        transform[:, 3] = position
        return transform @ self._vertices_h

    def _cut_triangles(self, wet: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The triangles the waterline cuts, the index of their lone corner, and whether it is the wet one."""
        wet8 = wet.view(np.int8)
        c0, c1, c2 = self._corner_columns
        code = wet8[c0] + 2 * wet8[c1] + 4 * wet8[c2]
        cut = np.flatnonzero((code != 0) & (code != 7))
        code = code[cut]
        return cut, _LONE_CORNER[code], _LONE_IS_WET[code]

    def loads(self, submergence: np.ndarray, pressure: np.ndarray) -> np.ndarray:
        """Body-frame ``[F, M_G]`` of the pressure over the part of the mesh where ``submergence > 0``.

        Args:
            submergence: (Nv,) local incident-wave elevation minus vertex height, positive when wet.
            pressure: (Nv,) total pressure at the vertices (its linear interpolant is integrated).

        The fully wet triangles come from one matrix-vector product of the wet vertex pressures. A cut
        triangle with one lone corner (the only wet one, or the only dry one) is split at the zero of the
        interpolated submergence along its two edges from that corner; the sub-triangle at the lone corner
        is added (lone corner wet) or removed from the whole triangle (lone corner dry). The assembled product
        already holds that triangle's share of the lone corner's pressure (wet) or lacks it (dry), so the
        correction is ``s·(sub-triangle − share of the lone corner)`` with ``s = ±1``.
        """
        return wetted_loads(self._vertex_loads, self._vertices, self._normals_c, self._areas, self._triangles_c,
                             np.ascontiguousarray(submergence, dtype=np.float64),
                             np.ascontiguousarray(pressure, dtype=np.float64))

    @property
    def radius(self) -> float:
        """The largest distance of a vertex from the origin (G) [m]."""
        return self._radius

    @property
    def kernel_data(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(vertex_loads, normals, areas, triangles)`` as the compiled :func:`wetted_loads` takes them after the
        vertices: the (6, Nv) loads per unit vertex pressure, the (K, 3) normals, the (K,) areas and the int32
        triangle table (:func:`triangle_table`: rows by triangle, the corners in its first 3 columns, then the
        incidences and the wetness of the previous evaluation, which :func:`wetted_loads` updates in place),
        contiguous. Pass the same arrays to every evaluation; they belong to this integrator."""
        return self._vertex_loads, self._normals_c, self._areas, self._triangles_c

    def wet_surface(self, points: np.ndarray, submergence: np.ndarray) -> WetSurface:
        """The wetted triangles and the waterline, with corners taken from ``points`` (e.g. world vertices).

        ``points`` must be a rigid motion of the body-frame vertices; normals are recomputed in their frame.
        Cut triangles are split exactly as in :meth:`loads`.
        """
        wet = submergence > 0.0
        pieces = [points[self._triangles[wet[self._triangles].all(axis=1)]]]
        cut, lone, lone_is_wet = self._cut_triangles(wet)
        waterline = np.empty((0, 2, 3))
        if cut.size:
            triangles = self._rolled[cut, lone]
            d = submergence[triangles]
            t1 = d[:, 0] / (d[:, 0] - d[:, 1])
            t2 = d[:, 0] / (d[:, 0] - d[:, 2])
            r = points[triangles]
            s1 = r[:, 0] + t1[:, None] * (r[:, 1] - r[:, 0])
            s2 = r[:, 0] + t2[:, None] * (r[:, 2] - r[:, 0])
            dry = ~lone_is_wet
            pieces += [np.stack([r[:, 0], s1, s2], axis=1)[lone_is_wet],
                       np.stack([s1, r[:, 1], r[:, 2]], axis=1)[dry], np.stack([s1, r[:, 2], s2], axis=1)[dry]]
            waterline = np.stack([s1, s2], axis=1)
            seg_normals = _cross(r[:, 1] - r[:, 0], r[:, 2] - r[:, 0])
            # Anticlockwise seen from above: along z × n, n the outward normal of the cut triangle.
            tangent = np.stack([-seg_normals[:, 1], seg_normals[:, 0], np.zeros(len(seg_normals))], axis=1)
            flip = np.einsum("ij,ij->i", waterline[:, 1] - waterline[:, 0], tangent) < 0.0
            waterline[flip] = waterline[flip][:, ::-1]
        corners = np.concatenate(pieces)
        cross = _cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        double_area = np.linalg.norm(cross, axis=1)
        keep = double_area > 0.0
        corners, cross, double_area = corners[keep], cross[keep], double_area[keep]
        return WetSurface(corners=corners, areas=0.5 * double_area, normals=cross / double_area[:, None],
                          waterline=waterline)
