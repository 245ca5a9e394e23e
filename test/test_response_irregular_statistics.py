"""Irregular-sea response statistics (analysis.response.irregular_response) and ship-sim run in an irregular sea."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from ship_sim_ros.analysis.response import irregular_response


def test_spectrum_integrates_to_the_variance_and_peaks_at_the_dominant_frequency():
    rng = np.random.default_rng(5)
    times = np.arange(0.0, 3600.0, 0.1)
    omegas = np.linspace(0.4, 0.8, 60)
    amplitudes = 0.2 * np.exp(-(((omegas - 0.6) / 0.05) ** 2))
    phases = rng.uniform(0.0, 2.0 * math.pi, omegas.size)
    series = 3.0 + np.sum(amplitudes[:, None] * np.cos(omegas[:, None] * times + phases[:, None]), axis=0)
    stats = irregular_response(times, series)
    variance = float(np.var(series))
    assert np.trapezoid(stats.spectrum, stats.frequencies) == pytest.approx(variance, rel=0.02)
    assert stats.significant_amplitude == pytest.approx(2.0 * math.sqrt(variance))
    assert stats.mean == pytest.approx(3.0, abs=0.01)
    assert stats.peak_frequency == pytest.approx(0.6, abs=0.05)
    assert stats.maximum >= stats.significant_amplitude


def test_run_in_an_irregular_sea_reports_significant_amplitudes_and_spectra(config_dir, tmp_path):
    out = tmp_path / "irregular.csv"
    result = subprocess.run([sys.executable, "-m", "ship_sim_ros.cli", "run",
                             str(config_dir / "scenarios" / "roro_irregular_beam.yaml"), "--duration", "200",
                             "--transient-s", "50", "--out", str(out), "--json"], capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)["irregular"]
    record = np.genfromtxt(out, delimiter=",", names=True)
    window = record["time_s"] >= 50.0
    for name in ("heave_m", "roll_deg", "pitch_deg"):
        stats = summary[name]
        x = record[name][window] - record[name][window].mean()
        # The statistics describe the record written beside them: its RMS and largest excursion from the mean ...
        assert stats["rms"] == pytest.approx(x.std(), rel=1e-3)
        assert stats["max"] == pytest.approx(np.abs(x).max(), rel=1e-3)
        # ... and the significant amplitude is the mean of the highest third of its zero-up-crossing amplitudes
        # (Ochi 1998, ch. 3), within the scatter of a record of 9 to 17 cycles.
        up = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
        amplitudes = np.sort([0.5 * (x[a:b].max() - x[a:b].min()) for a, b in zip(up[:-1], up[1:])])[::-1]
        highest_third = amplitudes[: max(1, amplitudes.size // 3)].mean()
        assert stats["significant_amplitude"] == pytest.approx(highest_third, rel=0.2)
    assert summary["roll_deg"]["significant_amplitude"] > summary["pitch_deg"]["significant_amplitude"]  # beam seas
    spectra = np.loadtxt(summary["spectra_csv"], delimiter=",", skiprows=1)
    assert spectra.shape[1] == 4 and np.all(spectra[:, 1:] >= 0.0)
    for column, name in enumerate(("heave_m", "roll_deg", "pitch_deg"), start=1):  # ∫S dω = σ² (one Welch segment)
        assert np.trapezoid(spectra[:, column], spectra[:, 0]) == pytest.approx(summary[name]["rms"] ** 2, rel=0.15)
