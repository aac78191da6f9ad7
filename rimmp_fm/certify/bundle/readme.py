"""``README.txt``: the bundle's claims for a human reader, grouped by evidence."""
from __future__ import annotations

from textwrap import wrap

from ...check.verdict import shown
from ..braking.obligations import DEFINITIONS, INVARIANT

GROUPS = [
    ("CERTIFIED: an independent checker re-verifies a witness in this bundle",
     lambda c: c.get("certified") is True),
    ("CONFIRMED BY TWO SOLVERS: no witness to re-check; the audit re-runs it on z3 and cvc5",
     lambda c: not c.get("certified") and c.get("evidence") == "two solvers"),
    ("CLAIMED ONLY OR NOT DECIDED: one solver's word, a disagreement, or no answer",
     lambda c: not c.get("certified") and c.get("evidence") != "two solvers"),
]


def _item(c: dict) -> list[str]:
    head = f"  * {c['id']}: {c['claim']}"
    if c.get("statement_by"):
        head += f" ({c['statement_by']})"
    rows = [head]
    if c.get("files"):
        shown = c["files"] if len(c["files"]) <= 3 else c["files"][:2] + [
            f"... {len(c['files']) - 2} more"]
        rows.append("      files: " + ", ".join(shown))
    for key in ("how", "reason", "note"):
        if c.get(key):
            rows += wrap(f"{key}: {c[key]}", 88, initial_indent="      ",
                         subsequent_indent="        ")
    return rows


def _parts(c: dict) -> list[tuple[int, dict]]:
    """(group, item) for each part of claim ``c``, under the heading of the audit's
    verdict for that part: a plan is certified and its "no shorter plan" certified
    by its unsat certificates or else confirmed;
    a counter-strategy over computed moves is certified and its refuted pairs
    confirmed."""
    if c.get("kind") == "plan" and c.get("shorter_evidence"):
        drop = ("statement_by", "reason", "shorter_evidence", "confirmed_by")
        plan = {k: v for k, v in c.items() if k not in drop} | {"claim": f"plan K={c['k']}"}
        shorter = {"id": c["id"], "claim": f"no plan with K < {c['k']}", "files": c["files"],
                   "statement_by": c.get("statement_by"), "reason": c.get("reason")}
        group = {"checked": 0, "two solvers": 1}.get(c["shorter_evidence"], 2)
        return [(0, plan), (group, shorter)]
    if c.get("kind") == "mission" and "refuted_pairs" in c:
        strategy = {k: v for k, v in c.items() if k != "reason"} | {
            "claim": "unrealizable: the counter-strategy against the recorded system moves",
            "files": [f for f in c["files"] if f != "refuted.json"]}
        pairs = {"id": c["id"], "claim": f"no other system move: {c['refuted_pairs']} refuted "
                                         "pair(s)", "files": ["refuted.json"],
                 "reason": c.get("reason")}
        return [(0, strategy), (1, pairs)]
    return [(next(i for i, (_, pick) in enumerate(GROUPS) if pick(c)), c)]


def readme_text(manifest_head: dict, results: dict) -> str:
    name = manifest_head["spec"]
    lines = [f'Certificate bundle for spec "{shown(name)}" '
             f'(rimmp-fm {shown(manifest_head["tool_version"])})',
             "",
             "Re-check everything (hashes, spec, plans, strategy, lemmas on two solvers):",
             "    rimmp-check audit THIS_DIRECTORY",
             "The lemma files also run on the solvers directly, e.g. `z3 lemmas/FILE.smt2`",
             "(pip's z3-solver installs `z3`; pip's cvc5 has no binary, so cvc5 runs as",
             "`python -m rimmp_fm.certify.braking._solve cvc5 lemmas/FILE.smt2 nl-cov=false`):",
             "two check-sat, the witness of the hypotheses (expect sat), then the negated",
             "conclusion (expect unsat).",
             ""]
    claims = manifest_head["claims"]
    parts = [p for c in claims for p in _parts(c)]
    for group, (title, _) in enumerate(GROUPS):
        mine = [c for g, c in parts if g == group]
        lines.append(title)
        lines += [row for c in mine for row in _item(c)] or ["  (none)"]
        lines.append("")
    lines += ["Braking invariant (DESIGN.md; seed Def. 7 with a = -B on override, Lemma 3):",
              f"  J = {INVARIANT}"]
    lines += [f"  {k} = {v}" for k, v in DEFINITIONS.items()]
    for row in results.get("robots", []):
        if row["status"] == "instantiated":
            p = row["params"]
            text = (f"  robot {row['robot']}: A = {p['A']}, B = {p['B']}, eps = {p['eps']}, "
                    f"V = {p['V']}, D_s = {p['Ds']}")
            top = row.get("at_top_speed")
            if top:
                text += f"; at v = {top['v']}: s(v) = {top['s(v)']}, S(v) = {top['S(v)']}"
            lines += wrap(text, 90, subsequent_indent="    ")
        else:
            lines.append(f"  robot {row['robot']}: not instantiated ({row['reason']})")
    lines.append("  lemmas (for all values: hypotheses -> conclusion):")
    for r in results["lemmas"]:
        lines.append(f"    {r['status']:<10} {r['file']}: {r['title']}")
    lines.append("  recorded, not machine-checked:")
    lines += [f"    {s['step']}" for s in results["recorded_steps"]]
    lines += ["",
              "Not covered: that the local planner (DWA) follows a tunnel (seed Lemma 2), the",
              "continuous dynamics beyond the recorded steps, and any claim listed above as",
              "claimed only.  timings.json holds wall-clock times and is not signed.", ""]
    return "\n".join(lines)


__all__ = ["readme_text"]
