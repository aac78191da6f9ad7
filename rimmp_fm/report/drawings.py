"""The plan, strategy and lemma sections of the report page."""
from __future__ import annotations

from html import escape
from typing import Any

from . import graph as G
from .collect import Evidence
from .mathtext import lemma_statement, number, values
from .sections import verdict_html
from .svg import LEGEND, plan_svg


def _state(s: dict | None) -> str:
    return ", ".join(f"{k} = {v}" for k, v in (s or {}).items())


def _key(s: dict | None) -> tuple:
    return tuple(sorted((s or {}).items()))


def _steps(plan) -> str:
    rows = []
    for i, (x, y) in enumerate(plan.waypoints):
        act = plan.actions[i - 1] if 0 < i <= len(plan.actions) else "(start)"
        rows.append(f"<tr><td>{i}</td><td>{escape(act)}</td>"
                    f"<td>({number(x)}, {number(y)})</td></tr>")
    return ('<table class="steps"><thead><tr><th>step</th><th>action</th><th>waypoint (exact)'
            '</th></tr></thead><tbody>' + "".join(rows) + "</tbody></table>")


def _verdict_of(ev: Evidence, claim: str) -> str:
    vs = [v["verdict"] for v in ev.audit.get("verdicts") or [] if v["claim"] == claim]
    return " ".join(verdict_html(v) for v in vs) or "not audited"


def plans(ev: Evidence) -> str:
    spec = ev.spec
    if spec is None or not ev.plans:
        return ""
    out = ['<section id="plans"><h2>Plans</h2>', LEGEND]
    for p in spec.problems:
        plan = ev.plans.get(p.name)
        if plan is None:
            continue
        robot = next((r for r in spec.robots if r.name == p.robot), None)
        out.append(f'<figure class="plan-figure" data-problem="{escape(p.name)}">'
                   f'<figcaption>problem {escape(p.name)}: K = {len(plan.actions)} — audit: '
                   f'{_verdict_of(ev, "problem " + p.name)}</figcaption>'
                   + plan_svg(spec, plan, robot, f"plan of problem {p.name}", f"plan-{p.name}")
                   + f"<details><summary>its steps</summary>{_steps(plan)}</details></figure>")
    out.append("</section>")
    return "".join(out)


# ------------------------------------------------------------------ strategy
def strategy(ev: Evidence) -> str:
    doc, spec = ev.strategy, ev.spec
    if doc is None or spec is None or not isinstance(doc.get("nodes"), list) \
            or not isinstance(doc.get("edges"), list):
        return ""
    try:
        return _strategy(ev, doc, spec)
    except Exception as e:      # a malformed graph: the audit has said so; show why not drawn
        return (f'<section id="strategy"><h2>Strategy</h2><p>not drawn: '
                f'{escape(type(e).__name__)}: {escape(str(e))}</p></section>')


def _strategy(ev: Evidence, doc: dict, spec) -> str:
    owner = doc.get("owner")
    nodes = {n["id"]: n for n in doc["nodes"]}
    succ: dict[int, list[tuple[int, str]]] = {}
    for e in doc["edges"]:
        succ.setdefault(int(e[0]), []).append((int(e[1]), str(e[2]) if len(e) > 2 else ""))
    moves = {(_key(s), _key(t)): (i, p) for i, (s, t, p) in enumerate(ev.move_plans)}
    title = "Strategy of the system" if owner == "sys" else \
        "Counter-strategy of the environment"
    out = [f'<section id="strategy"><h2>{title}</h2>',
           f'<p>Audit: {_verdict_of(ev, "mission")}. {len(nodes)} nodes, {len(doc["edges"])} '
           f'edges, initial node(s) {", ".join(str(i) for i in doc.get("initial") or [])}; '
           '○ environment to move, □ system to move.</p>']
    prefix, cycle = G.lasso(doc) if owner == "env" else ([], [])
    lasso_edges: set[tuple[int, int]] = set()
    if cycle:
        path = prefix + cycle + [cycle[0]]
        lasso_edges = {(path[i], path[i + 1]) for i in range(len(path) - 1)}
        out.append('<p class="lasso">A losing lasso for the system (drawn thick and dashed; '
                   'every play of the checked counter-strategy violates the mission): '
                   + escape(" → ".join(str(n) for n in prefix)) + (" → " if prefix else "")
                   + "(" + escape(" → ".join(str(n) for n in cycle)) + ")<sup>ω</sup></p>")
    if len(nodes) <= G.MAX_DRAWN:
        out.append('<div class="scroll">' + G.graph_svg(doc, lasso_edges) + "</div>")
    else:
        turns = [n.get("turn") for n in nodes.values()]
        out.append(f'<p class="summary">The graph has {len(nodes)} nodes (above '
                   f'{G.MAX_DRAWN}), so it is not drawn: {turns.count("env")} environment '
                   f'nodes, {turns.count("sys")} system nodes, {len(doc["edges"])} edges, '
                   f'{len(ev.move_plans)} computed moves. Search the table below.</p>')
    # the table: one row per (state, environment move)
    rows = []
    for eid in sorted(nodes):
        e = nodes[eid]
        if e.get("turn") != "env":
            continue
        for sid, env_move in succ.get(eid, []):
            s = nodes.get(sid)
            for tid, sys_move in succ.get(sid, []):
                t = nodes.get(tid)
                mv = moves.get((_key(s.get("state")), _key(t.get("state")))) if s and t else None
                if mv is not None:
                    i, p = mv
                    acts = (f'<a href="#move-{i}">move {i}</a>: run ('
                            + escape(", ".join(p.actions)) + "), back at the start")
                else:
                    acts = "—"
                rows.append(f'<tr><td>{eid}</td><td>{escape(_state(e.get("state")))}</td>'
                            f'<td>{escape(env_move)}</td><td>{escape(sys_move)}</td>'
                            f'<td>{acts}</td><td>{tid}: '
                            f'{escape(_state(t.get("state") if t else None))}</td></tr>')
    out.append('<p><label>Search the table: <input type="search" id="strategy-search" '
               'placeholder="a state, a move or an action"></label> '
               '<span id="strategy-count"></span></p>')
    out.append('<table class="strategy" id="strategy-table"><thead><tr><th>node</th>'
               '<th>state</th><th>environment move</th><th>system move</th>'
               "<th>the move's plan</th><th>next node: state</th></tr></thead><tbody>"
               + "".join(rows) + "</tbody></table>")
    if ev.move_plans:
        robot = next((r for r in spec.robots if r.name == spec.mission.robot), None)
        out.append(f"<h3>Every computed move ({len(ev.move_plans)})</h3>" + LEGEND)
        for i, (s, t, p) in enumerate(ev.move_plans):
            out.append(f'<details class="move" id="move-{i}"><summary>move {i}: '
                       f'{escape(_state(s))} → {escape(_state(t))} (K = {len(p.actions)}: '
                       f'{escape(", ".join(p.actions))})</summary>'
                       + plan_svg(spec, p, robot, f"move {i}", f"move-{i}-svg")
                       + _steps(p) + "</details>")
    out.append("</section>")
    return "".join(out)


# ------------------------------------------------------------------ lemmas
def lemmas(ev: Evidence) -> str:
    spec = ev.spec
    if spec is None:
        return ""
    from ..certify.braking.obligations import cert_file, lemma_set
    try:
        entries, robots = lemma_set(spec)
    except Exception as e:
        return (f'<section id="lemmas"><h2>Braking lemmas</h2><p>not derived: '
                f'{escape(type(e).__name__)}: {escape(str(e))}</p></section>')
    results = {r.get("file"): r for r in (ev.results or {}).get("lemmas") or []
               if isinstance(r, dict)}
    out = ['<section id="lemmas"><h2>Braking lemmas</h2>'
           '<p>Each lemma as rimmp-fm derives it for this spec (not read from the bundle): '
           'for all values, hypotheses ⇒ conclusion. Its verdict is the audit\'s for its scope; '
           'the certificate (an identity m·p = Σ c·Π g·q² + Σ r·e checked exactly by '
           '<code>check/polycert.py</code>) is folded.</p>']
    rows = []
    for rel, lem in entries:
        claim = ("braking invariant (universal)" if lem.scope == "universal"
                 else f"braking invariant ({lem.scope})")
        cert = ev.certificates.get(cert_file(rel))
        cert_html = ("<details><summary>certificate</summary><pre class=\"cert\">"
                     + escape(_cert_text(cert, cert_file(rel))) + "</pre></details>") if cert is not None \
            else "no certificate in the bundle"
        row = results.get(rel) or {}
        margin = _margin_html(spec, lem, row) if lem.margin is not None else ""
        rows.append(f'<tr class="lemma-row" data-lemma="{escape(lem.id)}" '
                    f'data-scope="{escape(lem.scope)}"><td>{escape(lem.id)}</td>'
                    f'<td>{escape(lem.scope)}</td><td>{escape(lem.title)}{margin}</td>'
                    f'<td class="math">{lemma_statement(lem)}</td>'
                    f'<td>{_verdict_of(ev, claim)}</td><td>{cert_html}</td></tr>')
    out.append('<table class="lemmas"><thead><tr><th>lemma</th><th>scope</th><th>what</th>'
               '<th>statement</th><th>verdict (scope)</th><th>certificate</th></tr></thead>'
               "<tbody>" + "".join(rows) + "</tbody></table>")
    out.append(_typo())
    for r in robots:
        if r.get("status") != "instantiated":
            out.append(f"<p>robot {escape(r['robot'])}: not instantiated "
                       f"({escape(str(r.get('reason')))})</p>")
    out.append("</section>")
    return "".join(out)


def _margin_html(spec, lem, row: dict) -> str:
    """A custom margin, the status results.json records, and, for a refuted one, its
    counterexample evaluated now on the lemma derived from the spec."""
    out = (f'<br><span class="margin-row">custom supervisor margin M(v) = '
           f'<code>{escape(_margin_text(spec, lem))}</code>: recorded '
           f'<strong>{escape(str(row.get("status", "not recorded")))}</strong>')
    cex = (row.get("certificate") or {}).get("counterexample")
    if isinstance(cex, dict):
        from ..check.brakingterm import evaluate
        from ..check.reader import rational
        try:
            point = {k: rational(v) for k, v in cex.items()}
            hyps = all(bool(evaluate(h, point)) for _, h in lem.hypotheses)
            concl = bool(evaluate(lem.conclusion, point))
            out += (f"; counterexample {values(point)}: evaluated now, every hypothesis "
                    f"{'holds' if hyps else 'does NOT hold'} and the conclusion is "
                    f"{'true' if concl else 'false'}")
        except Exception as e:        # a counterexample that does not evaluate is shown so
            out += f"; its counterexample does not evaluate ({escape(str(e))})"
    return out + "</span>"


def _margin_text(spec, lem) -> str:
    from ..lang.margin import text
    r = next((r for r in spec.robots if f"robot {r.name}" == lem.scope), None)
    return text(r.margin) if r is not None and r.margin is not None else "?"


def _cert_text(doc: Any, file: str, limit: int = 4000) -> str:
    import json
    goals = doc.get("goals") if isinstance(doc, dict) else None
    terms = sum(len((g.get("proof") or {}).get("terms") or []) for g in goals or []
                if isinstance(g, dict))
    head = (f"{len(goals)} goal(s), {terms} product term(s) in all\n"
            if isinstance(goals, list) else "")
    s = json.dumps(doc, separators=(",", ":"), ensure_ascii=False)
    return head + (s if len(s) <= limit else s[:limit] + f" … ({len(s) - limit:,} more "
                   f"characters: the whole certificate is {file} in the bundle)")


def _typo() -> str:
    from ..certify.braking.certs import brake_with_A_counterexample
    from ..check.braking import false_brake_with_A
    from ..check.brakingterm import evaluate
    from .mathtext import term
    lem = false_brake_with_A()
    point = brake_with_A_counterexample()
    point = {k: v for k, v in point.items() if k in lem.variables}
    hyps = all(bool(evaluate(h, point)) for _, h in lem.hypotheses)
    concl = bool(evaluate(lem.conclusion, point))
    c = lem.conclusion
    sides = ""
    if len(c.args) == 2:
        lhs, rhs = (evaluate(a, point) for a in c.args)
        sides = (f" There {term(c.args[0])} = {number(lhs)} and {term(c.args[1])} = "
                 f"{number(rhs)}.")
    return ('<div class="typo" id="typo"><h3>✘ Refuted: the seed\'s typo, braking with −A</h3>'
            f'<p class="math">{lemma_statement(lem)}</p><p>is <strong>false</strong>: at '
            f'{values(point)} every hypothesis {"holds" if hyps else "does NOT hold"} and the '
            f'conclusion is {"true" if concl else "false"}.{sides} (Evaluated now, exactly.)</p>'
            '</div>')


__all__ = ["plans", "strategy", "lemmas"]
