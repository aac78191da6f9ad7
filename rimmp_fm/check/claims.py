"""The claims of a bundle as typed records: exactly one per ``problem``, one for
the mission, one per lemma set (DESIGN.md "Trust").

A record holds only the facts (a plan's K, the K_max searched, each
solver's answer per K, the game's answer, a lemma set's status); everything a
reader sees — the claim's sentence, ``certified``, the evidence, the
explanations — is *derived* from those facts by :meth:`to_json`.  The audit
parses each manifest claim with :func:`claim_from_json`, which rebuilds the
record and requires the manifest's JSON to be exactly ``record.to_json()``:
a claim cannot carry a ``certified`` flag, a sentence or a note that its
facts do not give, nor an unknown field.

Evidence, from strongest to weakest: ``checked`` (a witness in the bundle
that the trusted core re-checks: ``certified``), ``two solvers`` (two SMT
solvers answered the unsat question), ``one solver``, ``disputed`` (they
disagree), ``none`` (no answer).  An unsat answer alone has no witness: a "no
plan with K < n" is ``checked`` only through its unsat certificates (one per K,
re-checked by :mod:`.unsat_claims`); without them it is at most *confirmed* by
two solvers, and the claim says why it has none (:class:`NoCertificate`).
"""
from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Any, Mapping

from ..status import GameStatus, SolverStatus


class ClaimKind(enum.StrEnum):
    PLAN = "plan"                  # a problem with a plan
    NO_PLAN = "no-plan"            # a problem without a plan within K_max
    UNKNOWN = "unknown"            # a problem the solver did not decide
    MISSION = "mission"
    LEMMAS = "lemmas"


class Evidence(enum.StrEnum):
    CHECKED = "checked"
    TWO_SOLVERS = "two solvers"
    ONE_SOLVER = "one solver"
    DISPUTED = "disputed"
    NONE = "none"


class NoCertificate(enum.StrEnum):
    """Why a "no plan with K < n" carries no unsat certificates (it then rests on two
    solvers): the first K that got none, for one of these reasons."""

    NOT_FOUND = "not found"            # the producer gave no refutation within its budget
    SATISFIABLE = "satisfiable"        # the producer found the core's query satisfiable
    BEYOND_LIMITS = "beyond limits"    # the certificate would make the bundle malformed
    UNSUPPORTED = "unsupported"        # the core cannot encode the spec
    REJECTED = "rejected"              # the core rejected the producer's certificate


#: the words a claim uses for each :class:`NoCertificate`
NO_CERTIFICATE_TEXT = {
    NoCertificate.NOT_FOUND: "the certifying producer found no refutation within its budget",
    NoCertificate.SATISFIABLE: "the certifying producer found the trusted core's query "
                               "satisfiable",
    NoCertificate.BEYOND_LIMITS: "its certificate is beyond the audit's limits",
    NoCertificate.UNSUPPORTED: "the trusted core cannot encode this spec",
    NoCertificate.REJECTED: "the trusted core rejected the producer's certificate",
}


class LemmaStatus(enum.StrEnum):
    DISCHARGED = "discharged"
    NOT_CONFIRMED = "not confirmed"    # certified by the core; no solver was asked
    REFUTED = "refuted"
    UNKNOWN = "unknown"
    VACUOUS = "vacuous"
    NOT_INSTANTIATED = "not instantiated"


PLAN_CHECK = ("the trusted core's plan checker (rimmp_fm.check.plan) re-checks the plan from "
              "its JSON with exact rationals: waypoints in the shrunk workspace, segments in "
              "their tunnels, tunnels clear of every obstacle by the true radius, shared "
              "witnesses, actions' pre/eff and the frame rule, init, goal and every require; "
              "K is at most the problem's horizon")
UNSAT_REASON = ("an unsat answer carries no witness that a checker could re-check; the audit "
                "re-runs the query on two solvers, but both read the same encoding "
                "(rimmp_fm.tmp.formulas), so an encoder error is not excluded")
UNSAT_CERTIFIED = ("every K below the bound has an unsat certificate (Farkas lemmas and RUP "
                   "steps) that the trusted core (rimmp_fm.check.unsat) re-checks against its "
                   "own encoding of the spec (rimmp_fm.check.unsat_encode), not the encoder's")
STRATEGY_CHECK = ("the outcome graph is re-checked by the trusted core's strategy checker "
                  "(rimmp_fm.check.strategy): alternating turns, initial states, every move a "
                  "real one (guarded commands by enumeration under the frame rule), and the "
                  "product with a Büchi automaton of the {neg}objective empty (Spot)")
ROUNDS_CHECK = (", the objective read by rounds (one letter per environment move and "
                "system move: the state the system's move enters)")
MOVES_CHECK = ("; every computed system move's plan is re-checked by the plan checker from "
               "its source to its target state, with K at most the mission's horizon")
REFUTED_REASON = ("the counter-strategy is checked, but that the system has no other move "
                  "rests on the refuted pairs in refuted.json (ITMP unsat answers), which the "
                  "audit re-runs on two solvers: confirmed, never certified")
CERTIFICATE_CHECK = ("every lemma is re-derived from the spec by the trusted core and proved "
                     "there with exact rational arithmetic, no solver involved: its polynomial "
                     "certificate (.cert.json) re-checked by rimmp_fm.check.polycert, an "
                     "identity expanded, a custom margin decided by a Sturm sequence; the two "
                     "solvers' run is a second confirmation")
LEMMA_NOTE = ("the loop-invariant, differential-cut and dW steps are recorded, not "
              "machine-checked")
REFUTED_FILE = "refuted.json"


def _unsat_evidence(answers: Mapping[str, tuple[SolverStatus, ...]], upto: int
                    ) -> tuple[Evidence, list[str]]:
    """Evidence that every K < ``upto`` is unsat, from each backend's per-K answers."""
    full = [b for b, a in answers.items()
            if len(a) >= upto and all(x == SolverStatus.UNSAT for x in a[:upto])]
    if any(SolverStatus.SAT in a[:upto] for a in answers.values()):
        return Evidence.DISPUTED, full
    if len(full) >= 2:
        return Evidence.TWO_SOLVERS, full
    return (Evidence.ONE_SOLVER if full else Evidence.NONE), full


def _statuses(x: object, what: str) -> tuple[SolverStatus, ...]:
    if not isinstance(x, list):
        raise ValueError(f"{what} must be a list of answers")
    return tuple(SolverStatus(a) for a in x)


def _int(x: object, what: str, none: bool = False) -> int | None:
    if x is None and none:
        return None
    if type(x) is not int or x < 0:
        raise ValueError(f"{what} must be a non-negative integer, not {x!r}")
    return x


#: the solvers whose answers a claim may record (their names become claim text)
SOLVER_NAMES = ("z3", "cvc5", "yices")


def _solver(x: object, what: str) -> str:
    if x not in SOLVER_NAMES:
        raise ValueError(f"{what} {x!r} is not one of the known solvers "
                         f"({', '.join(SOLVER_NAMES)})")
    return str(x)


def _str(x: object, what: str) -> str:
    if not isinstance(x, str) or not x:
        raise ValueError(f"{what} must be a name")
    return x


@dataclass(frozen=True)
class ProblemClaim:
    """A ``problem``: a plan of length ``k`` (the shortest if ``shortest``), or no
    plan within ``k_max``, or undecided; ``answers``: each backend's per-K answers."""

    problem: str
    status: SolverStatus
    k: int | None
    k_max: int
    shortest: bool
    answers: tuple[tuple[str, tuple[SolverStatus, ...]], ...]
    unsat_certificates: tuple[str, ...] = ()     # one per K < unsat_upto (check/unsat_claims)
    #: without certificates: the first K that got none, and why (None: not said)
    no_certificate: tuple[int, NoCertificate] | None = None

    @property
    def id(self) -> str:
        return f"problem {self.problem}"

    @property
    def file(self) -> str:
        return f"plans/{self.problem}.json"

    @property
    def kind(self) -> ClaimKind:
        return {SolverStatus.SAT: ClaimKind.PLAN, SolverStatus.UNSAT: ClaimKind.NO_PLAN}.get(
            self.status, ClaimKind.UNKNOWN)

    @property
    def certified(self) -> bool:
        """A plan (the core re-checks it), or "no plan" with unsat certificates."""
        return self.status == SolverStatus.SAT or (self.status == SolverStatus.UNSAT
                                                   and bool(self.unsat_certificates))

    @property
    def unsat_upto(self) -> int | None:
        """The claim "no plan with K < n" this claim makes (n), if any."""
        if self.status == SolverStatus.UNSAT:
            return self.k_max + 1
        if self.status == SolverStatus.SAT and self.shortest and self.k:
            return self.k
        return None

    def unsat_evidence(self) -> tuple[Evidence, list[str]]:
        return _unsat_evidence(dict(self.answers), self.unsat_upto or 0)

    def to_json(self) -> dict[str, Any]:
        d: dict[str, Any] = {"id": self.id, "kind": str(self.kind), "problem": self.problem,
                             "files": [self.file]}
        if self.status == SolverStatus.SAT:
            text = f"plan K={self.k}"
            if self.unsat_upto:
                text += f"; no plan with K < {self.k}"
        elif self.status == SolverStatus.UNSAT:
            text = f"no plan within K_max = {self.k_max}"
        else:
            text = f"unknown within K_max = {self.k_max}"
        d.update(claim=text, k=self.k, k_max=self.k_max, shortest=self.shortest,
                 answers={b: [str(x) for x in a] for b, a in self.answers},
                 certified=self.certified)
        if self.status == SolverStatus.SAT:
            d.update(evidence=str(Evidence.CHECKED), how=PLAN_CHECK)
        if self.unsat_upto:
            self._unsat_part(d)
        if self.status == SolverStatus.UNKNOWN:
            d["evidence"] = str(Evidence.NONE)
        return d

    def _unsat_part(self, d: dict[str, Any]) -> None:
        """The "no plan with K < n" part: *certified* (its unsat certificates, which the
        trusted core re-checks: evidence ``checked``) or else at most *confirmed* by the
        solvers whose answers it records (``two solvers``), with why no certificate."""
        ev, full = self.unsat_evidence()
        key = "evidence" if self.status == SolverStatus.UNSAT else "shorter_evidence"
        confirmed = f"confirmed by {' and '.join(full)}" if ev == Evidence.TWO_SOLVERS else ""
        if self.unsat_certificates:
            if ev in (Evidence.TWO_SOLVERS, Evidence.DISPUTED):
                # a second solver did run (bundles made before the certificates came
                # first, or a solver's "sat" against them: exit code 3): said as then
                d[key] = str(ev)
                d["confirmed_by"] = full
            else:       # no second solver: the certificates are the evidence
                d[key] = str(Evidence.CHECKED)
            d["files"] = [self.file, *self.unsat_certificates]
            d["unsat_certificates"] = list(self.unsat_certificates)
            d["statement_by"] = "certified by unsat certificates" + (
                f"; {confirmed}" if confirmed else "")
            d["reason"] = UNSAT_CERTIFIED
            return
        d[key] = str(ev)
        d["confirmed_by"] = full
        if confirmed:
            d["statement_by"] = confirmed
        d["reason"] = UNSAT_REASON
        if self.no_certificate is not None:
            k, why = self.no_certificate
            d["no_certificate"] = {"k": k, "cause": str(why)}
            d["reason"] += (f"; not certified: no unsat certificate at K = {k}, "
                            f"{NO_CERTIFICATE_TEXT[why]}")

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> "ProblemClaim":
        answers = d.get("answers")
        if not isinstance(answers, dict):
            raise ValueError("'answers' must map each backend to its answers")
        certs = d.get("unsat_certificates", [])
        if not isinstance(certs, list):
            raise ValueError("'unsat_certificates' must be a list of files")
        missing = d.get("no_certificate")
        if missing is not None:
            if not isinstance(missing, dict) or set(missing) != {"k", "cause"}:
                raise ValueError("'no_certificate' must hold exactly k and cause")
            missing = (_int(missing["k"], "no_certificate k") or 0,
                       NoCertificate(str(missing["cause"])))
        status = {"plan": SolverStatus.SAT, "no-plan": SolverStatus.UNSAT,
                  "unknown": SolverStatus.UNKNOWN}[d["kind"]]
        c = cls(_str(d.get("problem"), "problem"), status,
                _int(d.get("k"), "k", none=status != SolverStatus.SAT),
                _int(d.get("k_max"), "k_max") or 0, d.get("shortest") is True,
                tuple((_solver(b, "backend"), _statuses(a, f"answers of {b}"))
                      for b, a in answers.items()),
                tuple(_str(f, "file") for f in certs), missing)
        c.check_answers()
        return c

    def check_answers(self) -> None:
        """The per-K answers have the shape an ITMP run gives (ValueError if not): the
        first backend's run is the claim's own (K = 0..k ending in sat, or every K up
        to k_max), a confirming run asks every K below the bound and stops only at a
        plan; nothing follows a sat."""
        if not self.answers:
            raise ValueError("a problem claim needs the answers of the run it reports")
        (_, own), *others = self.answers
        sat = SolverStatus.SAT
        for b, a in self.answers:
            if sat in a[:-1] or len(a) > self.k_max + 1:
                raise ValueError(f"the answers of {b} are not those of one ITMP run")
        if self.status == SolverStatus.SAT:
            if self.k is None or len(own) != self.k + 1 or own[-1] != sat:
                raise ValueError("the plan's own run must answer K = 0..k, ending in sat")
            if self.shortest and any(x != SolverStatus.UNSAT for x in own[:-1]):
                raise ValueError("'shortest' needs unsat at every K < k")
        elif len(own) != self.k_max + 1 or sat in own or (
                self.status == SolverStatus.UNSAT and any(x != SolverStatus.UNSAT for x in own)):
            raise ValueError("the claim's own run must answer every K up to k_max")
        upto = self.unsat_upto or 0
        if self.unsat_certificates and not upto:
            # nothing would check them, yet the claim would say "certified by unsat
            # certificates": only a "no plan with K < n" claim carries them
            raise ValueError("unsat certificates on a claim that says no 'no plan with K < n'")
        if self.no_certificate is not None and (self.unsat_certificates
                                                or self.no_certificate[0] >= upto):
            raise ValueError("'no_certificate' is for a 'no plan with K < n' without "
                             "certificates, at some K < n")
        for b, a in others:
            if (not a or a[-1] != sat) and len(a) != upto:
                raise ValueError(f"the confirming run of {b} must answer every K < {upto}")


@dataclass(frozen=True)
class MissionClaim:
    """The mission: realizable (a strategy), unrealizable (a counter-strategy; over
    computed moves also the refuted pairs) or unknown."""

    status: GameStatus
    computed: bool
    refuted: int = 0          # number of refuted pairs recorded (computed, unrealizable)
    rounds: bool = False      # the objective read by rounds ('reads rounds'; the key
    #                           "reads" is written only then, so other bundles keep theirs)

    id = "mission"
    kind = ClaimKind.MISSION

    @property
    def file(self) -> str | None:
        return {GameStatus.REALIZABLE: "strategy.json",
                GameStatus.UNREALIZABLE: "counter_strategy.json"}.get(self.status)

    @property
    def certified(self) -> bool:
        return self.status == GameStatus.REALIZABLE or (
            self.status == GameStatus.UNREALIZABLE and not self.computed)

    @property
    def rests_on_refuted(self) -> bool:
        return self.status == GameStatus.UNREALIZABLE and self.computed

    def to_json(self) -> dict[str, Any]:
        files = [self.file] if self.file else []
        if self.rests_on_refuted:
            files.append(REFUTED_FILE)
        d: dict[str, Any] = {"id": self.id, "kind": str(self.kind), "files": files,
                             "claim": str(self.status), "status": str(self.status),
                             "computed_moves": self.computed, "certified": self.certified}
        if self.rounds:
            d["reads"] = "rounds"
        if self.status == GameStatus.UNKNOWN:
            d["evidence"] = str(Evidence.NONE)
            return d
        how = STRATEGY_CHECK.format(neg="negated " if self.status == GameStatus.REALIZABLE
                                    else "") + (ROUNDS_CHECK if self.rounds else "") + \
            (MOVES_CHECK if self.computed else "")
        d.update(evidence=str(Evidence.CHECKED), how=how)
        if self.rests_on_refuted:
            d.update(refuted_pairs=self.refuted, reason=REFUTED_REASON)
        return d

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> "MissionClaim":
        status = GameStatus(str(d.get("status")))
        computed = d.get("computed_moves")
        if not isinstance(computed, bool):
            raise ValueError("'computed_moves' must be true or false")
        refuted = _int(d.get("refuted_pairs", 0), "refuted_pairs")
        reads = d.get("reads", "states")
        if reads not in ("states", "rounds"):
            raise ValueError("'reads' must be 'states' or 'rounds'")
        return cls(status, computed, refuted or 0, reads == "rounds")


@dataclass(frozen=True)
class LemmaClaim:
    """One lemma set (``universal`` or ``robot NAME``): its status from
    lemmas/results.json, its files and the solvers that discharged it.

    ``exact``: every lemma of the set has a polynomial certificate that the
    trusted core's checker (:mod:`rimmp_fm.check.polycert`) accepts — the set
    is then *certified*, and the solvers are a second confirmation.  A set
    refuted by an exact counterexample (an unsound custom supervisor margin)
    carries it in ``counterexample``."""

    scope: str
    status: LemmaStatus
    files: tuple[str, ...]
    solvers: tuple[str, ...] = ()
    reason: str = ""          # why a robot's set is not instantiated
    exact: bool = False
    refuted_by: str = ""      # the refuted lemma and the counterexample, in words
    counterexample: tuple[tuple[str, str], ...] = ()
    confirmed: str = ""       # the solvers' run: "now", "at release" or "not confirmed"

    kind = ClaimKind.LEMMAS

    @property
    def id(self) -> str:
        return f"braking invariant ({self.scope})"

    @property
    def certified(self) -> bool:
        """Checked by the trusted core: every lemma proved, or (``refuted_by``) a custom
        margin's lemma refuted by an exact counterexample and every other one proved."""
        return self.exact

    def to_json(self) -> dict[str, Any]:
        if self.status == LemmaStatus.NOT_INSTANTIATED:
            return {"id": self.id, "kind": str(self.kind), "scope": self.scope,
                    "claim": "not instantiated", "certified": False,
                    "evidence": str(Evidence.NONE), "status": str(self.status),
                    "reason": self.reason, "files": []}
        which = (" for all A >= 0, B > 0, eps > 0, V >= 0, D_s >= 0" if self.scope == "universal"
                 else f" for the parameters of {self.scope}")
        text = ("the arithmetic proof obligations of the passive-safety invariant hold" + which)
        if self.refuted_by:
            text = f"REFUTED: {self.refuted_by}"
        elif self.status == LemmaStatus.REFUTED:     # never printed as holding
            text = ("DISPUTED: a solver refutes a lemma" + which + " that no exact "
                    "counterexample confirms (see lemmas/results.json)")
        d: dict[str, Any] = {
            "id": self.id, "kind": str(self.kind), "scope": self.scope, "claim": text,
            "certified": self.certified, "status": str(self.status), "files": list(self.files),
            "note": LEMMA_NOTE, "solvers": list(self.solvers)}
        confirmed = self.status == LemmaStatus.DISCHARGED and len(self.solvers) >= 2
        when = f" {self.confirmed}" if self.confirmed in ("now", "at release") else ""
        d["confirmed"] = self.confirmed
        if self.certified and self.refuted_by:
            d.update(evidence=str(Evidence.CHECKED), how=CERTIFICATE_CHECK,
                     statement_by="refuted by an exact counterexample, re-checked by the "
                                  "trusted core")
        elif self.certified:
            d.update(evidence=str(Evidence.CHECKED), how=CERTIFICATE_CHECK,
                     confirmed_by=list(self.solvers),
                     statement_by="certified by the trusted core; "
                                  + (f"confirmed by {' and '.join(self.solvers)}{when}"
                                     if confirmed else "not confirmed by a solver"))
            if self.status == LemmaStatus.NOT_CONFIRMED:
                d["reason"] = ("no solver was run on these lemmas (rimmp-check SPEC "
                               "--confirm-lemmas runs z3 and cvc5)")
            elif self.status != LemmaStatus.DISCHARGED:
                d["reason"] = "not discharged by the solvers: see lemmas/results.json"
        elif confirmed:
            d.update(evidence=str(Evidence.TWO_SOLVERS),
                     statement_by=f"confirmed by {' and '.join(self.solvers)}{when}")
        else:
            d.update(evidence=str(Evidence.DISPUTED if self.status == LemmaStatus.REFUTED
                                  else Evidence.NONE),
                     reason="not discharged: see lemmas/results.json")
        if self.counterexample:
            d["counterexample"] = dict(self.counterexample)
        return d

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> "LemmaClaim":
        files, solvers = d.get("files", []), d.get("solvers", [])
        if not isinstance(files, list) or not isinstance(solvers, list):
            raise ValueError("'files' and 'solvers' must be lists")
        reason = d.get("reason", "") if d.get("status") == LemmaStatus.NOT_INSTANTIATED else ""
        cex = d.get("counterexample", {})
        if not isinstance(cex, dict) or not all(isinstance(v, str) for v in cex.values()):
            raise ValueError("'counterexample' must map each variable to a rational")
        text = d.get("claim", "")
        refuted_by = text.removeprefix("REFUTED: ") if isinstance(text, str) \
            and text.startswith("REFUTED: ") else ""
        return cls(_str(d.get("scope"), "scope"), LemmaStatus(str(d.get("status"))),
                   tuple(_str(f, "file") for f in files),
                   tuple(_solver(s, "solver") for s in solvers),
                   reason if isinstance(reason, str) else "",
                   exact=d.get("certified") is True, refuted_by=refuted_by,
                   counterexample=tuple(sorted(cex.items())),
                   confirmed=_confirmation(d))



#: the words a lemma claim's ``confirmed`` may hold, weakest first
CONFIRMATIONS = ("not confirmed", "at release", "now")


def _confirmation(d: Mapping[str, Any]) -> str:
    """A lemma claim's ``confirmed`` word: one of :data:`CONFIRMATIONS` (absent only
    from a scope that is not instantiated, whose JSON has no such key)."""
    if "confirmed" not in d:
        return ""
    x = d["confirmed"]
    if x not in CONFIRMATIONS:
        raise ValueError(f"'confirmed' must be one of {', '.join(CONFIRMATIONS)}")
    return str(x)


Claim = ProblemClaim | MissionClaim | LemmaClaim


def claim_from_json(d: Mapping[str, Any]) -> Claim:
    """The typed record of a manifest claim; ValueError if it is not exactly what
    its record gives (unknown kind, a missing or extra field, a rewritten text or
    a ``certified`` flag its facts do not allow)."""
    if not isinstance(d, Mapping):
        raise ValueError("a claim must be an object")
    kind = d.get("kind")
    try:
        if kind in ("plan", "no-plan", "unknown"):
            c: Claim = ProblemClaim.from_json(d)
        elif kind == "mission":
            c = MissionClaim.from_json(d)
        elif kind == "lemmas":
            c = LemmaClaim.from_json(d)
        else:
            raise ValueError(f"unknown kind {kind!r}")
    except (KeyError, TypeError) as e:
        raise ValueError(f"malformed claim: {e}") from None
    want = c.to_json()
    if dict(d) != want:
        diff = sorted(k for k in set(d) | set(want) if d.get(k) != want.get(k))
        raise ValueError(f"claim '{d.get('id')}' is not what its facts give (differs in: "
                         f"{', '.join(diff)})")
    return c


# ------------------------------------------------------------ from the pipeline's results
def _answers(res: Any) -> tuple[SolverStatus, ...]:
    return tuple(SolverStatus(h.status) for h in res.horizons)


def problem_claim(name: str, res: Any, confirm: Any = None, confirm_backend: str | None = None,
                  certificates: tuple[str, ...] = (),
                  no_certificate: tuple[int, NoCertificate] | None = None) -> ProblemClaim:
    """The claim of one ``problem`` from its PlanResult (and a second solver's run, the
    unsat certificates of its "no", or why it has none)."""
    answers = [(res.backend, _answers(res))]
    if confirm is not None and confirm_backend:
        answers.append((confirm_backend, _answers(confirm)))
    return ProblemClaim(name, SolverStatus(res.status), res.k, res.k_max,
                        bool(res.status == "sat" and res.shortest), tuple(answers),
                        tuple(certificates), None if certificates else no_certificate)


def mission_claim(res: Any) -> MissionClaim:
    status = GameStatus(res.status)
    computed = bool(res.arena.computed)
    refuted = len(getattr(res.arena, "refuted", ()) or ()) \
        if status == GameStatus.UNREALIZABLE and computed else 0
    return MissionClaim(status, computed, refuted, bool(getattr(res.arena, "rounds", False)))


def confirmation_of(rows: list[dict[str, Any]]) -> str:
    """The weakest confirmation of a scope's lemma rows: now, at release or not confirmed
    (a row without the word, or with another one, counts as not confirmed)."""
    seen = {r.get("confirmed", "not confirmed") for r in rows}
    if seen - set(CONFIRMATIONS):
        return CONFIRMATIONS[0]
    return next((level for level in CONFIRMATIONS if level in seen), CONFIRMATIONS[0])


def lemma_claims(results: dict[str, Any]) -> list[LemmaClaim]:
    """One claim per lemma scope (universal, robot R…) from ``lemmas/results.json``."""
    out = []
    rows = results["lemmas"]
    for scope, status in results["scopes"].items():
        mine = [r for r in rows if r["scope"] == scope]
        solvers = tuple(dict.fromkeys(s for r in mine for s in r["answers"]))
        certs = [r["certificate"] for r in mine if (r.get("certificate") or {}).get("file")]
        refuted = [r for r in mine if (r.get("certificate") or {}).get("status") == "refuted"]
        exact = (results.get("certificates") or {}).get("scopes", {}).get(scope) in (
            "certified", "refuted")
        out.append(LemmaClaim(
            scope, LemmaStatus(status),
            tuple(r["file"] for r in mine) + ("lemmas/results.json",)
            + tuple(c["file"] for c in certs),
            solvers if status == LemmaStatus.DISCHARGED else (),
            exact=exact,
            refuted_by=(f"{refuted[0]['title']}, {refuted[0]['reason']}" if refuted else ""),
            counterexample=tuple(sorted((refuted[0]["certificate"].get("counterexample")
                                         or {}).items())) if refuted else (),
            confirmed=confirmation_of(mine)))
    for row in results.get("robots", []):
        if row["status"] != "instantiated":
            out.append(LemmaClaim(f"robot {row['robot']}", LemmaStatus.NOT_INSTANTIATED, (),
                                  (), row["reason"]))
    return out


__all__ = ["ClaimKind", "Evidence", "LemmaStatus", "NoCertificate", "NO_CERTIFICATE_TEXT", "ProblemClaim", "MissionClaim", "LemmaClaim",
           "Claim", "claim_from_json", "problem_claim", "mission_claim", "lemma_claims",
           "confirmation_of", "CONFIRMATIONS",
           "PLAN_CHECK", "UNSAT_REASON", "REFUTED_FILE"]
