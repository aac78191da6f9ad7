"""The unsat certificate checker of the trusted core: Farkas lemmas + RUP steps.

A certificate refutes one query of :mod:`.unsat_encode` (named by its sha256)
and is a JSON object (read by :mod:`.reader`: no floats, rationals "p/q")::

    {"format": "rimmp-fm unsat certificate", "version": 1,
     "query": "<sha256 of the core's query>",
     "atoms":  [[v, [[name, coef], ...], "<=" | "<", const], ...],
     "inputs": [[id, [lit, ...]], ...],
     "lemmas": [[id, [lit, ...], [multiplier, ...]], ...],
     "steps":  [[id, [lit, ...], [hint id, ...]], ...]}

Literals are DIMACS integers over the query's variables.  ``atoms`` gives the
linear constraint of every atom variable a lemma uses: a variable of the query
must carry exactly the query's atom; a variable above the query's count is a
*fresh* atom (a definitional extension: nothing but lemmas mentions it, and a
lemma is valid whatever a fresh atom means, so it cannot make a satisfiable
query unsat).  Every ``input`` must be one of the query's own clauses (as a
set of literals).  A ``lemma`` is a clause of atom literals with one
multiplier λ >= 0 per literal: negating each literal gives e_i <= c_i or
e_i < c_i, and Σ λ_i·e_i must cancel every variable while Σ λ_i·c_i < 0, or
= 0 with some λ_i > 0 on a strict one (Farkas: the negated literals have no
common real solution, so the clause holds in every model).  A ``step`` is a
clause implied by reverse unit propagation from its hints, in order: under the
negation of the step, each hinted clause must be unit (its one open literal is
then set) or conflicting (the step is proved).  The last step is the empty
clause.  Ids are unique and a hint names an earlier clause.  The work is
linear: each literal of the certificate is read once, and each hint costs the
length of its clause (counted against the limits first, :func:`count`).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from math import lcm
from typing import Any, Mapping

from .limits import LIMITS, AuditLimits, _Meter
from .reader import BadNumber, rational
from .unsat_cnf import Atom, Query, atom_key

FORMAT = "rimmp-fm unsat certificate"
VERSION = 1


@dataclass
class UnsatCheck:
    """The verdict on one certificate: ``ok``, or the first ``reason`` it fails;
    ``groups``: the query's groups whose clauses the refutation uses (why no plan)."""

    ok: bool
    reason: str = ""
    groups: list[str] = field(default_factory=list)


class _Reject(Exception):
    pass


def count(cert: Any) -> dict[str, int]:
    """Atoms, lemmas, steps, total literals and hint work of a certificate
    (zeros where its shape is wrong: :func:`check_unsat` says why)."""
    if not isinstance(cert, dict):
        return {"atoms": 0, "lemmas": 0, "steps": 0, "literals": 0, "work": 0}
    rows: dict[str, list[Any]] = {}
    for k in ("atoms", "inputs", "lemmas", "steps"):
        got = cert.get(k)
        rows[k] = got if isinstance(got, list) else []
    size: dict[Any, int] = {}
    lits = 0
    for k in ("inputs", "lemmas", "steps"):
        for row in rows[k]:
            if isinstance(row, list) and len(row) >= 2 and isinstance(row[1], list):
                lits += len(row[1])
                if isinstance(row[0], int) and not isinstance(row[0], bool):
                    size[row[0]] = len(row[1]) + 1
    work = 0
    for row in rows["steps"]:
        if isinstance(row, list) and len(row) >= 3 and isinstance(row[2], list):
            work += sum(size.get(h, 1) if isinstance(h, int) else 1 for h in row[2])
    return {"atoms": len(rows["atoms"]), "lemmas": len(rows["lemmas"]),
            "steps": len(rows["steps"]), "literals": lits, "work": work}


def check_size(cert: Any, file: str, limits: AuditLimits = LIMITS,
               usage: dict[str, int] | None = None) -> None:
    """Refuse (:class:`~.reader.BundleFormatError`) a certificate beyond the audit's
    limits, before anything of it is checked (``usage``: the largest counts seen)."""
    meter = _Meter(limits, usage)
    for key, n in count(cert).items():
        meter(f"unsat_{key}", file, f"unsat-certificate {key}", n)


def check_unsat(cert: Any, query: Query) -> UnsatCheck:
    """Whether ``cert`` refutes ``query`` (the core's own encoding); never raises."""
    try:
        groups = _Checker(query).run(cert)
    except _Reject as e:
        return UnsatCheck(False, str(e))
    except (BadNumber, TypeError, ValueError, KeyError, ZeroDivisionError) as e:
        return UnsatCheck(False, f"malformed certificate: {type(e).__name__}: {e}")
    return UnsatCheck(True, "", groups)


def _printed(x: Any, c: Fraction) -> bool:
    """Whether the JSON value ``x`` is ``c`` as the producer prints it (an integer,
    or the string "p/q" in lowest terms); anything else goes the slow way."""
    if type(x) is int:
        return c.denominator == 1 and x == c.numerator
    return type(x) is str and x == f"{c.numerator}/{c.denominator}"


def _prints(row: list[Any], atom: Atom) -> bool:
    """Whether the atom row [v, [[name, coef], ...], op, const] is exactly ``atom``."""
    pairs = row[1]
    if row[2] != ("<" if atom.strict else "<=") or len(pairs) != len(atom.coefs) \
            or not _printed(row[3], atom.const):
        return False
    for pair, (name, c) in zip(pairs, atom.coefs):
        if not (type(pair) is list and len(pair) == 2 and pair[0] == name
                and _printed(pair[1], c)):
            return False
    return True


def _int(x: Any, what: str) -> int:
    if isinstance(x, bool) or not isinstance(x, int):
        raise _Reject(f"{what} is not an integer: {x!r}")
    out: int = x
    return out


def _lits(x: Any, what: str) -> list[int]:
    if type(x) is list and all(type(v) is int for v in x):    # (the common case: as it is)
        if 0 in x:
            raise _Reject(f"{what}: 0 is not a literal")
        ints: list[int] = x
        return ints
    if not isinstance(x, list):
        raise _Reject(f"{what}: the literals are not a list")
    out = [_int(v, what) for v in x]
    if 0 in out:
        raise _Reject(f"{what}: 0 is not a literal")
    return out


class _Checker:
    def __init__(self, query: Query):
        self.q = query
        # where each clause is in the query: its index as built (each hit verified), or
        # the clauses' own positions (the last copy of each) when that index fails
        self.where = query.index
        self.own: dict[tuple[int, ...], int] | None = None
        self.atoms: dict[int, Atom] = {}
        self.cleared: dict[int, tuple[int, list[tuple[str, int]], int]] = {}
        self.clauses: dict[int, list[int]] = {}
        self.inputs: dict[int, int] = {}      # input id -> its clause's position in the query
        self.hints: dict[int, list[int]] = {}

    def run(self, cert: Any) -> list[str]:
        if not isinstance(cert, dict):
            raise _Reject("the certificate is not a JSON object")
        if cert.get("format") != FORMAT or cert.get("version") != VERSION:
            raise _Reject(f"not a '{FORMAT}' version {VERSION}")
        extra = set(cert) - {"format", "version", "query", "atoms", "inputs", "lemmas", "steps"}
        if extra:
            raise _Reject(f"unknown keys {sorted(extra)}")
        if cert.get("query") != self.q.digest:
            raise _Reject(f"it refutes query {str(cert.get('query'))[:16]}…, not this one "
                          f"({self.q.digest[:16]}…): another spec, K, goal or pair")
        for key in ("atoms", "inputs", "lemmas", "steps"):
            if not isinstance(cert.get(key), list):
                raise _Reject(f"'{key}' is not a list")
        for row in cert["atoms"]:
            self.atom(row)
        for row in cert["inputs"]:
            self.input(row)
        for row in cert["lemmas"]:
            self.lemma(row)
        if not cert["steps"]:
            raise _Reject("no steps: the empty clause is not derived")
        for row in cert["steps"]:
            self.step(row)
        if self.clauses[_int(cert["steps"][-1][0], "step id")]:
            raise _Reject("the last step is not the empty clause")
        return self.used(_int(cert["steps"][-1][0], "step id"))

    # ------------------------------------------------------------ atoms
    def atom(self, row: Any) -> None:
        if not (isinstance(row, list) and len(row) == 4 and isinstance(row[1], list)
                and row[2] in ("<=", "<")):
            raise _Reject(f"atom {row!r:.60}: expected [var, [[name, coef], ...], op, const]")
        v = _int(row[0], "atom variable")
        mine = self.q.atoms.get(v) if 0 < v <= self.q.nvars else None
        if mine is not None and v not in self.atoms and _prints(row, mine):
            self.atoms[v] = mine        # the query's atom, written as the producer prints it
            return
        coefs: dict[str, Fraction] = {}
        for pair in row[1]:
            if not (isinstance(pair, list) and len(pair) == 2 and isinstance(pair[0], str)) \
                    or pair[0] in coefs:
                raise _Reject(f"atom {v}: bad or repeated coefficient {pair!r:.60}")
            coefs[pair[0]] = rational(pair[1], f"atom {v} coefficient")
        got = atom_key(coefs, row[2] == "<", rational(row[3], f"atom {v} constant"))
        if isinstance(got, bool) or not got[1] or got[0].coefs != tuple(
                (n, c) for n, c in coefs.items()):
            raise _Reject(f"atom {v} is not in canonical form")
        if v <= 0 or v in self.atoms:
            raise _Reject(f"atom variable {v} is not positive or given twice")
        if v <= self.q.nvars and self.q.atoms.get(v) != got[0]:
            raise _Reject(f"atom {v} is not the query's atom for that variable "
                          f"({self.q.names.get(v, '?')})")
        self.atoms[v] = got[0]

    # ------------------------------------------------------------ clauses
    def new(self, raw: Any, lits: list[int], what: str) -> int:
        cid = _int(raw, f"{what} id")
        if cid in self.clauses:
            raise _Reject(f"{what} {cid}: the id is used twice")
        self.clauses[cid] = lits
        return cid

    def input(self, row: Any) -> None:
        if not (isinstance(row, list) and len(row) == 2):
            raise _Reject(f"input {row!r:.60}: expected [id, literals]")
        lits = _lits(row[1], f"input {row[0]}")
        i = self.find(lits)
        if i is None:
            raise _Reject(f"input {row[0]} {tuple(sorted(set(lits)))} is not a clause of the "
                          "core's query")
        self.inputs[self.new(row[0], lits, "input")] = i

    def find(self, lits: list[int]) -> int | None:
        """The position in the query of the clause that is the set ``lits``, or None."""
        clauses = self.q.clauses
        while True:
            key = tuple(lits)       # (a clause of the query is sorted and has no repeats)
            i = self.where.get(key)
            if i is None:
                key = tuple(sorted(set(lits)))
                i = self.where.get(key)
            if i is not None and i < len(clauses) and clauses[i] == key:
                return i
            if self.own is not None:
                return None
            self.where = self.own = {cl: j for j, cl in enumerate(clauses)}

    def lemma(self, row: Any) -> None:
        if not (isinstance(row, list) and len(row) == 3 and isinstance(row[2], list)):
            raise _Reject(f"lemma {row!r:.60}: expected [id, literals, multipliers]")
        what = f"lemma {row[0]}"
        lits = _lits(row[1], what)
        if len(row[2]) != len(lits):
            raise _Reject(f"{what}: {len(lits)} literals but {len(row[2])} multipliers")
        # Σ λ_i·e_i in integers: with atom i as (Σ n_ij·x_j ⋈ m_i) / D_i and λ_i = p_i/q_i,
        # L = lcm of the q_i·D_i, each term is p_i·(L / q_i·D_i) times n_ij and m_i: the
        # sums are exactly L times the rational ones (L > 0 keeps their signs)
        terms: list[tuple[int, int, int, list[tuple[str, int]], int]] = []
        big = 1
        strict = False
        for lit, m in zip(lits, row[2]):
            if type(m) is int:          # (most multipliers: no Fraction)
                p, q = m, 1
            else:
                lam = rational(m, f"{what} multiplier")
                p, q = lam.numerator, lam.denominator
            if p < 0:
                raise _Reject(f"{what}: multiplier {Fraction(p, q)} is negative")
            v = abs(lit)
            atom = self.atoms.get(v)
            if atom is None:
                raise _Reject(f"{what}: literal {lit} is not an atom of the certificate")
            if p == 0:
                continue
            d, coefs, const = self.integral(v, atom)
            q *= d
            if q != 1:
                big = lcm(big, q)
            terms.append((lit, p, q, coefs, const))
            # ¬(e <= c) is -e < -c, ¬(e < c) is -e <= -c; ¬¬(e ⋈ c) is e ⋈ c
            strict = strict or ((not atom.strict) if lit > 0 else atom.strict)
        total: dict[str, int] = {}
        bound = 0
        for lit, p, q, coefs, const in terms:
            f = p if q == big else p * (big // q)
            if lit > 0:
                f = -f
            for name, c in coefs:
                total[name] = total.get(name, 0) + f * c
            bound += f * const
        left = [n for n, c in total.items() if c != 0]
        if left:
            raise _Reject(f"{what}: the Farkas combination does not cancel {left[0]}")
        if not (bound < 0 or (bound == 0 and strict)):
            raise _Reject(f"{what}: the Farkas combination gives 0 <= {Fraction(bound, big)}"
                          f"{' (strict)' if strict else ''}, not a contradiction")
        self.new(row[0], lits, "lemma")

    def integral(self, v: int, atom: Atom) -> tuple[int, list[tuple[str, int]], int]:
        """Atom ``v`` as (D, [(name, D·coef), ...], D·const), D the least common
        denominator of its numbers (computed once per atom)."""
        got = self.cleared.get(v)
        if got is None:
            d = lcm(atom.const.denominator, *(c.denominator for _, c in atom.coefs))
            got = self.cleared[v] = (d, [(n, c.numerator * (d // c.denominator))
                                         for n, c in atom.coefs],
                                     atom.const.numerator * (d // atom.const.denominator))
        return got

    def step(self, row: Any) -> None:
        if not (isinstance(row, list) and len(row) == 3 and isinstance(row[2], list)):
            raise _Reject(f"step {row!r:.60}: expected [id, literals, hints]")
        what = f"step {row[0]}"
        lits = _lits(row[1], what)
        true: set[int] = set()        # the literals true under the step's negation
        for x in lits:
            if x in true:             # x and -x: a tautology, nothing to prove
                self.new(row[0], lits, "step")
                return
            true.add(-x)
        hints: list[int] = row[2]
        if not all(type(h) is int for h in hints):
            hints = [_int(h, f"{what} hint") for h in hints]
        last = len(hints) - 1
        clauses = self.clauses
        for i, h in enumerate(hints):
            clause = clauses.get(h)
            if clause is None:
                raise _Reject(f"{what}: hint {h} is not an earlier clause")
            unit = 0                  # the open literal (0: none yet)
            many = False
            for x in clause:
                if x in true:
                    raise _Reject(f"{what}: hint {h} is satisfied, neither unit nor conflicting")
                if -x in true:
                    continue
                if not unit:
                    unit = x
                elif x != unit:
                    many = True
            if not unit:
                if i != last:
                    raise _Reject(f"{what}: hint {h} conflicts before the last hint")
                self.hints[self.new(row[0], lits, "step")] = hints
                return
            if many:
                n = len({x for x in clause if -x not in true})
                raise _Reject(f"{what}: hint {h} has {n} open literals, not unit")
            true.add(unit)
        raise _Reject(f"{what}: the hints end without a conflict (a hint is missing)")

    def used(self, last: int) -> list[str]:
        """The groups of the input clauses the refutation reaches from ``last``."""
        seen, todo, groups = {last}, [last], set()
        while todo:
            c = todo.pop()
            if c in self.inputs:
                groups.add(self.q.groups[self.inputs[c]])
            for h in self.hints.get(c, ()):
                if h not in seen:
                    seen.add(h)
                    todo.append(h)
        order = {g: i for i, g in enumerate(dict.fromkeys(self.q.groups))}
        # "formulas": the Tseitin definitions a step makes early, not a spec line
        return sorted(groups - {"true", "formulas"}, key=lambda g: order.get(g, 0))


def why(result: UnsatCheck, origins: Mapping[str, Any]) -> list[str]:
    """The groups a refutation uses, each with its spec line (``file:line``)."""
    out = []
    for g in result.groups:
        pos = origins.get(g)
        out.append(f"{g} (line {pos.line})" if pos is not None and getattr(pos, "line", None)
                   else g)
    return out


__all__ = ["FORMAT", "VERSION", "UnsatCheck", "check_unsat", "check_size", "count", "why"]
