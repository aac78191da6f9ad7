"""The sections of the report page, each a function of the gathered evidence.

Every verdict, statement and failure shown comes from the audit's JSON; every
explanation is derived from the re-loaded spec or written here; nothing is
copied from the bundle's README or claim sentences.
"""
from __future__ import annotations

from html import escape
from pathlib import Path
from typing import Any

from . import reruns as RR
from .collect import Evidence

SYMBOL = {"certified": "✔", "confirmed": "◐", "not re-checked": "○", "failed": "✘"}
STATUS_SYMBOL = {"passed": "✔", "failed": "✘", "malformed": "✘"}


def audit_status(ev: Evidence) -> tuple[str, str]:
    """(symbol, words) of the audit as a whole, as its summary line says it: an audit
    that passed with a part not re-checked (exit 3) is not shown as plainly passed."""
    status = str(ev.audit.get("status"))
    if status == "passed" and ev.exit_code == 3:
        return "○", "passed, but NOT FULLY CHECKED"
    return STATUS_SYMBOL.get(status, ""), status


def verdict_html(word: str) -> str:
    cls = word.replace(" ", "-")
    return (f'<span class="verdict v-{escape(cls)}" data-verdict="{escape(word)}">'
            f'<span class="sym" aria-hidden="true">{SYMBOL.get(word, "?")}</span> '
            f'{escape(word)}</span>')


def failure_text(f: dict) -> str:
    """A failure as the terminal prints it: ``FILE [CLAIM]: reason``."""
    about = f" [{f['claim']}]" if f.get("claim") else ""
    return f"{f['file']}{about}: {f['reason']}"


def spec_link(line: int | None, what: str = "") -> str:
    if not line:
        return ""
    return f'<a class="specref" href="#L{line}">line {line}{" " + escape(what) if what else ""}</a>'


def _line(x) -> int | None:
    pos = getattr(x, "pos", None)
    return getattr(pos, "line", None)


# ------------------------------------------------------------------ failures
def failures(ev: Evidence) -> str:
    fs = ev.audit.get("failures") or []
    if not fs:
        return ""
    rows = "".join(f'<tr class="failure"><td><code>{escape(f["file"])}</code></td>'
                   f'<td>{escape(f.get("claim") or "—")}</td><td>{escape(f["reason"])}</td></tr>'
                   for f in fs)
    term = "\n".join(f"  FAIL  {failure_text(f)}" for f in fs)
    return (f'<section id="failures" class="failures"><h2>✘ Failures ({len(fs)})</h2>'
            f'<p>The audit found {len(fs)} failure(s); every verdict below that rests on them is '
            f'<em>failed</em>. Status: <strong>{escape(ev.audit.get("status", ""))}</strong> '
            f'(exit {ev.exit_code}).</p><table><thead><tr><th>file</th><th>claim</th>'
            f'<th>reason</th></tr></thead><tbody>{rows}</tbody></table>'
            f'<details><summary>as the terminal prints them</summary><pre class="terminal">'
            f'{escape(term)}</pre></details></section>')


# ------------------------------------------------------------------ provenance
def provenance(ev: Evidence) -> str:
    a = ev.audit
    m = ev.manifest or {}
    rows = [("bundle", f"<code>{escape(str(ev.bundle))}</code>"),
            ("manifest sha256", f'<code class="sha">{escape(a.get("manifest_sha256") or "(none)")}'
                                '</code> — compare with the published one'),
            ("audit status", f'<strong>{" ".join(escape(x) for x in audit_status(ev))}'
                             f'</strong> (exit {ev.exit_code}); '
                             f'{ev.seconds:.1f} s wall'),
            ("audit options", escape(", ".join(ev.options.words()))),
            ("command line", f"<code>{escape(' '.join(ev.argv) or '(in-process)')}</code>"),
            ("date", escape(ev.date))]
    rows += [(f"{k} (this audit)", escape(v)) for k, v in ev.versions.items()]
    if m:
        rec = m.get("versions") or {}
        rows.append(("recorded by the bundle's run",
                     escape(f"rimmp-fm {m.get('tool_version')}; " + ", ".join(
                         f"{k} {v}" for k, v in rec.items()))
                     + " <em>(the manifest's word, for comparison)</em>"))
        opts = m.get("options") or {}
        rows.append(("bundle's run options",
                     escape(", ".join(f"{k}={v}" for k, v in opts.items()))))
    body = "".join(f"<tr><th>{k}</th><td>{v}</td></tr>" for k, v in rows)
    return (f'<section id="provenance"><h2>Provenance</h2><table class="kv">{body}</table>'
            f'{RR.table(ev)}</section>')


# ------------------------------------------------------------------ claims
def _typed_claims(ev: Evidence) -> dict[str, Any]:
    from ..check.claims import claim_from_json
    out = {}
    for d in (ev.manifest or {}).get("claims") or []:
        try:
            c = claim_from_json(d)
        except Exception:
            continue
        out[c.id] = c
    return out


def _rests_on(claim: str, statement: str, verdict: str, versions: dict) -> str:
    if verdict == "failed":
        return "nothing: see the failures"
    if verdict == "not re-checked":
        return "nothing re-checked by this audit: the bundle's recorded answer only"
    if verdict == "confirmed":
        return (f"z3 ({versions.get('z3', '?')}) and cvc5 ({versions.get('cvc5', '?')}) re-run "
                "now, both unsat (no witness; both read the same encoding)")
    if claim.startswith("problem"):
        return "the trusted core's plan checker (check/plan.py), exact rationals"
    if claim == "mission":
        return "the trusted core's strategy checker (check/strategy.py) and Spot's emptiness check"
    if claim.startswith("braking"):
        return "the trusted core's certificate checker (check/polycert.py), exact rationals"
    return "the trusted core"


def _bounds_and_lines(ev: Evidence, claim: str, statement: str, typed: dict
                      ) -> tuple[str, str]:
    spec = ev.spec
    if spec is None:
        return "—", ""
    c = typed.get(claim)
    opts = (ev.manifest or {}).get("options") or {}
    if claim.startswith("problem "):
        p = next((p for p in spec.problems if f"problem {p.name}" == claim), None)
        if p is None:
            return "—", ""
        bits = []
        upto = getattr(c, "unsat_upto", None) if c is not None else None
        if statement.startswith("no plan") and upto:
            bits.append(f"every K = 0..{upto - 1} re-run")
        elif c is not None and getattr(c, "k", None) is not None:
            bits.append(f"K = {c.k}")
        if p.horizon is not None:
            bits.append(f"horizon {p.horizon}")
        if c is not None:
            bits.append(f"K_max searched {c.k_max}")
        if opts.get("kmax") is not None:
            bits.append(f"--kmax {opts['kmax']}")
        lines = [spec_link(_line(p), "problem")]
        lines += [spec_link(_line(x), w) for x, w in ((p.init, "init"), (p.goal, "goal"))
                  if x is not None]
        lines += [spec_link(_line(r), "require") for r in p.require]
        return ", ".join(bits) or "—", " ".join(x for x in lines if x)
    if claim == "mission" and spec.mission is not None:
        m = spec.mission
        bound = (f"every computed move's plan K ≤ horizon {m.horizon}" if m.system is None
                 and m.horizon is not None else "declared moves (no plan length)")
        if statement.startswith("no other system move") and m.horizon is not None:
            bound = f"each refuted pair re-run for every K = 0..{m.horizon}"
        lines = [spec_link(_line(m), "mission")]
        lines += [spec_link(_line(x), w) for x, w in ((m.init, "init"), (m.assume, "assume"),
                                                      (m.guarantee, "guarantee"))
                  if x is not None]
        return bound, " ".join(x for x in lines if x)
    if claim.startswith("braking invariant (robot "):
        name = claim.removeprefix("braking invariant (robot ").rstrip(")")
        r = next((r for r in spec.robots if r.name == name), None)
        return "—", spec_link(_line(r), f"robot {name}") if r is not None else ""
    return "—", ""


def claims(ev: Evidence) -> str:
    vs = ev.audit.get("verdicts") or []
    typed = _typed_claims(ev)
    rows = []
    for i, v in enumerate(vs):
        bounds, lines = _bounds_and_lines(ev, v["claim"], v["statement"], typed)
        rests = _rests_on(v["claim"], v["statement"], v["verdict"], ev.versions)
        rows.append(f'<tr class="claim-row" data-claim="{escape(v["claim"])}" '
                    f'data-verdict="{escape(v["verdict"])}"><td>{escape(v["claim"])}</td>'
                    f'<td>{escape(v["statement"])}</td><td>{verdict_html(v["verdict"])}</td>'
                    f'<td>{escape(v.get("detail") or "")}</td>'
                    f'<td>{escape(rests)}{RR.cell(ev, v["claim"], v["statement"])}</td>'
                    f'<td>{escape(bounds)}</td><td>{lines}</td></tr>')
    if not rows:
        rows.append('<tr><td colspan="7">no claim was audited (see the failures)</td></tr>')
    key = " ".join(f"{verdict_html(w)}" for w in SYMBOL)
    return ('<section id="claims"><h2>Claims and verdicts</h2>'
            '<p class="key">Verdicts: certified — a witness re-checked by the trusted core; '
            'confirmed — an unsat claim re-run now on two solvers; not re-checked — no solver '
            f'run, or the solver budget ran out; failed. {key}</p>'
            '<table class="claims"><thead><tr><th>claim</th><th>statement</th><th>verdict</th>'
            '<th>audit detail</th><th>rests on</th><th>K bounds</th><th>spec lines</th></tr>'
            f'</thead><tbody>{"".join(rows)}</tbody></table>{_checked(ev)}</section>')


#: the marker of a note: a step skipped, a fall-back or the bundle's own record (never ✔)
NOTE_SYMBOL = "ℹ"


def _checked(ev: Evidence) -> str:
    items = ev.audit.get("checked") or []
    notes = ev.audit.get("notes") or []
    if not items and not notes:
        return ""
    return (f'<details class="checked"><summary>what the audit checked ({len(items)} items, '
            f'{len(notes)} notes, as it prints them)</summary><ul>'
            + "".join(f"<li>✔ {escape(str(c))}</li>" for c in items)
            + "".join(f'<li class="note">{NOTE_SYMBOL} note: {escape(str(c))}</li>'
                      for c in notes) + "</ul></details>")


# ------------------------------------------------------------------ the claim in words
def _fmt(f) -> str:
    from ..logic.printer import to_str
    try:
        return to_str(f)
    except Exception:
        return str(f)


def _num(x) -> str:
    from .mathtext import number
    return number(x)


def in_words(ev: Evidence) -> str:
    spec = ev.spec
    if spec is None:
        return ""
    out = ['<section id="words"><h2>What is claimed, in words</h2>']
    for p in spec.problems:
        bits = [f"robot {p.robot} using task {p.task}"]
        if p.init is not None:
            bits.append(f"from {_fmt(p.init.formula)}")
        if p.goal is not None:
            bits.append(f"reach {_fmt(p.goal.formula)}")
        if p.horizon is not None:
            bits.append(f"in at most {p.horizon} steps")
        if p.require:
            bits.append("while " + " and ".join(_fmt(r.formula) for r in p.require))
        out.append(f'<p><strong>problem {escape(p.name)}</strong> ({spec_link(_line(p))}): '
                   f'a plan for {escape(", ".join(bits))}: each step a straight segment inside '
                   'its tunnel, the robot disc clear of every obstacle.</p>')
    m = spec.mission
    if m is not None:
        assume = _fmt(m.assume.formula) if m.assume is not None else "true"
        guar = _fmt(m.guarantee.formula)
        init = _fmt(m.init.formula) if m.init is not None else "any state"
        how = (f"every system move is a task-and-motion plan of robot {m.robot} using task "
               f"{m.task} with at most {m.horizon} steps that starts and ends at the robot's "
               "start pose" if m.system is None else "the system moves are the declared "
               "guarded commands")
        env = (f"the environment's moves are robot {m.environment_robot}'s commands"
               if m.environment_robot else "the environment's moves are its declared commands")
        if ev.strategy is not None and isinstance(ev.strategy.get("nodes"), list):
            by_id = {n.get("id"): n for n in ev.strategy["nodes"] if isinstance(n, dict)}
            starts = [by_id[i].get("state") for i in ev.strategy.get("initial") or []
                      if i in by_id]
            init += " (the strategy's initial node(s): " + "; ".join(
                ", ".join(f"{k} = {v}" for k, v in (st or {}).items()) for st in starts) + ")"
        out.append(f'<p><strong>mission</strong> ({spec_link(_line(m))}): '
                   f'<code>{escape(assume)}</code> → <code>{escape(guar)}</code>, from the '
                   f'initial states <code>{escape(init)}</code>; {escape(how)}; {escape(env)}. '
                   '<em>Realizable</em> means: the system has a strategy such that every play '
                   'from an initial state satisfies assume → guarantee, whatever the environment '
                   'does (players alternate, the environment first); <em>unrealizable</em>: the '
                   'environment has a strategy against which every system play violates it.</p>')
    rows = []
    for r in spec.robots:
        acc = f"−B = {_num(r.accel[0])}, A = {_num(r.accel[1])}" if r.accel else "—"
        spd = f"{_num(r.speed[0])} .. {_num(r.speed[1])}" if r.speed else "—"
        st = (f"({', '.join(_num(x) for x in r.start)})" if r.start else "—")
        cells = [r.name, "controllable" if r.controllable else "environment",
                 _num(r.radius) if r.radius is not None else "—", acc, spd,
                 _num(r.turn) if r.turn is not None else "—",
                 _num(r.delay) if r.delay is not None else "—", st]
        rows.append("<tr>" + "".join(f"<td>{escape(c)}</td>" for c in cells)
                    + f"<td>{spec_link(_line(r))}</td></tr>")
    if rows:
        out.append('<table><caption>Robots</caption><thead><tr><th>robot</th><th>kind</th>'
                   '<th>radius r</th><th>accel</th><th>speed v</th><th>turn |ω|</th>'
                   '<th>delay ε</th><th>start (x, y, θ)</th><th>spec</th></tr></thead><tbody>'
                   + "".join(rows) + "</tbody></table>")
    out.append("</section>")
    return "".join(out)


def assumptions(ev: Evidence) -> str:
    spec = ev.spec
    if spec is None:
        return ""
    V = spec.moving_obstacle_speed
    items = [f"V = {_num(V)}: no unknown moving obstacle moves faster (<code>moving_obstacles "
             f"speed</code>)" if V is not None else
             "V = 0: the spec declares no <code>moving_obstacles</code>, so the braking "
             "argument assumes no moving obstacle",
             "each robot is a disc of its radius; the C-space margin is that radius",
             "static obstacles are convex polygons known exactly (those of the spec)",
             "a computed mission move starts and ends at the robot's start pose "
             "(return-to-start)" if spec.mission is not None and spec.mission.system is None
             else "computed moves: none (the mission's moves are declared)",
             "ε (delay) bounds the control period: the supervisor acts at least every ε seconds",
             "not covered: that the local planner (DWA) follows a tunnel, and the continuous "
             "dynamics beyond the recorded proof steps"]
    return ('<section id="assumptions"><h2>Assumptions</h2><ul>'
            + "".join(f"<li>{x}</li>" for x in items) + "</ul></section>")


# ------------------------------------------------------------------ trusted base
def rests_on(ev: Evidence) -> str:
    import fractions
    import platform

    from .. import check
    core = Path(check.__file__).resolve().parent
    files = sorted(core.glob("*.py"))
    lines = {p.name: len(p.read_text(encoding="utf-8").splitlines()) for p in files}
    rows = "".join(f"<tr><td><code>rimmp_fm/check/{n}</code></td><td>{k}</td></tr>"
                   for n, k in lines.items())
    total = sum(lines.values())
    v = ev.versions
    used = {x["verdict"] for x in ev.audit.get("verdicts") or []}
    from ..check.braking import RECORDED_STEPS
    steps = "".join(f"<li><strong>{escape(s['step'])}</strong>: {escape(s['text'])}</li>"
                    for s in RECORDED_STEPS)
    kyx = "lemmas/passive-safety.kyx"
    listed = kyx in ((ev.manifest or {}).get("files") or {})
    kyx_line = (f"<code>{kyx}</code> in the bundle states the whole argument for KeYmaera X to "
                "re-prove" if listed else
                "this bundle holds no <code>.kyx</code> (no controllable robot with "
                "parameters); <code>rimmp-check SPEC --kyx FILE</code> writes one")
    return ('<section id="rests-on"><h2>What this rests on</h2><ul>'
            f'<li>The trusted core <code>rimmp_fm/check/</code> ({len(files)} files, {total} '
            'lines), which imports no encoder and no solver: <details><summary>its files'
            f'</summary><table><thead><tr><th>file</th><th>lines</th></tr></thead><tbody>{rows}'
            '</tbody></table></details> and <code>rimmp_fm/certify/polyform.py</code>, which '
            'rewrites the lemmas into the polynomial goals the core checks.</li>'
            f'<li>Python ({escape(platform.python_version())}) and its exact rationals '
            f'<code>fractions.Fraction</code> (<code>{escape(fractions.__file__)}</code>): every '
            'plan, strategy and certificate check is exact.</li>'
            f'<li>Spot ({escape(v.get("Spot", "?"))}) for the strategy check: the emptiness of '
            'the outcome graph\'s product with a Büchi automaton of the (negated) objective.</li>'
            f'<li>z3 ({escape(v.get("z3", "?"))}) and cvc5 ({escape(v.get("cvc5", "?"))}) only '
            'for <em>confirmed</em> verdicts (unsat claims without a witness, and the lemmas\' '
            'second confirmation)' + ("" if "confirmed" in used else
                                      ": this audit confirmed nothing with them") + '.</li>'
            f'<li>The braking argument\'s non-arithmetic proof steps, <strong>recorded, not '
            f'machine-checked</strong>:<ol>{steps}</ol>{kyx_line}.</li></ul></section>')


# ------------------------------------------------------------------ the spec
def spec_source(ev: Evidence) -> str:
    if ev.spec_text is None:
        return ""
    rows = "".join(f'<span class="line" id="L{i}"><a class="ln" href="#L{i}">{i}</a>'
                   f'{escape(t)}\n</span>'
                   for i, t in enumerate(ev.spec_text.splitlines(), 1))
    return ('<section id="spec"><h2>The spec (the bundle\'s copy, re-loaded by the audit)</h2>'
            f'<pre class="spec">{rows}</pre></section>')


__all__ = ["failures", "provenance", "claims", "in_words", "assumptions", "rests_on",
           "spec_source", "verdict_html", "failure_text", "SYMBOL"]
