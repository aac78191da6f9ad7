"""check_nesting points where a last-operand-first depth-first search first goes too deep."""
from __future__ import annotations

import random

import pytest

from rimmp_fm.errors import SourcePos, SpecError
from rimmp_fm.lang.build_formula import MAX_NESTING, check_nesting
from rimmp_fm.logic import ast as A


def _reference(f) -> SourcePos | None:
    """The search check_nesting used to run: an explicit stack, last operand first."""
    stack = [(f, 1)]
    while stack:
        n, d = stack.pop()
        if d > MAX_NESTING:
            return n.pos
        stack.extend((c, d + 1) for c in A.children(n))
    return None


def _random_formula(rng: random.Random, depth: int, counter: list[int]) -> A.Formula:
    """A tree of height ``depth`` + 1: one operand as deep as it can be, the others
    shallow, and now and then a second deep one (a near-tie for the search)."""
    counter[0] += 1
    pos = SourcePos(1, counter[0])
    if depth == 0:
        return A.Prop("p", pos=pos)
    k = rng.choice((1, 2, 3))
    depths = [depth - 1] + [max(0, depth - 1 - rng.randrange(3)) if rng.random() < 0.02
                            else rng.randrange(min(depth, 4)) for _ in range(k - 1)]
    rng.shuffle(depths)
    kids = tuple(_random_formula(rng, d, counter) for d in depths)
    return A.Not(kids[0], pos=pos) if k == 1 else A.And(kids, pos=pos)


@pytest.mark.parametrize("seed", range(12))
def test_the_error_is_at_the_node_the_reference_search_finds(seed):
    rng = random.Random(seed)
    f = _random_formula(rng, MAX_NESTING + rng.choice((-1, 0, 1, 3)), [0])
    expected = _reference(f)
    if expected is None:
        check_nesting(f)
        return
    with pytest.raises(SpecError, match="nested too deeply") as info:
        check_nesting(f)
    assert (info.value.line, info.value.column) == (expected.line, expected.column)
