"""The claims of a bundle, each with how much evidence stands behind it.

``evidence`` is one of
  ``checked``      an independent checker re-verifies a witness in the bundle
                   (a plan, a strategy): ``certified: true``;
  ``two solvers``  two SMT solvers answer the same (unsat) question — what an
                   unsat answer or a lemma can have: ``certified: false``,
                   ``confirmed_by`` names them;
  ``one solver``   one solver's word only;
  ``disputed``     the solvers disagree;
  ``none``         no answer (unknown, timeout).
No claim is stronger than its evidence: an UNSAT answer has no witness a
checker could re-check, so "no plan within K_max" is never ``certified``.
"""
from __future__ import annotations

PLAN_CHECK = ("the independent plan checker rimmp_fm.tmp.check.check_plan re-checks the plan "
              "from its JSON with exact rationals: waypoints in the shrunk workspace, segments "
              "in their tunnels, tunnels clear of every obstacle by the true radius, shared "
              "witnesses, actions' pre/eff and the frame rule, init, goal and every require")
UNSAT_REASON = ("an unsat answer carries no witness that a checker could re-check; both answers "
                "come from the same encoding (rimmp_fm.tmp.formulas), so an encoder error is not "
                "excluded")


def _answers(res) -> list[str]:
    return [h.status for h in res.horizons]


def _confirmation(claim: dict, primary: str, answers: list[str], confirm,
                  confirm_backend) -> dict:
    """Fill evidence / confirmed_by from a second solver's run (``confirm``: a PlanResult)."""
    claim["answers"] = {primary: answers}
    if confirm is None:
        claim.update(evidence="one solver", confirmed_by=[primary])
        return claim
    other = _answers(confirm)
    claim["answers"][confirm_backend] = other
    if other == ["unsat"] * len(answers):
        claim.update(evidence="two solvers", confirmed_by=[primary, confirm_backend],
                     statement_by=f"confirmed by {primary} and {confirm_backend}")
    elif "sat" in other:
        claim.update(evidence="disputed", confirmed_by=[primary],
                     reason=f"{confirm_backend} finds a plan at K = {confirm.k}; " + UNSAT_REASON)
    else:
        claim.update(evidence="one solver", confirmed_by=[primary],
                     note=f"{confirm_backend} did not decide every K: {', '.join(other)}")
    return claim


def problem_claims(name: str, res, confirm=None, confirm_backend: str | None = None) -> list[dict]:
    """Claims of one ``problem`` from its PlanResult (and a second solver's run)."""
    file = f"plans/{name}.json"
    base = {"id": f"problem {name}", "files": [file]}
    if res.status == "sat":
        out = [dict(base, kind="plan", claim=f"plan K={res.k}", k=res.k, certified=True,
                    evidence="checked", how=PLAN_CHECK)]
        if res.k and res.shortest:
            c = dict(base, id=f"problem {name} (shortest)", kind="no-shorter-plan",
                     claim=f"no plan with K < {res.k}", certified=False, reason=UNSAT_REASON)
            out.append(_confirmation(c, res.backend, _answers(res)[:-1], confirm,
                                     confirm_backend))
        return out
    if res.status == "unsat":
        c = dict(base, kind="no-plan", claim=f"no plan within K_max = {res.k_max}",
                 k_max=res.k_max, certified=False, reason=UNSAT_REASON)
        return [_confirmation(c, res.backend, _answers(res), confirm, confirm_backend)]
    return [dict(base, kind="unknown", claim=f"unknown within K_max = {res.k_max}",
                 certified=False, evidence="none", reason=res.reason or "unknown",
                 answers={res.backend: _answers(res)})]


def mission_claim(res, file: str | None) -> dict:
    """The claim of the mission from a SynthesisResult."""
    base = {"id": "mission", "files": [file] if file else []}
    computed = bool(res.arena.computed)
    moves = ("; every computed system move's plan is re-checked by check_plan from its source "
             "to its target state (the robot leaves and returns to its start pose)"
             if computed else "")
    how = ("the outcome graph is re-checked by rimmp_fm.mission.verify: alternating turns, "
           "initial states, every move a real one (guarded commands by brute force over all "
           "valuations), and the product with a Büchi automaton of the negated objective empty "
           "(Spot)" + moves)
    if res.status == "realizable":
        return dict(base, kind="realizable", claim="realizable", certified=True,
                    evidence="checked", how=how)
    if res.status == "unrealizable":
        c = dict(base, kind="unrealizable", claim="unrealizable", how=how.replace(
            "negated objective", "objective"))
        if not computed:
            return dict(c, certified=True, evidence="checked")
        refuted = len(getattr(res.arena, "refuted", ()) or ())
        return dict(c, certified=False, evidence="one solver",
                    reason=("the counter-strategy is checked, but that the system has no other "
                            f"moves rests on {refuted} ITMP unsat answer(s) and on the pruning "
                            "by the discrete relaxation, which no checker re-verifies"))
    return dict(base, kind="unknown", claim="unknown", certified=False, evidence="none",
                reason=res.explanation or "unknown")


def lemma_claims(results: dict) -> list[dict]:
    """One claim per lemma scope (universal, robot R…) from ``lemmas/results.json``."""
    out = []
    rows = results["lemmas"]
    for scope, status in results["scopes"].items():
        mine = [r for r in rows if r["scope"] == scope]
        solvers = list(dict.fromkeys(s for r in mine for s in r["answers"]))
        c = {"id": f"braking invariant ({scope})", "kind": "lemmas",
             "claim": ("the arithmetic proof obligations of the passive-safety invariant hold"
                       + (" for all A >= 0, B > 0, eps > 0, V >= 0, D_s >= 0"
                          if scope == "universal" else f" for the parameters of {scope}")),
             "certified": False, "status": status,
             "files": [r["file"] for r in mine] + ["lemmas/results.json"],
             "note": "the loop-invariant, differential-cut and dW steps are recorded, not "
                     "machine-checked"}
        if status == "discharged":
            c.update(evidence="two solvers", confirmed_by=solvers,
                     statement_by=f"confirmed by {' and '.join(solvers)}")
        else:
            bad = [f"{r['id']}: {r['status']} ({r['reason']})" for r in mine
                   if r["status"] != "discharged"]
            c.update(evidence="disputed" if status == "refuted" else "none",
                     reason="not discharged: " + "; ".join(bad))
        from .obligations import certificate_evidence   # exact polynomial certificates
        out.append(certificate_evidence(c, results, scope))
    for row in results.get("robots", []):
        if row["status"] != "instantiated":
            out.append({"id": f"braking invariant (robot {row['robot']})", "kind": "lemmas",
                        "claim": "not instantiated", "certified": False, "evidence": "none",
                        "status": "not instantiated", "reason": row["reason"], "files": []})
    return out


__all__ = ["problem_claims", "mission_claim", "lemma_claims", "PLAN_CHECK", "UNSAT_REASON"]
