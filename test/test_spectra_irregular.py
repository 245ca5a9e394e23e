"""Physical checks of the wave spectra and the irregular-sea discretisation in ship_sim_ros.physics.sea.spectra."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

from ship_sim_ros.physics.sea.spectra import (
    SPECTRA,
    bretschneider,
    cos2s_spreading,
    irregular_sea,
    ittc,
    jonswap,
    peak_period_from_mean_period,
    pierson_moskowitz,
    significant_wave_height,
    spectral_moment,
    spectrum_by_name,
)
from ship_sim_ros.physics.sea.waves import WaveField

HS, TP = 3.5, 9.0
OMEGA_P = 2.0 * math.pi / TP


def _integral(function, lo: float = 0.0, hi: float = math.inf) -> float:
    peak = [0.9 * OMEGA_P, OMEGA_P, 1.1 * OMEGA_P]
    body = integrate.quad(function, max(lo, 1e-6), 3 * OMEGA_P, points=peak, limit=400, epsrel=1e-12)[0]
    return body + integrate.quad(function, 3 * OMEGA_P, hi, limit=400, epsrel=1e-12)[0]


def _record(field: WaveField, duration: float, dt: float, x: float = 0.0, y: float = 0.0) -> np.ndarray:
    return np.array([float(field.elevation(x, y, t)) for t in np.arange(0.0, duration, dt)])


# ----------------------------------------------------------------------------- spectra
@pytest.mark.parametrize("name", sorted(SPECTRA))
def test_each_spectrum_integrates_to_hs_squared_over_16(name: str) -> None:
    spectrum = spectrum_by_name(name)
    m0 = _integral(lambda w: float(spectrum(w, HS, TP)))
    assert m0 == pytest.approx(HS**2 / 16.0, rel=1e-2)
    assert m0 == pytest.approx(HS**2 / 16.0, rel=1e-6)  # and in fact to quadrature accuracy


@pytest.mark.parametrize("gamma", [1.0, 2.0, 3.3, 5.0, 7.0])
def test_jonswap_integrates_to_hs_squared_over_16_and_peaks_at_omega_p(gamma: float) -> None:
    m0 = _integral(lambda w: float(jonswap(w, HS, TP, gamma)))
    assert m0 == pytest.approx(HS**2 / 16.0, rel=1e-6)
    omega = np.linspace(0.5 * OMEGA_P, 2.0 * OMEGA_P, 150_001)
    peak = omega[np.argmax(jonswap(omega, HS, TP, gamma))]
    assert peak == pytest.approx(OMEGA_P, rel=1e-4)


def test_jonswap_peak_enhancement() -> None:
    # γ = 1 is the Bretschneider spectrum; at the peak the JONSWAP spectrum is γ A_γ times higher.
    omega = np.linspace(0.2, 3.0, 500)
    np.testing.assert_allclose(jonswap(omega, HS, TP, 1.0), bretschneider(omega, HS, TP), rtol=1e-12)
    for gamma in (2.0, 3.3, 7.0):
        ratio = float(jonswap(OMEGA_P, HS, TP, gamma) / bretschneider(OMEGA_P, HS, TP))
        normalisation = 1.0 - 0.287 * math.log(gamma)  # DNV-RP-C205 approximation of A_γ
        assert ratio == pytest.approx(gamma * normalisation, rel=0.02)


def test_bretschneider_periods() -> None:
    omega = np.linspace(1e-3, 40.0 * OMEGA_P, 2_000_001)
    density = bretschneider(omega, HS, TP)
    m0, m1, m2 = (spectral_moment(omega, density, n) for n in (0, 1, 2))
    assert 4.0 * math.sqrt(m0) == pytest.approx(HS, rel=1e-4)
    t1 = 2 * math.pi * m0 / m1
    assert peak_period_from_mean_period(t1) == pytest.approx(TP, rel=1e-4)
    assert TP / (2 * math.pi * math.sqrt(m0 / m2)) == pytest.approx(1.408, abs=2e-3)  # T_p = 1.408 T_z


def test_named_aliases_are_the_same_spectrum() -> None:
    omega = np.linspace(0.1, 3.0, 300)
    reference = bretschneider(omega, HS, TP)
    for function in (pierson_moskowitz, ittc, spectrum_by_name("Pierson-Moskowitz"), spectrum_by_name(" ITTC ")):
        np.testing.assert_array_equal(function(omega, HS, TP), reference)
    assert spectrum_by_name("JONSWAP") is jonswap
    assert np.all(bretschneider(np.array([-1.0, 0.0]), HS, TP) == 0.0)


def test_unknown_spectrum_raises_naming_valid_names() -> None:
    with pytest.raises(ValueError) as error:
        spectrum_by_name("torsethaugen")
    message = str(error.value)
    assert "torsethaugen" in message
    for name in SPECTRA:
        assert name in message
    with pytest.raises(ValueError, match="jonswap"):
        irregular_sea("no-such-spectrum", HS, TP, 0.0)


# ----------------------------------------------------------------------------- spreading
@pytest.mark.parametrize("s", [0.5, 1.0, 2.0, 10.0, 75.0])
@pytest.mark.parametrize("mean_direction", [0.0, 2.5, -3.0])
def test_cos2s_spreading_integrates_to_one(s: float, mean_direction: float) -> None:
    points = [mean_direction - 2 * math.pi, mean_direction, mean_direction + 2 * math.pi]
    points = [p for p in points if -math.pi < p < math.pi]
    total = integrate.quad(
        lambda th: float(cos2s_spreading(th, s, mean_direction)),
        -math.pi,
        math.pi,
        points=points or None,
        limit=400,
        epsabs=1e-13,
    )[0]
    assert total == pytest.approx(1.0, rel=1e-8)
    # First circular moment: ∫ cos(θ − θ̄) D dθ = s/(s + 1).
    moment = integrate.quad(
        lambda th: math.cos(th - mean_direction) * float(cos2s_spreading(th, s, mean_direction)),
        -math.pi,
        math.pi,
        points=points or None,
        limit=400,
        epsabs=1e-13,
    )[0]
    assert moment == pytest.approx(s / (s + 1.0), rel=1e-8)


def test_short_crested_sea_samples_the_spreading() -> None:
    s, mean = 3.0, 1.2
    sea = irregular_sea("jonswap", HS, TP, mean, spreading_s=s, n_components=200, n_directions=8, seed=5)
    assert sea.n_components == 1600
    weights = sea.amplitude**2
    resultant = np.sum(weights * np.exp(1j * sea.direction)) / np.sum(weights)
    assert math.remainder(np.angle(resultant) - mean, 2 * math.pi) == pytest.approx(0.0, abs=0.01)
    assert abs(resultant) == pytest.approx(s / (s + 1.0), abs=0.01)
    # Spreading must not change the sea's variance.
    long_crested = irregular_sea("jonswap", HS, TP, mean, n_components=200, seed=5)
    assert sea.spectral_moment(0) == pytest.approx(long_crested.spectral_moment(0), rel=1e-12)
    assert np.all(long_crested.direction == mean)


def test_long_crested_sea_has_one_direction() -> None:
    with pytest.raises(ValueError):
        irregular_sea("jonswap", HS, TP, 0.0, n_directions=3)


# ----------------------------------------------------------------------------- irregular sea
@pytest.mark.parametrize(
    ("name", "kwargs"),
    [
        ("jonswap", {}),
        ("bretschneider", {}),
        ("jonswap", {"gamma": 1.8, "spreading_s": 2.0, "n_directions": 2}),
        ("ittc", {"depth": 30.0}),
    ],
)
def test_three_hour_record_gives_hs(name: str, kwargs: dict) -> None:
    sea = irregular_sea(name, HS, TP, 0.7, seed=3, **kwargs)
    record = _record(sea, 3 * 3600.0, 0.5)
    assert significant_wave_height(record) == pytest.approx(HS, rel=0.03)


def test_discrete_variance_is_the_band_integral() -> None:
    lo, hi = 0.3, 2.6
    sea = irregular_sea("jonswap", HS, TP, 0.0, omega_min=lo, omega_max=hi, n_components=80, seed=1)
    band = _integral(lambda w: float(jonswap(w, HS, TP)), lo, hi)
    assert sea.spectral_moment(0) == pytest.approx(band, rel=1e-7)
    assert np.all((sea.omega > lo) & (sea.omega < hi))
    default = irregular_sea("bretschneider", HS, TP, 0.0)
    truncated = 1.0 - default.spectral_moment(0) / (HS**2 / 16.0)
    assert 0.0 < truncated < 0.006  # default band keeps > 99.4 % of the variance


def test_same_seed_same_sea_and_different_seed_different_sea() -> None:
    record = _record(irregular_sea("jonswap", HS, TP, 0.3, seed=42), 600.0, 1.0)
    again = _record(irregular_sea("jonswap", HS, TP, 0.3, seed=42), 600.0, 1.0)
    other = _record(irregular_sea("jonswap", HS, TP, 0.3, seed=43), 600.0, 1.0)
    np.testing.assert_array_equal(record, again)
    assert abs(np.corrcoef(record, other)[0, 1]) < 0.3


def test_frequencies_are_not_on_a_common_grid_and_the_record_does_not_repeat() -> None:
    n = 100
    d_omega = 0.015
    lo, hi = 20 * d_omega, (20 + n) * d_omega  # bin edges are multiples of Δω
    sea = irregular_sea("jonswap", HS, TP, 0.0, omega_min=lo, omega_max=hi, n_components=n, seed=7)
    spacing = np.diff(np.sort(sea.omega))
    assert np.std(spacing) > 0.2 * np.mean(spacing)
    # An equispaced grid ω_i = (20 + i) Δω with the same amplitudes and phases repeats after T = 2π/Δω ...
    grid = WaveField(sea.amplitude, lo + d_omega * np.arange(n), sea.direction, sea.phase)
    period = 2 * math.pi / d_omega
    t = np.arange(0.0, 600.0, 1.0)
    first = np.array([float(grid.elevation(0.0, 0.0, s)) for s in t])
    later = np.array([float(grid.elevation(0.0, 0.0, s + period)) for s in t])
    assert np.corrcoef(first, later)[0, 1] > 0.9999
    # ... the randomly placed frequencies do not.
    first = np.array([float(sea.elevation(0.0, 0.0, s)) for s in t])
    later = np.array([float(sea.elevation(0.0, 0.0, s + period)) for s in t])
    assert abs(np.corrcoef(first, later)[0, 1]) < 0.5


def test_hs_of_a_sine_record() -> None:
    # m0 of a sinusoid of amplitude a is a²/2, so H_m0 = 4 a/√2.
    t = np.linspace(0.0, 1000.0, 100_001)
    assert significant_wave_height(1.5 * np.cos(0.7 * t)) == pytest.approx(4 * 1.5 / math.sqrt(2), rel=1e-3)
