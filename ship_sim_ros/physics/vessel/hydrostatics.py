"""Hydrostatics by the same pressure integration that the simulation uses.

Every quantity comes from the clipped wetted surface of :class:`WettedSurfaceIntegrator` in calm water:
- buoyancy, equilibrium (sinkage, heel and trim) and the GZ curve from the integrated pressure ``p = −ρ g z``;
- volume and centre of buoyancy from Gauss's theorem over the same wetted triangles, closed by the waterplane
  (``V = ∮ z n_z dS``, ``V x_B = ∮ x z n_z dS``, ``V z_B = ∮ ½ z² n_z dS``; the waterplane lid at z = 0 adds
  nothing), integrated exactly by the three-midpoint rule;
- the waterplane from the waterline segments of the cut triangles, by Green's theorem;
- ``BM = I/∇`` (Bouguer), ``GM = KB + BM − KG`` (e.g. Biran & López-Pulido, Ship Hydrostatics and Stability,
  2014, ch. 2).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np
from scipy.optimize import brentq, least_squares

from ..common.kinematics import rotation_matrix
from ..geometry.hull import Hull, ParametricHullParameters, parametric_hull
from ..geometry.wetted_surface import WetSurface, WettedSurfaceIntegrator
from .ship import Ship

__all__ = [
    "Hydrostatics",
    "HydrostaticModel",
    "Equilibrium",
    "hydrostatics",
    "upright_hydrostatics",
    "gz_curve",
    "fit_parametric_hull",
]


@dataclass(frozen=True)
class Hydrostatics:
    """Hydrostatic particulars. Lengths in m from the keel (K) and the aft perpendicular (L...)."""

    displacement_t: float
    volume_m3: float
    KB_m: float
    BMt_m: float
    GMt_m: float
    BMl_m: float
    GMl_m: float
    LCB_m: float
    LCF_m: float
    waterplane_area_m2: float
    draught_m: float
    trim_deg: float
    heel_deg: float

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


@dataclass(frozen=True)
class Equilibrium:
    """Calm-water floating position: height of G above the calm surface, heel and trim angles [m, rad]."""

    z: float
    roll: float
    pitch: float


@dataclass(frozen=True)
class _WetProperties:
    volume: float
    centre_of_buoyancy: np.ndarray
    waterplane_area: float
    waterplane_centroid: np.ndarray
    waterplane_inertia: np.ndarray


def _wet_properties(wet: WetSurface) -> _WetProperties:
    """Volume, centroid and waterplane of a wet surface given in a frame whose z = 0 is the calm surface."""
    c = wet.corners
    weights = wet.areas * wet.normals[:, 2] / 3.0
    volume = float(np.sum(weights * c[:, :, 2].sum(axis=1)))
    mid = 0.5 * (c + np.roll(c, -1, axis=1))
    x, y, z = mid[..., 0], mid[..., 1], mid[..., 2]
    centre = np.array(
        [np.sum(weights * (x * z).sum(axis=1)), np.sum(weights * (y * z).sum(axis=1)),
         np.sum(weights * (0.5 * z * z).sum(axis=1))]
    ) / volume
    a, b = wet.waterline[:, 0, :2], wet.waterline[:, 1, :2]
    cross = a[:, 0] * b[:, 1] - b[:, 0] * a[:, 1]
    area = 0.5 * float(cross.sum())
    centroid = np.array([np.sum(cross * (a[:, 0] + b[:, 0])), np.sum(cross * (a[:, 1] + b[:, 1]))]) / (6 * area)
    inertia = np.array(
        [np.sum(cross * (a[:, 1] ** 2 + a[:, 1] * b[:, 1] + b[:, 1] ** 2)),
         np.sum(cross * (a[:, 0] ** 2 + a[:, 0] * b[:, 0] + b[:, 0] ** 2))]
    ) / 12.0
    # About the waterplane centroid: I_xx = ∫y² dA − A ȳ², I_yy = ∫x² dA − A x̄².
    inertia = inertia - area * centroid[::-1] ** 2
    return _WetProperties(volume, centre, area, centroid, inertia)


class HydrostaticModel:
    """Quasi-static pressure integration for one ship: equilibrium and righting levers in calm water, or on a
    frozen incident wave (``waves`` at time ``t``, ship at the world origin with heading 0) for the
    stability-on-a-wave checks of parametric roll and pure loss of stability.

    ``integrator`` is the pressure integrator of the ship's body mesh (:meth:`Ship.body_mesh`), when the caller
    has built it already (the model assembly shares one with the Froude-Krylov force); by default it is built here.
    """

    def __init__(self, ship: Ship, waves=None, t: float = 0.0, *,
                 integrator: WettedSurfaceIntegrator | None = None) -> None:
        self.ship = ship
        self.integrator = WettedSurfaceIntegrator(ship.body_mesh()) if integrator is None else integrator
        self.weight = ship.mass.mass * ship.gravity
        self._rho_g = ship.rho * ship.gravity
        self.waves = waves
        self.t = float(t)

    def pressure_loads_world(self, z: float, roll: float, pitch: float) -> tuple[np.ndarray, np.ndarray]:
        """World-frame pressure force and moment about G for G at height ``z`` with the given attitude."""
        rotation = rotation_matrix(roll, pitch, 0.0)
        world = self.integrator.world_vertices(rotation, np.array([0.0, 0.0, z]))
        if self.waves is None:
            submergence = -world[:, 2]
            pressure = self._rho_g * submergence
        else:
            elevation, pressure = self.waves.elevation_and_pressure(world[:, 0], world[:, 1], world[:, 2], self.t,
                                                                    self.ship.rho)
            submergence = elevation - world[:, 2]
        body = self.integrator.loads(submergence, pressure)
        return rotation @ body[:3], rotation @ body[3:]

    def metacentric_height(self, eq: Equilibrium, step: float = 1e-4) -> float:
        """GM from the pressure-integrated restoring moment, ``GM = −(dM_x/dφ)/(m g)`` at ``eq``.

        On a wave this is the instantaneous GM whose variation drives parametric roll.
        """
        plus = self.pressure_loads_world(eq.z, eq.roll + step, eq.pitch)[1][0]
        minus = self.pressure_loads_world(eq.z, eq.roll - step, eq.pitch)[1][0]
        return -(plus - minus) / (2.0 * step) / self.weight

    def _residual(self, z: float, roll: float, pitch: float) -> np.ndarray:
        force, moment = self.pressure_loads_world(z, roll, pitch)
        scale = self.weight * self.ship.length
        return np.array([(force[2] - self.weight) / self.weight, moment[0] / scale, moment[1] / scale])

    def _upright_sinkage(self) -> float:
        kg = self.ship.mass.kg
        depth = self.ship.hull.depth

        def excess_buoyancy(draught: float) -> float:
            return self.pressure_loads_world(kg - draught, 0.0, 0.0)[0][2] - self.weight

        if excess_buoyancy(depth) < 0.0:
            raise ValueError(f"ship '{self.ship.name}' sinks: its weight exceeds the buoyancy of the hull up to"
                             f" the deck ({depth:.3f} m)")
        return kg - brentq(excess_buoyancy, 1e-9 * depth, depth, xtol=1e-12)

    def equilibrium(self, roll: float | None = None, pitch_guess: float = 0.0) -> Equilibrium:
        """Solve for the floating position; ``roll`` fixed if given (free trim and sinkage), else free.

        Newton's method on the scaled residual (vertical force, heel and trim moments), finite-difference
        Jacobian. Converges to 1e-13 of the weight, so that a simulation started there stays put.
        """
        free_roll = roll is None
        x = np.array([self._upright_sinkage(), 0.0 if free_roll else roll, pitch_guess])
        active = [0, 1, 2] if free_roll else [0, 2]
        steps = np.array([1e-6 * self.ship.draught, 1e-7, 1e-7])
        for _ in range(50):
            res = self._residual(*x)[active]
            if np.max(np.abs(res)) < 1e-13:
                break
            jac = np.empty((len(active), len(active)))
            for col, i in enumerate(active):
                dx = np.zeros(3)
                dx[i] = steps[i]
                jac[:, col] = (self._residual(*(x + dx))[active] - self._residual(*(x - dx))[active]) / (2 * steps[i])
            delta = np.linalg.solve(jac, -res)
            limit = np.array([0.2 * self.ship.draught, 0.2, 0.2])[active]
            delta = np.clip(delta, -limit, limit)
            x[active] += delta
        else:
            raise RuntimeError(f"ship '{self.ship.name}': hydrostatic equilibrium did not converge (residual {res})")
        return Equilibrium(z=float(x[0]), roll=float(x[1]), pitch=float(x[2]))

    def wet_surface(self, eq: Equilibrium) -> WetSurface:
        rotation = rotation_matrix(eq.roll, eq.pitch, 0.0)
        world = self.integrator.world_vertices(rotation, np.array([0.0, 0.0, eq.z]))
        return self.integrator.wet_surface(world, -world[:, 2])

    def hydrostatics(self, eq: Equilibrium | None = None) -> Hydrostatics:
        """Hydrostatic particulars at ``eq`` (default: the free-floating equilibrium)."""
        eq = self.equilibrium() if eq is None else eq
        props = _wet_properties(self.wet_surface(eq))
        rotation = rotation_matrix(eq.roll, eq.pitch, 0.0)
        position = np.array([0.0, 0.0, eq.z])
        buoyancy_body = rotation.T @ (props.centre_of_buoyancy - position)
        g_hull = self.ship.centre_of_gravity
        kb = buoyancy_body[2] + g_hull[2]
        bmt = props.waterplane_inertia[0] / props.volume
        bml = props.waterplane_inertia[1] / props.volume
        keel_mid = rotation @ (np.array([0.5 * self.ship.length, 0.0, 0.0]) - g_hull) + position
        return Hydrostatics(
            displacement_t=props.volume * self.ship.rho / 1000.0,
            volume_m3=props.volume,
            KB_m=kb,
            BMt_m=bmt,
            GMt_m=kb + bmt - g_hull[2],
            BMl_m=bml,
            GMl_m=kb + bml - g_hull[2],
            LCB_m=buoyancy_body[0] + g_hull[0],
            LCF_m=props.waterplane_centroid[0] + g_hull[0],
            waterplane_area_m2=props.waterplane_area,
            draught_m=-keel_mid[2],
            trim_deg=math.degrees(eq.pitch),
            heel_deg=math.degrees(eq.roll),
        )

    def righting_lever(self, heel: float, pitch_guess: float = 0.0) -> tuple[float, Equilibrium]:
        """GZ at ``heel`` with free sinkage and trim: ``GZ = −M_x / (m g)`` (positive when righting)."""
        eq = self.equilibrium(roll=heel, pitch_guess=pitch_guess)
        _, moment = self.pressure_loads_world(eq.z, eq.roll, eq.pitch)
        return -moment[0] / self.weight, eq


def hydrostatics(ship: Ship) -> Hydrostatics:
    """Hydrostatic particulars of ``ship`` floating freely in calm water."""
    return HydrostaticModel(ship).hydrostatics()


def gz_curve(ship: Ship, heels: np.ndarray) -> np.ndarray:
    """Righting lever GZ [m] at each heel angle [rad], with free sinkage and trim."""
    model = HydrostaticModel(ship)
    out = np.empty(len(heels))
    pitch = 0.0
    for i, heel in enumerate(heels):
        out[i], eq = model.righting_lever(float(heel), pitch_guess=pitch)
        pitch = eq.pitch
    return out


def upright_hydrostatics(hull: Hull, draught: float, rho: float, kg: float = 0.0) -> Hydrostatics:
    """Hydrostatics of ``hull`` upright at even keel and ``draught`` (no mass needed; GM uses ``kg``)."""
    mesh = hull.mesh()
    integrator = WettedSurfaceIntegrator(mesh)
    world = mesh.vertices + np.array([0.0, 0.0, -draught])
    props = _wet_properties(integrator.wet_surface(world, -world[:, 2]))
    kb = props.centre_of_buoyancy[2] + draught
    bmt = props.waterplane_inertia[0] / props.volume
    bml = props.waterplane_inertia[1] / props.volume
    return Hydrostatics(
        displacement_t=props.volume * rho / 1000.0, volume_m3=props.volume, KB_m=kb, BMt_m=bmt,
        GMt_m=kb + bmt - kg, BMl_m=bml, GMl_m=kb + bml - kg, LCB_m=props.centre_of_buoyancy[0],
        LCF_m=props.waterplane_centroid[0], waterplane_area_m2=props.waterplane_area, draught_m=draught,
        trim_deg=0.0, heel_deg=0.0,
    )


def fit_parametric_hull(length: float, draught: float, depth: float, displacement_t: float, lcb: float,
                        gm: float, kg: float, rho: float, initial: ParametricHullParameters | None = None,
                        n_sections: int = 41) -> tuple[ParametricHullParameters, Hydrostatics]:
    """Fit a :func:`parametric_hull` to a displacement, LCB (from AP) and GM at the given draught and KG.

    Three parameters are adjusted by least squares (trust-region reflective, within bounds): the breadth
    (which sets BM, hence GM), the midship section exponent (section fullness, hence the displacement) and
    the position of the parallel midbody (LCB). The rest of the form stays at ``initial``, whose default is a
    ro-ro-like form: a wide transom (80 % of B, immersed 10 % of T) and a short midbody (20 % of L).
    Returns the parameters and the hydrostatics they give.
    """
    base = initial or ParametricHullParameters(
        length=length, breadth=0.18 * length, draught=draught, depth=depth, run_end=0.35, entrance_start=0.55,
        entrance_exponent=1.5, run_exponent=2.0, transom_fraction=0.8, transom_immersion=0.1,
        midship_exponent=6.0, end_exponent=1.5)
    volume_target = displacement_t * 1000.0 / rho
    midbody = base.entrance_start - base.run_end

    def params_of(v: np.ndarray) -> ParametricHullParameters:
        breadth, exponent, centre = (float(value) for value in v)
        return replace(base, breadth=breadth, midship_exponent=exponent, run_end=centre - 0.5 * midbody,
                       entrance_start=centre + 0.5 * midbody)

    def residual(v: np.ndarray) -> np.ndarray:
        hs = upright_hydrostatics(parametric_hull(params_of(v), n_sections=n_sections), draught, rho, kg)
        return np.array([hs.volume_m3 / volume_target - 1.0, (hs.LCB_m - lcb) / length, (hs.GMt_m - gm) / draught])

    x0 = [base.breadth, base.midship_exponent, 0.5 * (base.entrance_start + base.run_end)]
    lower = [0.05 * length, 1.5, 0.5 * midbody + 0.05]
    upper = [0.5 * length, 30.0, 0.95 - 0.5 * midbody]
    solution = least_squares(residual, x0=x0, bounds=(lower, upper), x_scale=[0.05 * length, 0.5, 0.05],
                             xtol=1e-12, ftol=1e-12)
    params = params_of(solution.x)
    return params, upright_hydrostatics(parametric_hull(params, n_sections=n_sections), draught, rho, kg)
