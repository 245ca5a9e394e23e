"""The vectorisable cosine of physics.common.vector_math against libm, and its use in the regular-wave kernels."""

import math

import numpy as np
import pytest

from ship_sim_ros.physics.common.vector_math import COS_ARGUMENT_LIMIT, cos_array, expm1_array


@pytest.mark.parametrize("half_range", [1e-6, 1.0, math.pi, 30.0, 1e3, 1e5])
def test_cosine_matches_libm_to_rounding(half_range):
    x = np.random.default_rng(7).uniform(-half_range, half_range, 200_000)
    assert np.max(np.abs(cos_array(x) - np.cos(x))) <= 3.5e-16


def test_cosine_is_exact_at_quadrant_points_and_even():
    x = np.array([0.0, math.pi / 2, math.pi, 1.5 * math.pi, 2 * math.pi, -math.pi])
    np.testing.assert_allclose(cos_array(x), np.cos(x), rtol=0, atol=2.5e-16)
    assert cos_array(np.array([0.0]))[0] == 1.0
    y = np.linspace(-50.0, 50.0, 1001)
    np.testing.assert_array_equal(cos_array(y), cos_array(-y))


def test_cosine_falls_back_to_libm_beyond_the_reduction_range_and_keeps_nan():
    x = np.array([2.0 * COS_ARGUMENT_LIMIT, -1e12, np.nan, np.inf])
    out = cos_array(x)
    np.testing.assert_array_equal(out[:2], np.cos(x[:2]))
    assert np.isnan(out[2]) and np.isnan(out[3])


@pytest.mark.parametrize("low, high", [(-1e-8, 1e-8), (-0.35, 0.35), (-1.0, 1.0), (-12.0, 3.0), (-745.0, 709.0)])
def test_expm1_within_two_ulp_of_libm(low, high):
    x = np.random.default_rng(3).uniform(low, high, 200_000)
    reference = np.expm1(x)
    assert np.max(np.abs(expm1_array(x) - reference) / np.spacing(np.abs(reference))) <= 2.0


def test_expm1_special_values():
    out = expm1_array(np.array([0.0, 710.0, np.inf, -800.0, -np.inf, np.nan, 1e-300]))
    assert out[0] == 0.0 and out[1] == np.inf and out[2] == np.inf
    assert out[3] == -1.0 and out[4] == -1.0 and np.isnan(out[5]) and out[6] == 1e-300


@pytest.mark.parametrize("half_range", [1.0, math.pi, 30.0, 1e3])
def test_float32_cosine_within_a_few_float32_ulp_of_the_exact_cosine_of_its_argument(half_range):
    x = np.random.default_rng(5).uniform(-half_range, half_range, 200_000).astype(np.float32)
    error = np.abs(cos_array(x).astype(np.float64) - np.cos(x.astype(np.float64)))
    assert cos_array(x).dtype == np.float32
    assert error.max() <= 8e-7  # 7 float32 ulp of 1; the float32 phase itself is uncertain by ulp(|x|)


@pytest.mark.parametrize("low, high", [(-1e-6, 1e-6), (-0.35, 0.35), (-12.0, 3.0), (-87.0, 88.0)])
def test_float32_expm1_within_two_float32_ulp(low, high):
    x = np.random.default_rng(9).uniform(low, high, 200_000).astype(np.float32)
    reference = np.expm1(x.astype(np.float64))
    ulp = np.spacing(np.abs(reference).astype(np.float32)).astype(np.float64)
    got = expm1_array(x)
    assert got.dtype == np.float32
    assert np.max(np.abs(got.astype(np.float64) - reference) / ulp) <= 2.0


def test_float32_special_values():
    out = expm1_array(np.array([0.0, 89.0, np.inf, -100.0, -np.inf, np.nan], dtype=np.float32))
    assert out[0] == 0.0 and out[1] == np.inf and out[2] == np.inf and out[3] == -1.0 and out[4] == -1.0
    assert np.isnan(out[5])
    assert cos_array(np.array([0.0], dtype=np.float32))[0] == 1.0
