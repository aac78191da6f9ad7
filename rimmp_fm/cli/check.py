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

import sys
import time
from pathlib import Path

from .. import cancel
from .common import load, print_json, warn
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


def run(args) -> int:
    from ..certify import certify
    from .output import USER_ERRNOS, BundleWriter, atomic_path, io_error
    from .progress import pair_bar
    from .summary import summary, summary_lines
    from .synth import result_lines

    t0 = time.perf_counter()
    spec = load(args)
    refused = refuse_non_deciding(args, "the pipeline")
    if refused is not None:
        return refused
    warn(spec, args.quiet)
    out_dir = Path(args.out) if args.out else Path("out") / spec.name
    with BundleWriter(out_dir) as bundle:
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
        cert.path = bundle.commit()
    if args.kyx:
        from ..certify.kyx import write_kyx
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
