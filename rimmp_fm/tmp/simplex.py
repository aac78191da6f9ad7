"""An exact, incremental simplex over the rationals that explains its conflicts
with Farkas multipliers (the theory half of :mod:`.unsatcert`).

The general simplex of Dutertre and de Moura (CAV 2006): one slack per linear
form, bounds asserted on slacks (strict ones as δ-rationals c ± δ), Bland's
rule (it terminates), bounds undone by a trail.  A conflict is a row whose
basic variable cannot reach its bound: the bounds of that row, weighted by its
coefficients, are a Farkas combination; :meth:`Simplex.check` returns them as
(reason, multiplier) pairs, the reason being whatever the caller gave with the
bound (here: the asserted literal).  Nothing here is trusted: the core
re-checks every multiplier (:mod:`rimmp_fm.check.unsat`).
"""
from __future__ import annotations

from fractions import Fraction
from typing import Any, Sequence

Delta = tuple[Fraction, Fraction]          # c + k·δ, compared lexicographically
ZERO: Delta = (Fraction(0), Fraction(0))


def _add(a: Delta, b: Delta) -> Delta:
    return a[0] + b[0], a[1] + b[1]


def _mul(a: Delta, s: Fraction) -> Delta:
    return a[0] * s, a[1] * s


class Simplex:
    """Bounds on linear forms over real variables; ``check`` finds a point or a conflict."""

    def __init__(self) -> None:
        self.names: dict[str, int] = {}          # original variable -> index
        self.forms: dict[tuple, int] = {}         # linear form -> slack index
        self.rows: dict[int, dict[int, Fraction]] = {}   # basic -> {nonbasic: coef}
        self.beta: list[Delta] = []
        self.lo: list[tuple[Delta, Any] | None] = []
        self.hi: list[tuple[Delta, Any] | None] = []
        self.trail: list[tuple[int, bool, tuple[Delta, Any] | None]] = []
        self.dirty: set[int] = set()     # basic variables that may violate a bound

    def _new(self) -> int:
        self.beta.append(ZERO)
        self.lo.append(None)
        self.hi.append(None)
        return len(self.beta) - 1

    def slack(self, coefs: Sequence[tuple[str, Fraction]]) -> int:
        """The slack variable of the linear form Σ coef·name (made on first use)."""
        key = tuple(coefs)
        s = self.forms.get(key)
        if s is not None:
            return s
        if len(coefs) == 1 and coefs[0][1] == 1:
            # x itself: a bound on x needs no row (most atoms are x <= c: walls, boxes)
            x = self.names.get(coefs[0][0])
            if x is None:
                x = self.names[coefs[0][0]] = self._new()
            self.forms[key] = x
            return x
        row: dict[int, Fraction] = {}
        for name, c in coefs:
            x = self.names.get(name)
            if x is None:
                x = self.names[name] = self._new()
            # x may be basic already: substitute its row
            if x in self.rows:
                for y, d in self.rows[x].items():
                    row[y] = row.get(y, Fraction(0)) + c * d
            else:
                row[x] = row.get(x, Fraction(0)) + c
        s = self.forms[key] = self._new()
        self.rows[s] = {y: d for y, d in row.items() if d != 0}
        self.beta[s] = self._value(self.rows[s])
        return s

    def _value(self, row: dict[int, Fraction]) -> Delta:
        out = ZERO
        for y, d in row.items():
            out = _add(out, _mul(self.beta[y], d))
        return out

    def mark(self) -> int:
        return len(self.trail)

    def undo(self, mark: int) -> None:
        while len(self.trail) > mark:
            v, upper, old = self.trail.pop()
            (self.hi if upper else self.lo)[v] = old

    def bound(self, s: int, upper: bool, value: Delta, reason: Any) -> list[tuple[Any, Fraction]] | None:
        """Assert s <= value (``upper``) or s >= value; a conflict of two bounds at once."""
        mine, other = (self.hi, self.lo) if upper else (self.lo, self.hi)
        cur = mine[s]
        if cur is not None and (cur[0] <= value if upper else cur[0] >= value):
            return None
        self.trail.append((s, upper, cur))
        mine[s] = (value, reason)
        opp = other[s]
        if opp is not None and (value < opp[0] if upper else value > opp[0]):
            return [(reason, Fraction(1)), (opp[1], Fraction(1))]
        if s in self.rows:
            self.dirty.add(s)
        elif self.beta[s] > value if upper else self.beta[s] < value:
            self._update(s, value)
        return None

    def _update(self, x: int, value: Delta) -> None:
        delta = _add(value, _mul(self.beta[x], Fraction(-1)))
        for b, row in self.rows.items():
            a = row.get(x)
            if a is not None:
                self.beta[b] = _add(self.beta[b], _mul(delta, a))
                self.dirty.add(b)
        self.beta[x] = value

    def _pivot(self, b: int, x: int) -> None:
        row = self.rows.pop(b)
        a = row.pop(x)
        new = {y: -d / a for y, d in row.items()}
        new[b] = 1 / a
        for r, other in self.rows.items():
            c = other.pop(x, None)
            if c is None:
                continue
            for y, d in new.items():
                v = other.get(y, Fraction(0)) + c * d
                if v:
                    other[y] = v
                else:
                    other.pop(y, None)
        self.rows[x] = new

    def check(self) -> list[tuple[Any, Fraction]] | None:
        """None if the bounds are satisfiable, else the conflict's Farkas combination."""
        while True:
            # every basic variable outside ``dirty`` is within its bounds, so the
            # smallest violated one (Bland's rule) is among the dirty ones
            bad = None
            for b in sorted(self.dirty):
                lo, hi = self.lo[b], self.hi[b]
                if lo is not None and self.beta[b] < lo[0]:
                    bad = (b, True)
                    break
                if hi is not None and self.beta[b] > hi[0]:
                    bad = (b, False)
                    break
                self.dirty.discard(b)
            if bad is None:
                return None
            b, up = bad
            row = self.rows[b]
            enter = None
            for x in sorted(row):
                a = row[x]
                can_up = self.hi[x] is None or self.beta[x] < self.hi[x][0]
                can_down = self.lo[x] is None or self.beta[x] > self.lo[x][0]
                if (a > 0 and can_up or a < 0 and can_down) if up else \
                        (a > 0 and can_down or a < 0 and can_up):
                    enter = x
                    break
            if enter is None:
                return self._explain(b, up)
            target = self.lo[b][0] if up else self.hi[b][0]   # type: ignore[index]
            a = row[enter]
            theta = _mul(_add(target, _mul(self.beta[b], Fraction(-1))), 1 / a)
            self._update(enter, _add(self.beta[enter], theta))
            self._pivot(b, enter)
            self.dirty.discard(b)          # now non-basic, at its bound
            self.dirty.add(enter)

    def _explain(self, b: int, up: bool) -> list[tuple[Any, Fraction]]:
        """The row's bounds: b below its lower bound (``up``) or above its upper."""
        own = self.lo[b] if up else self.hi[b]
        out = [(own[1], Fraction(1))]                       # type: ignore[index]
        for x, a in self.rows[b].items():
            # b too low: every a>0 variable at its upper, a<0 at its lower (and vice versa)
            use_hi = (a > 0) == up
            bd = self.hi[x] if use_hi else self.lo[x]
            out.append((bd[1], abs(a)))                     # type: ignore[index]
        return out


__all__ = ["Simplex"]
