"""``README.txt``: the bundle's claims for a human reader, grouped by evidence."""
from __future__ import annotations

from textwrap import wrap

from ..check.verdict import shown
from .obligations import DEFINITIONS, INVARIANT

GROUPS = [
    ("CERTIFIED: an independent checker re-verifies a witness in this bundle",
     lambda c: c.get("certified") is True),
    ("CONFIRMED BY TWO SOLVERS: no witness to re-check; two SMT solvers give the same answer",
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


def readme_text(manifest_head: dict, results: dict) -> str:
    name = manifest_head["spec"]
    lines = [f'Certificate bundle for spec "{shown(name)}" '
             f'(rimmp-fm {shown(manifest_head["tool_version"])})',
             "",
             "Re-check everything (hashes, spec, plans, strategy, lemmas on two solvers):",
             "    rimmp-check audit THIS_DIRECTORY",
             "The lemma files also run on the solvers directly, e.g. `z3 lemmas/FILE.smt2`",
             "or `cvc5 --incremental --nl-cov=false lemmas/FILE.smt2` (two check-sat: the",
             "witness of the hypotheses, expect sat; then the negated conclusion, expect unsat).",
             ""]
    claims = manifest_head["claims"]
    for title, pick in GROUPS:
        mine = [c for c in claims if pick(c)]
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
