"""Rigid-body kinematics: Euler angles, rotation matrices and the state vector layout.

Conventions are those of docs/conventions.md: world ENU, body x forward / y port / z up, intrinsic z-y'-x''
Euler angles (REP 103), ``R = Rz(ψ) Ry(θ) Rx(φ)`` maps body vectors to world vectors (Fossen 2011, Handbook of
Marine Craft Hydrodynamics and Motion Control, eq. 2.18, with ENU/FLU axes in place of NED/FRD).
"""

from __future__ import annotations

import math
from typing import Protocol

import numba
import numpy as np

__all__ = [
    "STATE_SIZE",
    "X",
    "Y",
    "Z",
    "ROLL",
    "PITCH",
    "YAW",
    "VELOCITY",
    "SURGE_VELOCITY",
    "SWAY_VELOCITY",
    "HEAVE_VELOCITY",
    "ROLL_RATE",
    "PITCH_RATE",
    "YAW_RATE",
    "POSITION",
    "ATTITUDE",
    "LINEAR_VELOCITY",
    "ANGULAR_VELOCITY",
    "DOF_NAMES",
    "rotation_matrix",
    "euler_rates",
    "wrap_angle",
    "wrap_heading",
    "quaternion_from_euler",
    "initial_state",
]

STATE_SIZE = 12
# Named indices of the 12-state [x, y, z, φ, θ, ψ, u, v, w, p, q, r]: plain integers, so that compiled (numba)
# kernels read them as constants.
X, Y, Z = 0, 1, 2
ROLL, PITCH, YAW = 3, 4, 5
VELOCITY = 6
"""The first index of the body velocities ν = [u, v, w, p, q, r] (``state[VELOCITY + j]`` is DOF j's)."""
SURGE_VELOCITY, SWAY_VELOCITY, HEAVE_VELOCITY = 6, 7, 8
ROLL_RATE, PITCH_RATE, YAW_RATE = 9, 10, 11
POSITION = slice(0, 3)
ATTITUDE = slice(3, 6)
LINEAR_VELOCITY = slice(6, 9)
ANGULAR_VELOCITY = slice(9, 12)
DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")


@numba.njit(cache=True)
def rotation_matrix(phi: float, theta: float, psi: float) -> np.ndarray:
    """Body-to-world rotation ``R = Rz(ψ) Ry(θ) Rx(φ)`` (Fossen 2011, eq. 2.18).

    Compiled (numba), like :func:`euler_rates`, so that the compiled force kernels share it; called from Python
    it is also faster than building the array there.
    """
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    out = np.empty((3, 3))
    out[0, 0], out[0, 1], out[0, 2] = cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf
    out[1, 0], out[1, 1], out[1, 2] = sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf
    out[2, 0], out[2, 1], out[2, 2] = -st, ct * sf, ct * cf
    return out


@numba.njit(cache=True)
def euler_rates(phi: float, theta: float, p: float, q: float, r: float) -> tuple[float, float, float]:
    """``Θ̇ = T(Θ) ω`` for z-y'-x'' Euler angles (Fossen 2011, eq. 2.28), written out; singular at θ = ±90°."""
    cf, sf = math.cos(phi), math.sin(phi)
    yaw_part = sf * q + cf * r
    return p + yaw_part * math.tan(theta), cf * q - sf * r, yaw_part / math.cos(theta)


def wrap_angle(angle: float | np.ndarray) -> float | np.ndarray:
    """Wrap an angle to [−π, π)."""
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


def wrap_heading(psi: float) -> float:
    """ψ in [−π, π), returned bit for bit when it is already there (a controller sees the state's own value)."""
    if -math.pi <= psi < math.pi:
        return psi
    return (psi + math.pi) % (2.0 * math.pi) - math.pi


def quaternion_from_euler(roll: float, pitch: float, yaw: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of ``R = Rz(yaw) Ry(pitch) Rx(roll)`` (REP 103, docs/conventions.md)."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    cy, sy = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


class _Floating(Protocol):
    z: float
    roll: float
    pitch: float


def initial_state(equilibrium: _Floating | None = None, *, speed: float = 0.0, heading: float = 0.0,
                  heave: float = 0.0, roll: float = 0.0, pitch: float = 0.0) -> np.ndarray:
    """The 12-state ``[x, y, z, φ, θ, ψ, u, v, w, p, q, r]`` of a ship at its calm-water equilibrium, moved.

    ``z, φ, θ`` are those of ``equilibrium`` (anything with ``z``, ``roll`` and ``pitch``, such as a hydrostatic
    equilibrium; zeros when None) plus ``heave``, ``roll`` and ``pitch``; ``ψ = heading``; the surge velocity is
    ``speed``; everything else is zero.
    """
    state = np.zeros(STATE_SIZE)
    if equilibrium is not None:
        state[Z], state[ROLL], state[PITCH] = equilibrium.z, equilibrium.roll, equilibrium.pitch
    if heave:
        state[Z] += heave
    if roll:
        state[ROLL] += roll
    if pitch:
        state[PITCH] += pitch
    state[YAW] = heading
    state[SURGE_VELOCITY] = speed
    return state
