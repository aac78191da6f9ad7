"""Clauses over atoms: the form of the trusted core's queries (:mod:`.unsat_encode`).

An :class:`Atom` is a canonical linear constraint Σ a_i·x_i <= c or < c (the
variables sorted by name, the first coefficient 1; :func:`atom_key`); a
:class:`Query` is DIMACS clauses, the atom behind each atom variable, and the
group (spec line) of every clause; :class:`Cnf` builds one with constant folding
and shared Tseitin gates; :func:`digest` is the sha256 a certificate names.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Mapping, Sequence


@dataclass(frozen=True)
class Atom:
    """The canonical linear constraint Σ coef·var <= const (< const if strict)."""

    coefs: tuple[tuple[str, Fraction], ...]
    strict: bool
    const: Fraction

    def text(self) -> str:
        lhs = " + ".join(f"{c}*{v}" for v, c in self.coefs)
        return f"{lhs} {'<' if self.strict else '<='} {self.const}"


@dataclass
class Query:
    """Clauses over integer variables (DIMACS literals), the atom behind each
    atom variable, a name for every variable and the group of every clause."""

    nvars: int
    clauses: list[tuple[int, ...]]
    atoms: dict[int, Atom]
    names: dict[int, str]
    groups: list[str]                   # clause i comes from groups[i]
    origins: dict[str, Any] = field(default_factory=dict)   # group -> SourcePos | None
    digest: str = ""
    # clause -> the position of its last copy in ``clauses``, as the clauses were made:
    # a hint the checker verifies (clauses[i] is the clause), never trusted alone
    index: dict[tuple[int, ...], int] = field(default_factory=dict)


def atom_key(coefs: Mapping[str, Fraction], strict: bool, const: Fraction
             ) -> tuple[Atom, bool] | bool:
    """The canonical atom of Σ coefs·x <= const (< if strict) and whether the
    constraint is that atom (True) or its negation (False); a constant
    constraint is its truth value (a bool, no atom)."""
    items = sorted((v, _frac(c)) for v, c in coefs.items() if c)
    if not items:
        return (0 < const) if strict else (0 <= const)
    lead = items[0][1]
    const = _frac(const)
    if abs(lead) != 1:      # (the common case |lead| = 1 needs no division)
        scale = 1 / abs(lead)
        items = [(v, c * scale) for v, c in items]
        const = const * scale
    if lead > 0:
        return Atom(tuple(items), strict, const), True
    # -e <= -c  is  e >= c  is  ¬(e < c);  -e < -c  is  ¬(e <= c)
    return Atom(tuple((v, -c) for v, c in items), not strict, -const), False


def atom_id(atom: Atom) -> tuple[Any, ...]:
    """The atom as integers and names, the key of its variable (ints hash fast,
    Fractions not)."""
    return (tuple((n, c.numerator, c.denominator) for n, c in atom.coefs), atom.strict,
            atom.const.numerator, atom.const.denominator)


def _frac(x: Any) -> Fraction:
    """``x`` as a Fraction (without a new one when it is one already: they are slow)."""
    return x if type(x) is Fraction else Fraction(x)


TRUE = 1   # variable 1 is true (unit clause 1): constants fold into it


class Cnf:
    """Clauses with constant folding and shared Tseitin gates; the printed clauses
    and atoms are hashed as they are made (:func:`digest`), and :meth:`fork` copies
    the whole state, so that one K's query can be finished on a copy while the
    steps it shares with the next K's are kept."""

    def __init__(self) -> None:
        self.n = 1
        self.clauses: list[tuple[int, ...]] = []
        self.groups: list[str] = []
        self.group = "true"
        self.names: dict[int, str] = {TRUE: "true"}
        self.by_name: dict[str, int] = {}
        self.atoms: dict[int, Atom] = {}
        self.by_atom: dict[tuple[Any, ...], int] = {}
        self.gates: dict[tuple[int, ...], int] = {}
        self.index: dict[tuple[int, ...], int] = {}     # clause -> its last position
        self.printed = hashlib.sha256()        # every clause, in order
        self.printed_atoms = hashlib.sha256()  # every atom, in order of its variable
        self._clause((TRUE,))

    def fork(self) -> "Cnf":
        """An independent copy (the dictionaries and lists copied, the hashes too)."""
        out = Cnf.__new__(Cnf)
        out.n, out.group = self.n, self.group
        out.clauses, out.groups = list(self.clauses), list(self.groups)
        out.names, out.by_name = dict(self.names), dict(self.by_name)
        out.atoms, out.by_atom, out.gates = dict(self.atoms), dict(self.by_atom), dict(self.gates)
        out.index = dict(self.index)
        out.printed, out.printed_atoms = self.printed.copy(), self.printed_atoms.copy()
        return out

    def _clause(self, out: tuple[int, ...]) -> None:
        self.index[out] = len(self.clauses)
        self.clauses.append(out)
        self.groups.append(self.group)
        self.printed.update(_line(out))

    def digest(self) -> str:
        """:func:`digest` of the query these clauses and atoms are (without re-printing)."""
        return _final(self.n, len(self.clauses), self.printed, self.printed_atoms)

    def fresh(self, name: str) -> int:
        self.n += 1
        self.names[self.n] = name
        return self.n

    def var(self, name: str) -> int:
        v = self.by_name.get(name)
        if v is None:
            v = self.by_name[name] = self.fresh(name)
        return v

    def add(self, lits: Sequence[int]) -> None:
        st = set(lits)
        if TRUE in st:
            return
        st.discard(-TRUE)
        for x in st:
            if -x in st:
                return
        self._clause(tuple(sorted(st)))

    def linear(self, coefs: Mapping[str, Fraction], strict: bool, const: Fraction) -> int:
        got = atom_key(coefs, strict, const)
        if isinstance(got, bool):
            return TRUE if got else -TRUE
        return self.literal(*got)

    def literal(self, atom: Atom, positive: bool, key: tuple[Any, ...] | None = None) -> int:
        """The literal of a canonical atom (``positive``) or of its negation (``key``:
        its :func:`atom_id`, when the caller has it already)."""
        if key is None:
            key = atom_id(atom)
        v = self.by_atom.get(key)
        if v is None:
            text = atom.text()
            v = self.by_atom[key] = self.fresh(text)
            self.atoms[v] = atom
            self.printed_atoms.update(f"a {v} {text}\n".encode())
        return v if positive else -v

    def and_(self, lits: Sequence[int]) -> int:
        st = set(lits)
        st.discard(TRUE)
        if -TRUE in st:
            return -TRUE
        for x in st:
            if -x in st:
                return -TRUE
        s = sorted(st)
        if not s:
            return TRUE
        if len(s) == 1:
            return s[0]
        key = tuple(s)
        g = self.gates.get(key)
        if g is None:
            g = self.gates[key] = self.fresh("and")
            # what add() would make of them: g is new and above every |x|, so (-g, x) is
            # sorted, and no clause has a constant or a literal and its negation
            for x in s:
                self._clause((-g, x))
            self._clause(tuple(sorted([g] + [-x for x in s])))
        return g

    def or_(self, lits: Sequence[int]) -> int:
        return -self.and_([-x for x in lits])

    def iff(self, a: int, b: int) -> int:
        return self.and_([self.or_([-a, b]), self.or_([a, -b])])

    def exactly_one(self, lits: Sequence[int]) -> None:
        self.add(lits)
        for i in range(len(lits)):
            for j in range(i + 1, len(lits)):
                self.add((-lits[i], -lits[j]))


_LINE: dict[int, bytes] = {}       # clause length -> b"%d %d ... 0\n" (one per length)


def _line(cl: tuple[int, ...]) -> bytes:
    """The clause printed as DIMACS: its literals and 0, space-separated, one line."""
    fmt = _LINE.get(len(cl))
    if fmt is None:
        fmt = _LINE[len(cl)] = b"%d " * len(cl) + b"0\n"
    return fmt % cl


def _final(nvars: int, nclauses: int, clauses: Any, atoms: Any) -> str:
    h = hashlib.sha256(f"p cnf {nvars} {nclauses}\n".encode())
    h.update(f"{clauses.hexdigest()}\n{atoms.hexdigest()}\n".encode())
    return h.hexdigest()


def digest(q: Query) -> str:
    """The sha256 naming a query: of its header ``p cnf <vars> <clauses>``, the
    sha256 of its printed clauses in order and the sha256 of its printed atoms
    (``a <var> <atom>``) in order of their variables."""
    clauses, atoms = hashlib.sha256(), hashlib.sha256()
    for cl in q.clauses:
        clauses.update(_line(cl))
    for v in sorted(q.atoms):
        atoms.update(f"a {v} {q.atoms[v].text()}\n".encode())
    return _final(q.nvars, len(q.clauses), clauses, atoms)


__all__ = ["Atom", "Query", "Cnf", "TRUE", "atom_id", "atom_key", "digest"]
