"""``rimmp-check SPEC``: the whole pipeline on one spec, ending in a certificate bundle.

spec -> (ITMP for every ``problem``) -> (mission graph and strategy synthesis
for the ``mission``), each answer re-checked by its independent checker ->
braking-invariant lemmas certified by the trusted core -> the bundle in ``--out DIR``
(default ``out/SPEC_NAME/``), which ``rimmp-check audit DIR`` re-verifies.

The bundle is built in a temporary sibling of DIR and swapped in only when it
is complete (:class:`~.output.BundleWriter`): a failed, refused or
interrupted run leaves a previous bundle in DIR byte for byte as it was.
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

from .. import cancel
from ..errors import RimmpError, spec_error_at
from .common import load, print_json, refuse_vacuous, warn
from .options import (add_backend, add_game, add_jobs, add_spec, epilog, nonneg_int,
                      output_file, positive_float, refuse_non_deciding, resolve_jobs)


def register(sub) -> None:
    c = sub.add_parser("check", help="the whole pipeline (default when SPEC is given first)",
                       epilog=epilog("check"))
    add_spec(c)
    add_backend(c, help="SMT backend of the plans and the mission's ITMP calls (default z3)")
    add_game(c)
    c.add_argument("--kmax", type=nonneg_int, metavar="N",
                   help="largest horizon K of the problems (default: each problem's horizon)")
    c.add_argument("--timeout", type=positive_float, metavar="S",
                   help="seconds per solver call")
    add_jobs(c)
    c.add_argument("--json", action="store_true", help="print the results as JSON")
    c.add_argument("--quiet", action="store_true", help="no progress bar or warnings")
    c.add_argument("--out", metavar="DIR",
                   help="write the certificate bundle to DIR (default: out/SPEC_NAME); a "
                        "previous bundle there is replaced only when the new one is complete")
    c.add_argument("--confirm-lemmas", action="store_true",
                   help="also run z3 and cvc5 on every braking lemma now, beside the mission "
                        "work (the lemmas are certified by the trusted core either way; the "
                        "universal ones carry the release's confirmation)")
    c.add_argument("--kyx", metavar="FILE.kyx", type=output_file(".kyx"),
                   help="also write each robot's hybrid program and passive-safety conjecture "
                        "as a KeYmaera X archive (the bundle holds it too)")
    c.set_defaults(run=run)


def _problem_lines(name: str, res) -> list[str]:
    if res.status == "sat":
        return [f"problem {name}: plan with K = {res.k} ({', '.join(res.actions)}); "
                "independent plan check passed"]
    if res.status == "unsat":
        return [f"problem {name}: no plan within K <= {res.k_max}"] + \
            ["  " + line for line in res.blame_lines()]
    return [f"problem {name}: unknown ({res.reason})"]


def refuse_beyond_audit(spec, kmax: int | None) -> dict[str, str]:
    """Refuse (exit 2, before any work) a spec whose bundle the audit would call malformed:
    the audit's own counts of the spec (:func:`rimmp_fm.check.limits.check_spec`, the same
    :class:`~rimmp_fm.check.limits.AuditLimits` record), at the construct they count.

    The objective's automaton is counted for both outcomes (the checker translates the
    objective's negation for a strategy, the objective for a counter-strategy): both
    beyond the limits is refused here; the reasons of the others are returned by owner,
    for :func:`refuse_outcome` once the outcome is known."""
    from ..check.limits import CHECKED_FORMULA, SpecBeyondLimit, check_spec, objective_reason
    from ..check.reader import BundleFormatError
    from ..check.spot_text import mission_objective
    try:
        check_spec(spec, {"kmax": kmax})
    except SpecBeyondLimit as e:
        raise _at(spec, e.pos, e.reason) from None
    except BundleFormatError as e:          # an option's count (--kmax)
        raise RimmpError(f"--kmax {kmax}: {e.reason}, so the certificate bundle could not "
                         "be audited") from None
    m = spec.mission
    if m is None:
        return {}
    # each count below is Spot's translation in a forked child: Spot loaded here first
    # (the strategy check and the bundle's versions load it anyway) is loaded once, not
    # once per child
    import spot  # noqa: F401
    reasons = {o: r for o in CHECKED_FORMULA
               if (r := objective_reason(mission_objective(m), o)) is not None}
    if len(reasons) == len(CHECKED_FORMULA):
        raise _at(spec, m.guarantee.pos, reasons["sys"])
    return reasons


def refuse_outcome(spec, reasons: dict[str, str], cert) -> None:
    """The objective's automaton that the audit needs for this outcome, beyond its limits:
    refused (exit 2) before the bundle is put in place."""
    status = getattr(cert.synthesis, "status", None)
    owner = {"realizable": "sys", "unrealizable": "env"}.get(str(status))
    if owner in reasons:
        raise _at(spec, spec.mission.guarantee.pos, reasons[owner])


def _at(spec, pos, reason: str) -> RimmpError:
    why = f"{reason}, so its certificate bundle could not be audited"
    if pos is None:
        return RimmpError(f"{spec.file or '<string>'}: {why}")
    return spec_error_at(pos, why).located(spec.file, spec.text)


def run(args) -> int:
    from ..certify import certify
    from .output import USER_ERRNOS, BundleWriter, atomic_path, check_bundle_dir, io_error
    from .progress import pair_bar
    from .summary import summary, summary_lines
    from .synth import result_lines

    t0 = time.perf_counter()
    if args.out:   # every output path is checked before anything else
        check_bundle_dir(args.out)
    spec = load(args)
    beyond = refuse_beyond_audit(spec, args.kmax)
    refused = refuse_non_deciding(args, "the pipeline")
    if refused is not None:
        return refused
    warn(spec, args.quiet)
    refuse_vacuous(spec, args.quiet)
    if args.kyx:   # the archive's own refusal (no robot to state it for) comes before any work
        from ..certify.bundle.kyx import write_kyx
        write_kyx(spec, Path(os.devnull))
    out_dir = Path(args.out) if args.out else Path("out") / spec.name
    with BundleWriter(out_dir, create_parent=not args.out) as bundle:
        args.bundle = bundle  # the interrupt message says the bundle was left alone
        try:
            cert = certify(spec, bundle.tmp, backend=args.backend, game=args.game,
                           jobs=resolve_jobs(args.jobs), k_max=args.kmax, timeout=args.timeout,
                           progress=pair_bar(not args.quiet and not args.json),
                           confirm_lemmas=args.confirm_lemmas)
        except OSError as e:  # a full disk, a file system gone read-only: name DIR
            if e.errno not in USER_ERRNOS:
                raise
            raise io_error(out_dir, e, "cannot write the bundle") from None
        cancel.check()  # an answer computed while interrupted is no answer
        refuse_outcome(spec, beyond, cert)
        cert.path = bundle.commit()
    if args.kyx:
        from ..certify.bundle.kyx import write_kyx
        with atomic_path(args.kyx) as tmp:
            write_kyx(spec, tmp)
    out = {"spec": spec.name, "summary": summary(spec), "problems": {}, "mission": None}
    text: list[str] = summary_lines(out["summary"])
    for p in spec.problems:
        res = cert.plans[p.name]
        out["problems"][p.name] = res.to_json()
        text += _problem_lines(p.name, res)
    if cert.synthesis is not None:
        out["mission"] = cert.synthesis.to_json()
        lines = result_lines(cert.synthesis)
        text.append(f"mission: {lines[0]}")
        text.extend(lines[1:])
    text += cert.lines()
    text.append(f"  re-check it with: rimmp-check audit {out_dir}")
    out["certificate"] = {"path": str(out_dir), "claims": cert.claims}
    code = cert.exit_code
    out["exit_code"] = code
    if args.json:
        print_json(out)
    else:
        print("\n".join(text))
        print(f"done in {time.perf_counter() - t0:.2f} s", file=sys.stderr)
    return code
