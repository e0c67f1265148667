"""Agreement coefficients against published values, and properties that must hold for any data."""

from __future__ import annotations

import krippendorff
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from edh_data.agreement import coefficients as ag

nan = np.nan

# Krippendorff (2011), "Computing Krippendorff's Alpha-Reliability", section E: 4 observers x 12
# units, values 1-5, with missing data. Published: nominal .743, ordinal .815, interval .849,
# ratio .797. The same data is Gwet (2014) "Handbook of Inter-Rater Reliability" (irrCAC's
# cac.raw4raters): pa .818, AC1 .775 (pe .190); generalised Fleiss kappa .761 (pe .239).
KRIPPENDORFF_2011 = np.array(
    [
        [1, 2, 3, 3, 2, 1, 4, 1, 2, nan, nan, nan],
        [1, 2, 3, 3, 2, 2, 4, 1, 2, 5, nan, 3],
        [nan, 3, 3, 3, 2, 3, 4, 2, 2, 5, 1, nan],
        [1, 2, 3, 3, 2, 4, 4, 1, 2, 5, 1, nan],
    ]
)

# Fleiss (1971), "Measuring nominal scale agreement among many raters", Table 1: 30 patients,
# 6 psychiatrists, 5 diagnoses (as raw ratings in statsmodels' tests). Published kappa .430
# (R irr::kappam.fleiss gives 0.4302445).
FLEISS_1971 = np.array(
    [
        [4, 4, 4, 4, 4, 4],
        [2, 2, 2, 5, 5, 5],
        [2, 3, 3, 3, 3, 5],
        [5, 5, 5, 5, 5, 5],
        [2, 2, 2, 4, 4, 4],
        [1, 1, 3, 3, 3, 3],
        [3, 3, 3, 3, 5, 5],
        [1, 1, 3, 3, 3, 4],
        [1, 1, 4, 4, 4, 4],
        [5, 5, 5, 5, 5, 5],
        [1, 4, 4, 4, 4, 4],
        [1, 2, 4, 4, 4, 4],
        [2, 2, 2, 3, 3, 3],
        [1, 4, 4, 4, 4, 4],
        [2, 2, 4, 4, 4, 5],
        [3, 3, 3, 3, 3, 5],
        [1, 1, 1, 4, 5, 5],
        [1, 1, 1, 1, 1, 2],
        [2, 2, 4, 4, 4, 4],
        [1, 3, 3, 5, 5, 5],
        [5, 5, 5, 5, 5, 5],
        [2, 4, 4, 4, 4, 4],
        [2, 2, 4, 5, 5, 5],
        [1, 1, 4, 4, 4, 4],
        [1, 4, 4, 4, 4, 5],
        [2, 2, 2, 2, 2, 4],
        [1, 1, 1, 1, 5, 5],
        [2, 2, 4, 4, 4, 4],
        [1, 3, 3, 3, 3, 3],
        [5, 5, 5, 5, 5, 5],
    ]
)

# Wikipedia, "Fleiss' kappa", worked example: 10 subjects x 14 raters, 5 categories, counts
# per category. Published: P-bar .378, P_e .213, kappa .210.
WIKIPEDIA_FLEISS = np.array(
    [
        [0, 0, 0, 0, 14],
        [0, 2, 6, 4, 2],
        [0, 0, 3, 5, 6],
        [0, 3, 9, 2, 0],
        [2, 2, 8, 1, 1],
        [7, 7, 0, 0, 0],
        [3, 2, 6, 3, 0],
        [2, 5, 3, 2, 2],
        [6, 5, 2, 1, 0],
        [0, 2, 2, 3, 7],
    ]
)


def codes_of(data: np.ndarray, low: int = 1) -> np.ndarray:
    """int64 [graders, units] codes from float ratings, NaN -> -1."""
    return np.where(np.isnan(data), -1, data - low).astype(np.int64)


def test_krippendorff_2011_all_levels() -> None:
    counts = ag.value_counts(codes_of(KRIPPENDORFF_2011), 5)
    values = np.arange(1, 6, dtype=np.float64)
    published = {"nominal": 0.743, "ordinal": 0.815, "interval": 0.849, "ratio": 0.797}
    for level, value in published.items():
        ours = ag.krippendorff_alpha(counts, level, values)  # type: ignore[arg-type]
        assert ours == pytest.approx(value, abs=5e-4), level
        package = krippendorff.alpha(reliability_data=KRIPPENDORFF_2011, level_of_measurement=level)
        assert ours == pytest.approx(package, abs=1e-12), level


def test_gwet_2014_ac1_and_generalised_fleiss() -> None:
    counts = ag.value_counts(codes_of(KRIPPENDORFF_2011), 5)
    assert ag.percent_agreement(counts) == pytest.approx(0.818, abs=5e-4)
    assert ag.gwet_ac1(counts) == pytest.approx(0.775, abs=5e-4)
    assert ag.fleiss_kappa(counts) == pytest.approx(0.761, abs=5e-4)


def test_fleiss_1971() -> None:
    counts = ag.value_counts(codes_of(FLEISS_1971.T.astype(float)), 5)
    assert ag.fleiss_kappa(counts) == pytest.approx(0.4302445, abs=1e-7)


def test_wikipedia_fleiss_from_counts() -> None:
    assert ag.percent_agreement(WIKIPEDIA_FLEISS) == pytest.approx(0.378, abs=5e-4)
    assert ag.fleiss_kappa(WIKIPEDIA_FLEISS) == pytest.approx(0.210, abs=5e-4)


def _pairs(table: list[list[int]]) -> tuple[np.ndarray, np.ndarray]:
    a = [i for i, row in enumerate(table) for j, n in enumerate(row) for _ in range(n)]
    b = [j for i, row in enumerate(table) for j, n in enumerate(row) for _ in range(n)]
    return np.array(a), np.array(b)


def test_cohen_textbook_cases() -> None:
    # Wikipedia "Cohen's kappa", example 1: 50 proposals, yes/no: [[20, 5], [10, 15]] -> 0.4.
    assert ag.cohen_kappa(*_pairs([[20, 5], [10, 15]]), 2) == pytest.approx(0.4, abs=1e-12)
    # SAS/STAT PROC FREQ agreement example (statsmodels' tests): 0.4842.
    assert ag.cohen_kappa(*_pairs([[0, 4, 1], [0, 8, 0], [0, 1, 5]]), 3) == pytest.approx(
        0.4842, abs=5e-5
    )


def test_degenerate_data_gives_none_not_a_crash() -> None:
    same = np.array([[3, 0, 0], [2, 0, 0], [3, 0, 0]])
    assert ag.krippendorff_alpha(same) is None
    assert ag.percent_agreement(same) == 1.0
    assert ag.gwet_ac1(same) == 1.0
    single = np.array([[1, 0, 0], [0, 1, 0]])  # one grader: nothing is pairable
    assert ag.krippendorff_alpha(single) is None and ag.percent_agreement(single) is None
    assert ag.cohen_kappa(np.array([0, 0]), np.array([0, 0]), 3) is None


ratings = st.integers(2, 6).flatmap(
    lambda g: st.integers(3, 40).flatmap(
        lambda n: st.lists(
            st.lists(st.integers(-1, 2), min_size=n, max_size=n), min_size=g, max_size=g
        )
    )
)


@settings(max_examples=150, deadline=None)
@given(ratings, st.sampled_from(["nominal", "ordinal", "interval", "ratio"]))
def test_matches_the_krippendorff_package(rows: list[list[int]], level: str) -> None:
    codes = np.array(rows, dtype=np.int64)
    counts = ag.value_counts(codes, 3)
    values = np.array([1.0, 2.0, 4.0])
    ours = ag.krippendorff_alpha(counts, level, values)  # type: ignore[arg-type]
    if ours is None:
        return
    data = np.where(codes < 0, np.nan, values[np.maximum(codes, 0)])
    package = krippendorff.alpha(
        reliability_data=data, value_domain=values, level_of_measurement=level
    )
    assert ours == pytest.approx(package, abs=1e-9)


@settings(max_examples=100, deadline=None)
@given(ratings, st.permutations([0, 1, 2]), st.randoms(use_true_random=False))
def test_alpha_is_invariant_to_grader_order_and_relabelling(
    rows: list[list[int]], relabel: list[int], rnd: object
) -> None:
    codes = np.array(rows, dtype=np.int64)
    base = ag.krippendorff_alpha(ag.value_counts(codes, 3))
    shuffled = codes[::-1]
    renamed = np.where(codes < 0, -1, np.array(relabel)[np.maximum(codes, 0)])
    for other in (shuffled, renamed):
        again = ag.krippendorff_alpha(ag.value_counts(other, 3))
        assert (base is None and again is None) or again == pytest.approx(base, abs=1e-12)


def _synthetic(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    truth = rng.choice(3, size=n, p=[0.3, 0.5, 0.2])
    codes = np.where(rng.random((2, n)) < 0.8, truth, rng.integers(0, 3, (2, n)))
    return ag.value_counts(codes.astype(np.int64), 3)


def test_bootstrap_is_seeded_contains_the_estimate_and_shrinks() -> None:
    counts = _synthetic(200, 1)
    a = ag.bootstrap_alpha(counts, "nominal", None, 1000, np.random.default_rng(7))
    b = ag.bootstrap_alpha(counts, "nominal", None, 1000, np.random.default_rng(7))
    np.testing.assert_array_equal(a, b)
    low, high = np.percentile(a, [2.5, 97.5])
    assert low < ag.krippendorff_alpha(counts) < high  # type: ignore[operator]
    widths = []
    for n in (100, 1600):
        boot = ag.bootstrap_alpha(_synthetic(n, 2), "nominal", None, 1000, np.random.default_rng(3))
        widths.append(np.subtract(*np.percentile(boot, [97.5, 2.5])))
    assert 2.5 < widths[0] / widths[1] < 6.0  # sqrt(1600 / 100) = 4


def test_unit_weights_of_one_reproduce_alpha() -> None:
    counts = ag.value_counts(codes_of(KRIPPENDORFF_2011), 5)
    values = np.arange(1, 6, dtype=np.float64)
    for level in ("nominal", "ordinal", "interval", "ratio"):
        again = ag.bootstrap_from_weights(counts, level, values, np.ones((1, counts.shape[0])))  # type: ignore[arg-type]
        assert again[0] == pytest.approx(ag.krippendorff_alpha(counts, level, values), abs=1e-12)  # type: ignore[arg-type]
