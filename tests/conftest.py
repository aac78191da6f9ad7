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

The full suite runs in two worker processes (README: ``pytest -q -n 2 --dist
loadgroup``, pytest-xdist).  A session or module fixture is built once per
process, so :func:`pytest_collection_modifyitems` gives every test an
``xdist_group`` that keeps together what shares one (see :func:`_group`), and
puts the groups that take longest first (:data:`FIRST`) so that no long group
starts last and runs alone.
"""
from __future__ import annotations

import copy
import dataclasses
import fnmatch
import os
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
    # load 10 on 2 cores)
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
    "tests/certify/test_certify.py::test_no_plan_is_certified_by_one_unsat_certificate_per_k",
    "tests/certify/test_certify.py::test_the_zigzag_bundle_layout_and_its_claims",
    "tests/certify/test_certify.py::test_undischarged_lemmas_are_reported_as_such",
    "tests/certify/test_certify.py::test_without_confirmation_an_unsat_claim_is_certified_by_its_certificates",
    "tests/bench/test_bench_markdown.py::test_the_command_regenerates_a_readme_section_in_place",
    "tests/certify/test_audit_limits.py::test_refuted_pairs_not_re_run_within_the_budget_are*",
    # the rest of the suite: >= 1 s each in the fast tier at load 5-10 on 2 cores
    # (solver processes, subprocess pipelines, simulations, dask, brute-force oracles)
    "tests/certify/test_discharge_batch.py::test_a_deadline_cuts_the_batch_and_says_so",
    "tests/certify/test_discharge_batch.py::test_a_script_that_hangs_times_out_alone_and_th*",
    "tests/certify/test_discharge_batch.py::test_discharge_starts_one_process_per_solver",
    "tests/certify/test_discharge_batch.py::test_one_process_per_solver_gives_every_script_*",
    "tests/certify/test_kyx.py::test_a_custom_margin_is_the_guard_of_the_archive",
    "tests/certify/test_kyx.py::test_rimmp_check_kyx_writes_the_file_and_every_bundle_with_*",
    "tests/certify/test_kyx.py::test_the_archive_parses_and_its_constants_are_the_specs[*",
    "tests/certify/test_lemmas.py::test_accelerate_and_brake_steps_hold_at_sampled_worst_ca*",
    "tests/certify/test_lemmas.py::test_accelerating_on_the_stopping_distance_alone_is_fals*",
    "tests/certify/test_lemmas.py::test_every_true_lemma_is_discharged_by_z3_and_cvc5",
    "tests/certify/test_lemmas.py::test_the_seed_typo_brake_with_minus_A_is_false",
    "tests/certify/test_margins.py::test_a_sound_non_template_margin_bundle_passes_its_own_audit",
    "tests/certify/test_margins.py::test_rimmp_check_exits_1_and_prints_the_counterexample",
    "tests/certify/test_polycert.py::test_each_robot_is_certified_by_the_substituted_univer*",
    "tests/certify/test_polycert.py::test_every_perturbation_of_every_certificate_is_reject*",
    "tests/certify/test_polycert.py::test_the_audit_certifies_the_lemmas_with_the_solvers_u*",
    "tests/certify/test_polycert.py::test_the_audit_re_checks_the_certificates_without_solv*",
    "tests/certify/test_polycert.py::test_the_finder_finds_and_the_checker_verifies_a_certi*",
    "tests/check/test_check_imports.py::test_a_fresh_interpreter_importing_the_core_and_aud*",
    "tests/cli/test_cli_bench.py::test_bench_prints_one_row_per_backend_and_variant_and_wri*",
    "tests/cli/test_cli_faults.py::test_a_call_lost_with_two_dask_workers_is_unknown_not_an*",
    "tests/cli/test_cli_faults.py::test_a_closed_pipe_ends_quietly_with_the_real_status[[]*",
    "tests/cli/test_cli_faults.py::test_a_directory_that_is_no_bundle_is_refused_before_any*",
    "tests/cli/test_cli_faults.py::test_a_full_disk_leaves_the_bundle_and_no_half_bundle",
    "tests/cli/test_cli_faults.py::test_a_killed_dask_worker_is_retried_and_the_answer_stan*",
    "tests/cli/test_cli_faults.py::test_a_number_of_5000_digits_is_a_positioned_error",
    "tests/cli/test_cli_faults.py::test_a_read_only_file_system_is_exit_2_naming_the_path[*",
    "tests/cli/test_cli_faults.py::test_a_rerun_replaces_the_bundle_whole",
    "tests/cli/test_cli_faults.py::test_a_second_run_into_the_same_out_is_refused",
    "tests/cli/test_cli_faults.py::test_a_spec_error_leaves_the_bundle_byte_identical",
    "tests/cli/test_cli_faults.py::test_a_usage_error_leaves_the_bundle_byte_identical[[]*",
    "tests/cli/test_cli_faults.py::test_an_ascii_terminal_gets_ascii_output",
    "tests/cli/test_cli_faults.py::test_an_interrupt_at_a_random_point_keeps_the_bundle_and*",
    "tests/cli/test_cli_faults.py::test_an_unreachable_scheduler_is_exit_2",
    "tests/cli/test_cli_faults.py::test_bad_option_values_are_usage_errors_found_before_any*",
    "tests/cli/test_cli_faults.py::test_control_characters_are_escaped_in_the_excerpt",
    "tests/cli/test_cli_faults.py::test_cr_only_line_endings_parse",
    "tests/cli/test_cli_faults.py::test_non_ascii_digits_and_letters_are_named[[]*",
    "tests/cli/test_cli_faults.py::test_sigint_reaches_synth_through_z3_and_no_answer_is_pr*",
    "tests/cli/test_cli_faults.py::test_smtlib_writes_the_queries_and_claims_no_answer",
    "tests/cli/test_cli_faults.py::test_standard_output_on_a_full_device_is_exit_2",
    "tests/cli/test_cli_faults.py::test_synth_with_workers_stops_them_without_tracebacks_or*",
    "tests/cli/test_cli_progress.py::test_a_terminal_shows_progress_with_the_elapsed_time[*",
    "tests/cli/test_cli_progress.py::test_no_terminal_or_quiet_shows_nothing[[]*",
    "tests/lang/test_lang_errors.py::test_installed_cli_reports_errors[[]*",
    "tests/lang/test_lang_examples.py::test_installed_cli_prints_the_json_summary",
    "tests/lang/test_lang_fuzz.py::test_random_text",
    "tests/lang/test_nesting.py::test_the_error_is_at_the_node_the_reference_search_finds[*",
    "tests/logic/test_bmc_adversarial.py::test_a_timeout_is_unknown_with_its_reason[[]*",
    "tests/logic/test_bmc_adversarial.py::test_a_two_thousand_deep_next_chain",
    "tests/logic/test_bmc_adversarial.py::test_linearize_is_not_recursive",
    "tests/logic/test_bmc_adversarial.py::test_the_same_query_gives_the_same_trace_in_a_fre*",
    "tests/logic/test_bmc_adversarial.py::test_the_same_query_gives_the_same_trace_whatever*",
    "tests/logic/test_bmc_adversarial.py::test_unsat_cores_are_unsat_alone_and_name_their_o*",
    "tests/logic/test_bmc_arith_bruteforce.py::test_every_backend_is_exact",
    "tests/logic/test_bmc_arith_bruteforce.py::test_hand_checked_statuses[[]*",
    "tests/logic/test_bmc_arith_bruteforce.py::test_one_shot_z3_is_exact",
    "tests/logic/test_bmc_arith_bruteforce.py::test_sessions_with_non_monotonic_bounds_agre*",
    "tests/logic/test_bmc_bruteforce.py::test_incremental_session_matches_brute_force[[]*",
    "tests/logic/test_bmc_session.py::test_incremental_and_fresh_sessions_agree",
    "tests/logic/test_bmc_session.py::test_two_hundred_instants_without_recursion_errors",
    "tests/logic/test_semantics.py::test_long_traces_and_deep_formulas_do_not_recurse",
    "tests/logic/test_spot_differential.py::test_finite_semantics_agrees_with_spot_ltlf",
    "tests/logic/test_spot_differential.py::test_lasso_semantics_agrees_with_spot_on_random*",
    "tests/logic/test_templates.py::test_sessions_with_and_without_templates_agree[*",
    "tests/mission/games/test_games_arena_pins.py::test_pinned_enumeration_gives_the_succes*",
    "tests/mission/games/test_games_tlsf_set.py::test_a_mission_whose_automaton_exceeds_the*",
    "tests/mission/games/test_games_tlsf_set.py::test_synthesis_agrees_with_the_direct_game*",
    "tests/mission/test_mission_batched.py::test_batched_mission_graph_is_the_per_pair_grap*",
    "tests/mission/test_mission_batched.py::test_horizons_below_the_relaxation_distance_are*",
    "tests/mission/test_mission_batched.py::test_plan_targets_answers_like_plan_for_each_pa*",
    "tests/mission/test_mission_parallel.py::test_a_dask_cluster_gives_the_serial_graph",
    "tests/mission/test_mission_parallel.py::test_answers_carried_on_dask_give_the_serial_g*",
    "tests/mission/test_mission_parallel.py::test_itmp_moves_are_the_same_in_processes_and_*",
    "tests/mission/test_mission_reference.py::test_the_reference_zielonka_agrees_with_brute*",
    "tests/mission/test_mission_reuse.py::test_answers_carried_in_two_workers_give_the_seri*",
    "tests/mission/test_mission_reuse.py::test_progress_counts_every_sent_pair_once_when_an*",
    "tests/mission/test_mission_reuse.py::test_reused_warehouse_graph_is_the_per_pair_plan_*",
    "tests/mission/test_mission_reuse.py::test_symmetric_objects_the_mission_tells_apart_gi*",
    "tests/mission/test_mission_tulip_size.py::test_a_300_state_relay_is_solved_by_tulip_as*",
    "tests/mission/test_mission_warehouse.py::test_the_warehouse_is_realizable_with_itmp_mo*",
    "tests/motion/test_dwa.py::test_zigzag_reaches_the_exit_through_the_four_walls",
    "tests/motion/test_headon.py::test_no_active_collision_over_many_seeds[[]*",
    "tests/motion/test_headon.py::test_random_obstacles_from_the_spec_count_are_safe",
    "tests/motion/test_headon.py::test_without_the_supervisor_the_same_scenario_collides",
    "tests/motion/test_headon.py::test_zigzag_head_on[[]*",
    "tests/motion/test_margin_sim.py::test_a_refuted_margin_collides_in_simulation",
    "tests/motion/test_margin_sim.py::test_the_seed_margin_as_a_custom_margin_stays_passive*",
    "tests/motion/test_mission_sim.py::test_the_strategy_is_played_and_its_plans_are_driven",
    "tests/motion/test_plot_cli.py::test_cli_reports_the_real_time_factor_and_only_the_clos*",
    "tests/motion/test_plot_cli.py::test_cli_simulate_zigzag_is_safe",
    "tests/motion/test_plot_cli.py::test_the_plot_is_a_non_empty_png",
    "tests/motion/test_vectorised.py::test_clear_agrees_with_every_polygon_checked_in_turn",
    "tests/motion/test_vectorised.py::test_clearance_per_obstacle_is_the_per_polygon_minimu*",
    "tests/solvers/test_registry.py::test_a_timeout_is_unknown[[]yices[]]",
    "tests/solvers/test_smtlib_scripts.py::test_scripts_get_the_native_answers[[]*",
    "tests/test_layers.py::test_no_cycle_across_layers_besides_the_allowed_edges",
    "tests/test_layers.py::test_no_module_imports_a_higher_layer",
    "tests/test_layers.py::test_the_leaf_modules_import_nothing_of_the_package",
    "tests/test_layers.py::test_the_trusted_core_imports_only_what_it_may_trust",
    "tests/tmp/test_cli_plan.py::test_console_script",
    "tests/tmp/test_itmp.py::test_plan_in_worker_processes",
    "tests/tmp/test_itmp.py::test_zigzag_shortest_plan[[]z3[]]",
    "tests/tmp/test_oracle.py::test_mission_queries_against_the_oracle",
    "tests/tmp/test_oracle.py::test_random_task_languages_against_the_oracle",
    "tests/tmp/test_oracle.py::test_random_worlds_against_the_oracles",
    "tests/tmp/test_random.py::test_random_worlds",
    # and the fast tier's own slowest (>= 0.8 s at load 2-3)
    "tests/mission/test_mission_warehouse.py::test_every_planned_strategy_edge_carries_its_*",
    "tests/mission/test_mission_warehouse.py::test_tulip_agrees_on_the_warehouse_graph",
    "tests/motion/test_mission_sim.py::test_the_mission_run_is_safe_and_complete",
    "tests/motion/test_vectorised.py::test_clearance_along_a_trajectory_is_the_per_polygon_*",
    "tests/test_layers.py::test_the_allow_list_holds_only_edges_that_still_exist",
    "tests/tmp/test_formulas.py::test_expand_inside_and_stay",
    "tests/tmp/test_itmp.py::test_warehouse_pick_at_w1_drop_at_w3[[]cvc5[]]",
    "tests/tmp/test_itmp.py::test_warehouse_two_objects",
    "tests/tmp/test_itmp.py::test_warehouse_unreachable_target_blames_the_target",
    "tests/tmp/test_itmp.py::test_zigzag_shortest_plan[[]cvc5[]]",
    "tests/tmp/test_oracle.py::test_the_checker_accepts_only_valid_task_plans",
    "tests/tmp/test_templates_itmp.py::test_templated_and_direct_sessions_agree_at_*[[]carry1*",
    # the fast tier's slowest after the suite ran in workers (>= 5 s at load 1-2): a venv
    # built and installed, twenty interrupts of solver processes, an automaton explosion
    "tests/cli/test_audit_only_install.py::test_the_audit_environment_has_only_the_cores_*",
    "tests/cli/test_audit_only_install.py::test_every_committed_bundle_passes_the_audit_w*",
    "tests/cli/test_audit_only_install.py::test_a_tampered_bundle_still_fails_there",
    "tests/cli/test_interrupt_children.py::test_no_process_of_the_run_outlives_twenty_inte*",
    "tests/cli/test_pipeline_limits.py::test_an_objective_whose_automata_explode_is_refuse*",
    # and (>= 2 s at load 2 in two workers) a browser, whole audits through the command
    "tests/report/test_report_browser.py::*",
    "tests/report/test_report_page.py::test_report_command_writes_the_default_file_and_exi*",
    "tests/report/test_report_page.py::test_audit_html_writes_the_same_page",
    "tests/certify/test_certify.py::test_lemma_claims_say_which_confirmation_was_done",
    "tests/certify/test_certify_planner.py::test_certify_asks_warehouse2_in_the_sessions_sy*",
    "tests/certify/test_lemmas.py::test_rimmp_check_confirm_lemmas_runs_the_solvers_beside*",
    "tests/certify/test_audit_checked.py::test_a_lone_surrogate_and_ansi_escapes_are_print*",
    "tests/certify/test_audit_checked.py::test_quiet_still_prints_the_manifest_sha256_and_*",
    "tests/certify/test_audit_checked.py::test_a_bundle_of_long_numbers_from_a_crlf_bom_sp*",
    # the tally of the tamper property needs every example of it; the committed crowded's
    # one case (its megabyte of unsat certificates)
    "tests/certify/test_audit_tamper.py::test_the_tamper_property_ran_every_mutation_of_the_bundle*",
    "tests/certify/test_audit_tamper.py::test_the_committed_crowdeds_largest_unsat_certificate*",
    # mypy over the strict packages; wheels built
    "tests/test_typing.py::*",
    "tests/lang/test_grammar_package.py::*",
)

#: hypothesis examples per property test in the fast tier
FAST_EXAMPLES = 10

#: the groups (see :func:`_group`) that start first when the suite runs in workers,
#: longest first (``pytest --durations`` of the full suite); the rest keep the file order
FIRST: tuple[str, ...] = (
    "tests/certify/test_audit_tamper.py::warehouse",
    "tests/mission/test_mission_reuse.py",
    "tests/certify/test_audit_tamper.py::zigzag",
    "tests/certify/test_audit_tamper.py::crowded",
    "tests/tmp/test_oracle.py",
    "tests/certify/test_audit_tamper.py::relay",
    "tests/certify/test_audit_tamper.py::tug",
    "tests/certify/test_audit_tamper.py",
    "built_bundle",
    "tests/cli/test_interrupt_children.py",
    "tests/cli/test_pipeline_limits.py",
    "tests/certify/test_polycert.py",
    "tests/certify/test_discharge_batch.py",
    "tests/cli/test_cli_faults.py",
    "tests/motion/test_headon.py",
)


def _fast_tier(config: pytest.Config) -> bool:
    """The fast tier is asked for by deselecting the slow tests (``-m "not slow"``)."""
    return "not slow" in " ".join(str(config.getoption("markexpr") or "").split())


def pytest_configure(config: pytest.Config) -> None:
    from hypothesis import settings
    settings.register_profile("fast", max_examples=FAST_EXAMPLES)
    if _fast_tier(config):
        settings.load_profile("fast")
    if hasattr(config.option, "loadscopereorder"):
        # pytest-xdist would hand out the groups with the most tests first: the order of
        # the collection (FIRST, then the files) is the one measured
        config.option.loadscopereorder = False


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
    for item in items:
        item.add_marker(pytest.mark.xdist_group(_group(item)))
    if os.environ.get("PYTEST_XDIST_WORKER"):
        # the workers' common collection order is the order the groups are handed out
        rank = {g: i for i, g in enumerate(FIRST)}
        items.sort(key=lambda item: rank.get(_group(item), len(rank)))   # stable


def _group(item: pytest.Item) -> str:
    """The worker group of ``item``: its file (module fixtures are built once), the
    tests that build bundles through :func:`built_bundle` (one per process) together,
    and the tamper property of each committed bundle with its tally (the tally counts
    what its process ran)."""
    file = item.nodeid.split("::")[0]
    if "built_bundle" in getattr(item, "fixturenames", ()):
        return "built_bundle"
    callspec = getattr(item, "callspec", None)
    if file == "tests/certify/test_audit_tamper.py" and callspec is not None \
            and ("tampered" in item.name or "ran_every_mutation" in item.name):
        return f"{file}::{callspec.params['name']}"
    return file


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
