"""The test tiers and the expensive fixtures shared by every test directory.

Two tiers (README "Start here"):

* ``pytest -q`` is the full suite: every test, every hypothesis example;
* ``pytest -q -m "not slow"`` is the fast tier for development: the tests
  listed in :data:`SLOW` are deselected, and every hypothesis test runs at
  most :data:`FAST_EXAMPLES` examples (the ``fast`` hypothesis profile, and a
  cap on the tests that set ``max_examples`` themselves).

The tests are marked here, by node-id patterns, rather than in each file, so
that a test file needs no edit to move between tiers.  The list comes from
``pytest --durations=0`` on the full suite: the tests that take seconds each
(whole bundles, the main job, wheels, subprocess pipelines, mypy).

:func:`built_bundle` certifies a spec once per session per set of arguments
and hands each test its own copy, so tests that only read or tamper with a
bundle do not each pay for building it.
"""
from __future__ import annotations

import copy
import dataclasses
import fnmatch
import shutil
import warnings
from pathlib import Path

import pytest

#: the node ids (``fnmatch`` patterns) of the slow tier, measured with
#: ``pytest --durations=0``; a pattern that matches no test is a warning of the
#: full suite (see :func:`pytest_collection_modifyitems`), so the list cannot go
#: stale silently
SLOW: tuple[str, ...] = (
    # whole bundles built, the main job, figures that run the bench (>= 4 s each at
    # load 10 on 2 cores, about 1 s and more on a quiet machine)
    "tests/bench/test_audit_figure.py::test_the_figure_times_production_and_both_audits*",
    "tests/bench/test_audit_figure.py::test_the_suite_prints_figure_g_among_the_limit_figures",
    "tests/bench/test_bench_suite.py::test_a_small_suite_gives_cells_limits_csv_and_plot",
    "tests/bench/test_sim_figure.py::test_the_figure_runs_the_simulate_command*",
    "tests/certify/test_audit.py::test_a_certified_lemma_set_whose_certificate_does_not_check*",
    "tests/certify/test_audit.py::test_a_lemma_replaced_by_a_false_one_is_rejected",
    "tests/certify/test_audit.py::test_every_committed_bundle_passes_the_audit[[]*",
    "tests/certify/test_audit_attacks.py::test_an_honest_unrealizable_bundle_over_computed_moves*",
    "tests/certify/test_audit_limits.py::test_a_generous_budget_confirms_the_refuted_pairs",
    "tests/certify/test_audit_limits.py::test_a_strategy_with_too_many_*",
    "tests/certify/test_audit_limits.py::test_an_honest_bundle_exactly_at_every_limit_passes*",
    "tests/certify/test_audit_limits.py::test_an_unlisted_strategy_file_is_counted_too",
    "tests/certify/test_audit_limits.py::test_honest_bundles_stay_far_below_the_limits",
    "tests/certify/test_audit_limits.py::test_more_relied_on_pairs_than_the_limit_are_refused*",
    "tests/certify/test_audit_limits.py::test_plan_checks_against_too_much_geometry_are_refused",
    "tests/certify/test_audit_limits.py::test_the_budget_does_not_hide_a_plan_the_rerun_finds",
    "tests/certify/test_audit_limits.py::test_too_many_atom_evaluations_are_refused",
    "tests/certify/test_audit_limits.py::test_too_many_recorded_refuted_pairs_are_refused",
    "tests/certify/test_certify.py::test_audit_exit_codes",
    "tests/certify/test_certify.py::test_certifying_twice_gives_the_same_signed_bundle",
    "tests/certify/test_certify.py::test_check_*",
    "tests/certify/test_certify.py::test_no_plan_is_claimed_confirmed_never_certified",
    "tests/certify/test_certify.py::test_the_zigzag_bundle_layout_and_its_claims",
    "tests/certify/test_certify.py::test_undischarged_lemmas_are_reported_as_such",
    "tests/certify/test_certify.py::test_without_confirmation_an_unsat_claim_rests_on_one_solver",
    # the tally of the tamper property needs every example of it
    "tests/certify/test_audit_tamper.py::test_the_tamper_property_ran_at_least_500_mutations",
    # mypy over the strict packages; wheels built
    "tests/test_typing.py::*",
    "tests/lang/test_grammar_package.py::*",
)

#: hypothesis examples per property test in the fast tier
FAST_EXAMPLES = 10


def _fast_tier(config: pytest.Config) -> bool:
    """The fast tier is asked for by deselecting the slow tests (``-m "not slow"``)."""
    return "not slow" in " ".join(str(config.getoption("markexpr") or "").split())


def pytest_configure(config: pytest.Config) -> None:
    from hypothesis import settings
    settings.register_profile("fast", max_examples=FAST_EXAMPLES)
    if _fast_tier(config):
        settings.load_profile("fast")


@pytest.hookimpl(tryfirst=True)   # before -m deselects by marker
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    used: set[str] = set()
    for item in items:
        for pattern in SLOW:
            if fnmatch.fnmatchcase(item.nodeid, pattern):
                item.add_marker(pytest.mark.slow)
                used.add(pattern)
    whole_suite = {Path(str(a)).as_posix().rstrip("/") for a in config.args} <= {"tests", "."}
    if whole_suite and not config.getoption("keyword") and len(used) < len(SLOW):
        warnings.warn(pytest.PytestWarning(
            f"tests/conftest.py: SLOW patterns that match no test: {sorted(set(SLOW) - used)}"))
    if _fast_tier(config):
        _cap_examples(items)


def _cap_examples(items: list[pytest.Item]) -> None:
    """At most FAST_EXAMPLES examples for a hypothesis test that sets its own
    ``max_examples`` (an explicit setting wins over the profile)."""
    from hypothesis import settings
    for item in items:
        fn = getattr(item, "obj", None)
        own = getattr(fn, "_hypothesis_internal_use_settings", None)
        if own is not None and own.max_examples > FAST_EXAMPLES:
            # hypothesis reads this attribute when the test runs (its @settings does the same)
            fn._hypothesis_internal_use_settings = settings(own, max_examples=FAST_EXAMPLES)


@pytest.fixture(scope="session")
def built_bundle(tmp_path_factory):
    """``build(spec, tmp_path, **certify_kwargs)``: the :class:`CertifyResult` of
    ``rimmp_fm.certify(spec, ..., **certify_kwargs)``, built once per session per
    (spec, arguments), with ``path`` a private copy of the bundle under ``tmp_path``
    (the test may edit it)."""
    import rimmp_fm
    built: dict = {}

    def build(spec, tmp_path: Path, **kwargs):
        key = (str(spec), tuple(sorted(kwargs.items())))
        if key not in built:
            built[key] = rimmp_fm.certify(spec, tmp_path_factory.mktemp("bundle") / "b",
                                          **kwargs)
        res = built[key]
        dst = tmp_path / f"bundle-{len(list(tmp_path.glob('bundle-*')))}"
        shutil.copytree(res.path, dst, symlinks=True)
        return dataclasses.replace(res, path=dst, manifest=copy.deepcopy(res.manifest))
    return build
