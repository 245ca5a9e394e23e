"""MMG manoeuvring hull forces (Yasukawa & Yoshimura 2015) in the REP 103 body frame of ship_sim_ros.

The MMG standard method (Yasukawa, H. & Yoshimura, Y. 2015, "Introduction of MMG standard method for ship
maneuvering predictions", J. Mar. Sci. Technol. 20:37-52; "Y&Y" below) writes the hull, propeller and rudder
forces in its own frame, with the origin at midships:

    MMG frame: x forward, y to starboard, z down; yaw positive bow to starboard (clockwise seen from above).

ship_sim_ros uses REP 103 (docs/conventions.md): x forward, y to port, z up, origin at G, yaw positive bow to port.
The two frames differ by a half turn about x, so (this module's :func:`body_to_mmg` / :func:`mmg_to_body`, the only
place where the conversion is written):

    u_mmg = u,  v_mmg = −v,  w_mmg = −w,  p_mmg = p,  q_mmg = −q,  r_mmg = −r
    X = X_mmg,  Y = −Y_mmg,  Z = −Z_mmg,  K = K_mmg,  M = −M_mmg,  N = −N_mmg

(a proper rotation maps forces and moments alike: roll is about the common x axis and keeps its sign, and in both
frames a positive roll moment pushes the starboard side down).

**Rudder angle convention** (:data:`RUDDER_ANGLE_CONVENTION`): the rudder angle δ is positive when the trailing
edge of the rudder is deflected to starboard. A positive δ turns the ship to starboard: under REP 103 the yaw rate
r becomes negative and the heading ψ decreases (the bow swings clockwise seen from above). This is the convention of
the MMG model (Y&Y 2015: the normal force F_N = ½ρA_R U_R² f_α sin α_R with α_R ≈ δ gives Y_R < 0, N_R > 0 in the
MMG frame) and of Koskinen's manoeuvring model (Koskinen 2012, §4.3.1: "a positive rudder angle will turn the
vessel to the starboard side"), so δ passes between the two frames unchanged.

**Forces at G.** The MMG forces are given at midships. With ``x_G`` the position of G forward of midships, the
lateral velocity at midships is ``v_m = v − x_G r`` (either frame) and the yaw moment about G is
``N_G = N_m − x_G Y`` (either frame, since Y and N change sign together).

**Roll coupling** (Koskinen 2012, §4.2, Fig. 8): ``K = −z_H Y_H − z_R Y_R`` with z_H, z_R the heights of the
centres of the lateral hull and rudder forces measured from G. The formula is the x-component of ``r × F`` for
forces with no vertical component, ``K = y Z − z Y = −z Y``, so it holds unchanged in both frames provided z and Y
are taken in the same frame: in the MMG frame z is positive downwards and Y to starboard, in ours z is positive
upwards and Y to port; both signs flip and the product does not. A lateral force below G towards port gives
K > 0 (starboard side down): the inward heel at the start of a starboard turn.

**Compiled kernels.** The scalar formulas (:func:`mmg_kinematics_kernel`, :func:`hull_forces_kernel`,
:func:`hull_load_kernel`, :func:`planar_mmg_to_body`, :func:`midship_to_g`, :func:`lateral_force_heel`) are
compiled with numba (``njit(cache=True)``, no fastmath, so they give the IEEE results of the Python expressions
they replace). Per-call Python overhead dominated the profile of the 3-DOF manoeuvring integrator (about 33 µs per
derivative evaluation of hull + propeller + rudder, almost all of it interpreter and small-numpy overhead), so the
formulas are written once here as kernels on plain floats and tuples of floats, and called both by the force
model classes (:class:`HullManoeuvringForce`) and by the compiled 3-DOF RK4 loop of
:func:`ship_sim_ros.analysis.manoeuvres.simulate_mmg_3dof`. Numba's on-disk cache is keyed on each function's own
source file only: after editing a kernel here, delete the ``__pycache__`` ``*.nbi``/``*.nbc`` files of the modules
that call it (propeller.py, rudder.py, analysis/manoeuvres.py) or their compiled callers may keep the old code.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np

from ..common.constants import RHO_SEAWATER
from ..common.kinematics import SURGE_VELOCITY, SWAY_VELOCITY, YAW_RATE
from ..vessel.manoeuvring_data import MMGHullCoefficients

__all__ = [
    "planar_load",
    "planar_velocities",
    "MMG_SIGNS",
    "RUDDER_ANGLE_CONVENTION",
    "body_to_mmg",
    "mmg_to_body",
    "planar_mmg_to_body",
    "MMGKinematics",
    "mmg_kinematics",
    "mmg_kinematics_kernel",
    "hull_forces_mmg",
    "hull_forces_kernel",
    "hull_load_kernel",
    "hull_force_kernel",
    "midship_to_g",
    "lateral_force_heel",
    "heel_moment",
    "clarke_added_mass",
    "soding_surge_added_mass",
    "kijima_hull_coefficients",
    "HullManoeuvringForce",
]

MMG_SIGNS = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])
"""Component signs between REP 103 body axes and MMG axes, for [surge, sway, heave, roll, pitch, yaw] quantities."""

_PLANAR_SIGNS = MMG_SIGNS[[0, 1, 5]]

RUDDER_ANGLE_CONVENTION = (
    "The rudder angle is positive when the rudder's trailing edge is deflected to starboard; a positive rudder "
    "angle turns the ship to starboard, i.e. under REP 103 it makes the yaw rate r negative and the heading psi "
    "decrease (bow clockwise seen from above). This is the MMG convention (Yasukawa & Yoshimura 2015) and "
    "Koskinen's (2012, §4.3.1), so the angle is the same in both frames."
)


def _flip(values: Sequence[float] | np.ndarray) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    n = array.shape[-1] if array.ndim else 0
    if n == 3:
        return array * _PLANAR_SIGNS
    if n == 6:
        return array * MMG_SIGNS
    raise ValueError(f"expected 3 planar [surge, sway, yaw] or 6 components, found shape {array.shape}")


def body_to_mmg(values: Sequence[float] | np.ndarray) -> np.ndarray:
    """REP 103 body-frame components to MMG-frame components (x fwd, y starboard, z down).

    ``values`` is either planar ``[u, v, r]`` / ``[X, Y, N]`` or a 6-vector ``[u, v, w, p, q, r]`` /
    ``[X, Y, Z, K, M, N]`` (the last axis, so arrays of rows work too). Components are multiplied by
    :data:`MMG_SIGNS` ``= [1, −1, −1, 1, −1, −1]``: ``v_mmg = −v``, ``r_mmg = −r``, ``Y_mmg = −Y``, ``N_mmg = −N``.
    The map is a half turn about x, hence its own inverse; :func:`mmg_to_body` is the same map, named for the
    other direction.
    """
    return _flip(values)


@numba.njit(cache=True)
def planar_mmg_to_body(x: float, y: float, n: float) -> tuple[float, float, float]:
    """:func:`mmg_to_body` of one planar load ``(X, Y, N)`` as plain floats (compiled: the force kernels use it)."""
    return x, -y, -n


def mmg_to_body(values: Sequence[float] | np.ndarray) -> np.ndarray:
    """MMG-frame components to REP 103 body-frame components: ``Y = −Y_mmg``, ``N = −N_mmg`` (:func:`body_to_mmg`)."""
    return _flip(values)


@dataclass(frozen=True)
class MMGKinematics:
    """Planar kinematics in the MMG frame at midships (Y&Y 2015, coordinate systems).

    Attributes:
        u: surge velocity [m/s].
        v_m: lateral velocity at midships, to starboard [m/s].
        r: yaw rate, positive to starboard [rad/s].
        U: total speed ``sqrt(u² + v_m²)`` [m/s].
        beta: drift angle ``atan2(−v_m, u)`` [rad].
        v_dash: ``v_m/U``.
        r_dash: ``r L/U``.
    """

    u: float
    v_m: float
    r: float
    U: float
    beta: float
    v_dash: float
    r_dash: float


KINEMATICS_MIN_SPEED = 1e-6
"""Default speed [m/s] below which :func:`mmg_kinematics` sets β, v' and r' to zero."""


@numba.njit(cache=True)
def mmg_kinematics_kernel(u: float, v: float, r: float, x_g: float, length: float,
                          min_speed: float) -> tuple[float, float, float, float, float, float, float]:
    """Compiled :func:`mmg_kinematics`: the fields of :class:`MMGKinematics` as a tuple
    ``(u, v_m, r, U, beta, v_dash, r_dash)`` (MMG frame, midships) from REP 103 body velocities at G."""
    u_m, v_g, r_m = u, -v, -r
    v_m = v_g - x_g * r_m
    speed = math.hypot(u_m, v_m)
    if speed < min_speed:
        return u_m, v_m, r_m, speed, 0.0, 0.0, 0.0
    return u_m, v_m, r_m, speed, math.atan2(-v_m, u_m), v_m / speed, r_m * length / speed


def mmg_kinematics(u: float, v: float, r: float, x_g: float, length: float,
                   min_speed: float = KINEMATICS_MIN_SPEED) -> MMGKinematics:
    """MMG-frame midship kinematics from REP 103 body velocities at G (:func:`mmg_kinematics_kernel`).

    Args:
        u, v, r: surge, sway (to port) and yaw rate (to port) at G, REP 103 body frame.
        x_g: position of G forward of midships [m].
        length: L_pp [m].
        min_speed: below this speed the non-dimensional quantities are set to zero.
    """
    return MMGKinematics(*mmg_kinematics_kernel(float(u), float(v), float(r), float(x_g), float(length),
                                                float(min_speed)))


@numba.njit(cache=True)
def hull_forces_kernel(c: tuple, v: float, r: float, speed: float, length: float, draught: float, rho: float,
                       include_resistance: bool) -> tuple[float, float, float]:
    """Compiled :func:`hull_forces_mmg`: ``(X_H, Y_H, N_H)`` in the MMG frame at midships.

    ``c`` is :attr:`MMGHullCoefficients.kernel_data`; ``v``, ``r`` are v' and r', ``speed`` is U.
    """
    r0, x_vv, x_vr, x_rr, x_vvvv = c[0], c[1], c[2], c[3], c[4]
    y_v, y_r, y_vvv, y_vvr, y_vrr, y_rrr, y_vav, y_rar = c[5], c[6], c[7], c[8], c[9], c[10], c[11], c[12]
    n_v, n_r, n_vvv, n_vvr, n_vrr, n_rrr, n_vav, n_rar = c[13], c[14], c[15], c[16], c[17], c[18], c[19], c[20]
    v2, r2 = v * v, r * r
    x_dash = (x_vv * v2 + x_vr * v * r + x_rr * r2 + x_vvvv * v2 * v2
              - (r0 if include_resistance else 0.0))
    y_dash = (y_v * v + y_r * r + y_vvv * v2 * v + y_vvr * v2 * r + y_vrr * v * r2 + y_rrr * r2 * r
              + y_vav * v * abs(v) + y_rar * r * abs(r))
    n_dash = (n_v * v + n_r * r + n_vvv * v2 * v + n_vvr * v2 * r + n_vrr * v * r2 + n_rrr * r2 * r
              + n_vav * v * abs(v) + n_rar * r * abs(r))
    q = 0.5 * rho * length * draught * speed**2
    return q * x_dash, q * y_dash, q * length * n_dash


def hull_forces_mmg(coefficients: MMGHullCoefficients, kinematics: MMGKinematics, length: float, draught: float,
                    rho: float, include_resistance: bool = True) -> tuple[float, float, float]:
    """Hull forces ``(X_H, Y_H, N_H)`` in the MMG frame at midships (Y&Y 2015, hull force model).

    ``X_H = ½ρLdU² X'_H``, ``Y_H = ½ρLdU² Y'_H``, ``N_H = ½ρL²dU² N'_H`` with the polynomials of
    :class:`MMGHullCoefficients`. ``include_resistance=False`` drops ``−R'_0`` (surge held by other means).
    Evaluated by :func:`hull_forces_kernel`.
    """
    return hull_forces_kernel(coefficients.kernel_data, float(kinematics.v_dash), float(kinematics.r_dash),
                              float(kinematics.U), float(length), float(draught), float(rho),
                              bool(include_resistance))


def planar_velocities(state: np.ndarray) -> tuple[float, float, float]:
    """The surge and sway velocities and the yaw rate ``(u, v, r)`` of a 12-state, the manoeuvring models' input."""
    return float(state[SURGE_VELOCITY]), float(state[SWAY_VELOCITY]), float(state[YAW_RATE])


def planar_load(surge: float, sway: float, roll: float, yaw: float) -> np.ndarray:
    """The body-frame 6-vector ``[X, Y, 0, K, 0, N]`` of a manoeuvring force (no heave force, no pitch moment)."""
    out = np.zeros(6)
    out[0] = surge
    out[1] = sway
    out[3] = roll
    out[5] = yaw
    return out


@numba.njit(cache=True)
def midship_to_g(yaw_moment_midship: float, lateral_force: float, x_g: float) -> float:
    """Yaw moment about G of a load given at midships: ``N_G = N_m − x_G Y`` (same form in both frames)."""
    return yaw_moment_midship - x_g * lateral_force


@numba.njit(cache=True)
def lateral_force_heel(height: float, lateral_force: float) -> float:
    """Roll moment ``K = −z Y`` of one lateral force ``Y`` acting at height ``z`` above G (Koskinen 2012, §4.2)."""
    return -(height * lateral_force)


def heel_moment(heights: Sequence[float], lateral_forces: Sequence[float]) -> float:
    """Roll moment ``K = −Σ z_i Y_i`` of lateral forces acting at heights ``z_i`` above G (Koskinen 2012, §4.2).

    ``z_i`` and ``Y_i`` must be in the same frame; the product, hence K, is the same in REP 103 and MMG axes.
    The sum of :func:`lateral_force_heel` over the forces.
    """
    total = 0.0
    for z, y in zip(heights, lateral_forces, strict=True):
        total += lateral_force_heel(float(z), float(y))
    return total


def clarke_added_mass(length: float, breadth: float, draught: float, block_coefficient: float) -> tuple[float, float]:
    """Sway added mass and yaw added inertia ``(m'_y, J'_z)`` in MMG non-dimensional form, after Clarke et al. (1983).

    Clarke, Gedling & Hine (1983), "The application of manoeuvring criteria in hull design using linear theory",
    Trans. RINA 125:45-68, regress (non-dimensional with ½ρL³ and ½ρL⁵):

        −Y'_v̇ = π (T/L)² [1 + 0.16 C_b B/T − 5.1 (B/L)²]
        −N'_ṙ = π (T/L)² [1/12 + 0.017 C_b B/T − 0.33 B/L]

    Converted here to the MMG scales ½ρL²d and ½ρL⁴d (a factor L/d). KVLCC2 check: 0.246 and 0.0127 against the
    captive-test 0.223 and 0.011 of Y&Y 2015.
    """
    t_l = draught / length
    base = math.pi * t_l**2 * length / draught
    m_y = base * (1.0 + 0.16 * block_coefficient * breadth / draught - 5.1 * (breadth / length) ** 2)
    j_z = base * (1.0 / 12.0 + 0.017 * block_coefficient * breadth / draught - 0.33 * breadth / length)
    return m_y, j_z


def soding_surge_added_mass(length: float, draught: float, volume: float) -> float:
    """Surge added mass ``m'_x`` (MMG non-dimensional, ½ρL²d) from Söding (1982): ``m_x = 2.7 ρ ∇^(5/3) / L²``.

    Söding, H. (1982), "Prediction of ship steering capabilities", Schiffstechnik 29; quoted in Fossen (2011),
    Handbook of Marine Craft Hydrodynamics and Motion Control, §6.4. KVLCC2 (L7): 0.035 against the captive 0.022.
    """
    return 2.7 * volume ** (5.0 / 3.0) / length**2 / (0.5 * length**2 * draught)


def kijima_hull_coefficients(length: float, breadth: float, draught: float, block_coefficient: float,
                             volume: float, resistance: float = 0.0) -> MMGHullCoefficients:
    """Empirical lateral-force and yaw-moment derivatives from principal particulars, after Kijima et al. (1990).

    Kijima, K., Nakiri, Y., Tsutsui, Y. & Matsunaga, M. (1990), "Prediction method of ship manoeuvrability in deep
    and shallow waters", MARSIM & ICSM 90, Tokyo (see also Kijima, Katsuno, Nakiri & Furukawa 1990, J. Soc. Nav.
    Archit. Japan 168:141-148, for the loading-condition effects). Deep water and even keel only: the shallow-water
    and trim corrections of those papers are not implemented. With ``k = 2d/L`` and the drift angle β = −v' the
    regression is

        Y'_β = πk/2 + 1.4 C_b B/L                Y'_r − (m' + m'_x) = −1.5 C_b B/L
        N'_β = k                                   N'_r = −0.54 k + k²
        Y'_ββ = 2.5 d(1 − C_b)/B + 0.5            Y'_rr = 0.343 d C_b/B − 0.07
        Y'_ββr = 5.95 d(1 − C_b)/B                Y'_βrr = 1.5 d C_b/B − 0.65
        N'_ββ = 0.96 d(1 − C_b)/B − 0.066         N'_rr = 0.5 C_b B/L − 0.09
        N'_ββr = −[57.5 (C_b B/L)² − 18.4 C_b B/L + 1.6]
        N'_βrr = 0.5 d C_b/B − 0.05

    for ``Y' = Y'_β β + Y'_r r' + Y'_ββ β|β| + Y'_rr r'|r'| + (Y'_ββr β − Y'_βrr r') β r'`` (N' alike). They are
    mapped to :class:`MMGHullCoefficients` with β = −v': ``Y'_v = −Y'_β``, ``Y'_v|v| = −Y'_ββ``,
    ``Y'_r|r| = Y'_rr``, ``Y'_vvr = Y'_ββr``, ``Y'_vrr = Y'_βrr`` (N' alike). m' = ∇/(½L²d); m'_x is Söding's
    (:func:`soding_surge_added_mass`) and m'_y, J'_z are Clarke's (:func:`clarke_added_mass`).

    The sign of the β r'² term (the minus above) is the reading under which the regression agrees in sign with
    captive data (KVLCC2, Y&Y 2015: Y'_vrr −0.391, N'_vrr 0.055; regression −0.210, 0.097) and with cross-flow
    drag, which makes Y'_vrr negative; with a plus sign the KVLCC2 35° turn diverges. Verify it against the
    primary paper before relying on it for large yaw rates.

    The regression gives no surge cross terms: X'_vv, X'_vr, X'_rr, X'_vvvv are zero and ``resistance`` is R'_0
    (take it from a resistance estimate). KVLCC2 check of the linear terms against Y&Y 2015's captive data:
    Y'_v −0.412 (−0.315), Y'_r 0.105 (0.083), N'_v −0.131 (−0.137), N'_r −0.054 (−0.049).
    """
    k = 2.0 * draught / length
    cb_bl = block_coefficient * breadth / length
    d_b = draught / breadth
    m_dash = volume / (0.5 * length**2 * draught)
    m_x = soding_surge_added_mass(length, draught, volume)
    m_y, j_z = clarke_added_mass(length, breadth, draught, block_coefficient)
    y_beta = 0.5 * math.pi * k + 1.4 * cb_bl
    y_r = (m_dash + m_x) - 1.5 * cb_bl
    n_beta = k
    n_r = -0.54 * k + k * k
    y_bb = 2.5 * d_b * (1.0 - block_coefficient) + 0.5
    y_rr = 0.343 * d_b * block_coefficient - 0.07
    y_bbr = 5.95 * d_b * (1.0 - block_coefficient)
    y_brr = 1.5 * d_b * block_coefficient - 0.65
    n_bb = 0.96 * d_b * (1.0 - block_coefficient) - 0.066
    n_rr = 0.5 * cb_bl - 0.09
    n_bbr = -(57.5 * cb_bl**2 - 18.4 * cb_bl + 1.6)
    n_brr = 0.5 * d_b * block_coefficient - 0.05
    return MMGHullCoefficients(
        R0=resistance,
        Y_v=-y_beta, Y_r=y_r, Y_vav=-y_bb, Y_rar=y_rr, Y_vvr=y_bbr, Y_vrr=y_brr,
        N_v=-n_beta, N_r=n_r, N_vav=-n_bb, N_rar=n_rr, N_vvr=n_bbr, N_vrr=n_brr,
        m_x=m_x, m_y=m_y, J_z=j_z,
    )


@numba.njit(cache=True)
def hull_load_kernel(kin: tuple, coefficients: tuple, length: float, draught: float, x_g: float, rho: float,
                     lateral_force_height: float, include_resistance: bool, include_added_mass_coriolis: bool,
                     m_x: float, m_y: float, min_speed: float) -> tuple[float, float, float, float]:
    """Body-frame hull load ``(X, Y, K, N)`` about G from MMG kinematics ``kin`` (:func:`mmg_kinematics_kernel`).

    The compiled body of :meth:`HullManoeuvringForce.force` (see there); the arguments after ``kin`` are
    :meth:`HullManoeuvringForce.kernel_arguments`, ``m_x`` and ``m_y`` dimensional [kg].
    """
    u, v_m, r, speed, _, v_dash, r_dash = kin
    if speed < min_speed:
        return 0.0, 0.0, 0.0, 0.0
    x_h, y_h, n_h = hull_forces_kernel(coefficients, v_dash, r_dash, speed, length, draught, rho, include_resistance)
    if include_added_mass_coriolis:
        x_h += m_y * v_m * r
        y_h -= m_x * u * r
    x, y, n_mid = planar_mmg_to_body(x_h, y_h, n_h)
    return x, y, lateral_force_heel(lateral_force_height, y), midship_to_g(n_mid, y, x_g)


@numba.njit(cache=True)
def hull_force_kernel(u: float, v: float, r: float, coefficients: tuple, length: float, draught: float,
                      x_g: float, rho: float, lateral_force_height: float, include_resistance: bool,
                      include_added_mass_coriolis: bool, m_x: float, m_y: float,
                      min_speed: float) -> tuple[float, float, float, float]:
    """:func:`hull_load_kernel` from REP 103 body velocities ``u, v, r`` at G."""
    kin = mmg_kinematics_kernel(u, v, r, x_g, length, KINEMATICS_MIN_SPEED)
    return hull_load_kernel(kin, coefficients, length, draught, x_g, rho, lateral_force_height, include_resistance,
                            include_added_mass_coriolis, m_x, m_y, min_speed)


class HullManoeuvringForce:
    """MMG hull forces as a ship_sim_ros force model: body frame (REP 103), about G.

    ``force(state, t)`` reads u, v, r of the 12-state (:func:`planar_velocities`), converts them
    to MMG midship kinematics (:func:`mmg_kinematics`), evaluates :func:`hull_forces_mmg`, adds (optionally) the
    added-mass Coriolis terms of Y&Y's equations of motion, ``X_A = m_y v_m r``, ``Y_A = −m_x u r``, converts back
    (:func:`mmg_to_body`) and moves the yaw moment to G (:func:`midship_to_g`). The roll moment is
    ``K = −z_H Y_H`` (:func:`heel_moment`) with ``z_H`` the height of the centre of the lateral hull force above G.
    All of it is the compiled :func:`hull_force_kernel` (numba; see the module docstring), which the compiled
    3-DOF integrator calls too, with :meth:`kernel_arguments`.

    The added-mass *inertia* (m_x u̇, m_y v̇_m, J_z ṙ) is not a force here: add :meth:`added_mass_matrix` to the mass
    matrix of the equation of motion.

    Args:
        coefficients: non-dimensional hull coefficients.
        length: L_pp [m].
        draught: mean draught d [m].
        x_g: G forward of midships [m].
        rho: water density [kg/m³].
        lateral_force_height: z of the centre of the lateral hull force above G [m], body frame (negative below G).
            Default ``draught/2 − kg`` (half draught, Koskinen 2012 Fig. 8) when ``kg`` is given, else 0.
        kg: height of G above the keel [m], used only for the default ``lateral_force_height``.
        include_resistance: include ``−R'_0`` in X_H (the surge option); False when surge is held constant.
        include_added_mass_coriolis: include ``m_y v_m r`` and ``−m_x u r``.
        min_speed: below this total speed the hull force is zero [m/s].
    """

    name = "hull"

    def __init__(self, coefficients: MMGHullCoefficients, length: float, draught: float, x_g: float = 0.0,
                 rho: float = RHO_SEAWATER, lateral_force_height: float | None = None, kg: float | None = None,
                 include_resistance: bool = True, include_added_mass_coriolis: bool = True,
                 min_speed: float = 1e-3) -> None:
        if length <= 0 or draught <= 0:
            raise ValueError(f"length and draught must be positive, found {length}, {draught}")
        self.coefficients = coefficients
        self.length = float(length)
        self.draught = float(draught)
        self.x_g = float(x_g)
        self.rho = float(rho)
        if lateral_force_height is None:
            lateral_force_height = 0.5 * draught - kg if kg is not None else 0.0
        self.lateral_force_height = float(lateral_force_height)
        self.include_resistance = include_resistance
        self.include_added_mass_coriolis = include_added_mass_coriolis
        self.min_speed = float(min_speed)
        scale = 0.5 * self.rho * self.length**2 * self.draught
        self.m_x = coefficients.m_x * scale
        self.m_y = coefficients.m_y * scale
        self.J_z = coefficients.J_z * scale * self.length**2

    def added_mass_matrix(self) -> np.ndarray:
        """6×6 added-mass matrix about G in the body frame (surge, sway, yaw entries; the rest zero).

        The MMG added masses act at midships (``Y_A = −m_y v̇_m``, ``N_m,A = −J_z ṙ``, with ``v̇_m = v̇ − x_G ṙ``),
        hence about G: ``M_A[1,1] = m_y``, ``M_A[1,5] = M_A[5,1] = −x_G m_y``, ``M_A[5,5] = J_z + x_G² m_y``,
        ``M_A[0,0] = m_x``. The sway-yaw signs are the same in both frames.
        """
        added = np.zeros((6, 6))
        added[0, 0] = self.m_x
        added[1, 1] = self.m_y
        added[1, 5] = added[5, 1] = -self.x_g * self.m_y
        added[5, 5] = self.J_z + self.x_g**2 * self.m_y
        return added

    def kinematics(self, state: np.ndarray) -> MMGKinematics:
        """MMG midship kinematics of a 12-state."""
        return mmg_kinematics(*planar_velocities(state), self.x_g, self.length)

    def kernel_arguments(self) -> tuple:
        """The arguments of :func:`hull_load_kernel` after ``kin`` (what the compiled integrators pass)."""
        return (self.coefficients.kernel_data, self.length, self.draught, self.x_g, self.rho,
                self.lateral_force_height, bool(self.include_resistance), bool(self.include_added_mass_coriolis),
                self.m_x, self.m_y, self.min_speed)

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        x, y, k, n = hull_force_kernel(*planar_velocities(state), *self.kernel_arguments())
        return planar_load(x, y, k, n)
