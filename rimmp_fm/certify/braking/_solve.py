"""Run SMT-LIB2 scripts on one solver's own parser: ``python _solve.py SOLVER FILE… [OPT=VAL…]``.

A standalone script (it imports nothing from rimmp-fm, so a reviewer can run
it, or the solvers directly, on a bundle's ``lemmas/*.smt2``): z3 through
``Z3_eval_smtlib2_string`` command by command, cvc5 through its
``InputParser``.  The files are run one after the other in this one process,
each in a fresh solver context (a new ``z3.Context``, a new cvc5
``TermManager`` and ``Solver``: nothing carries over from one script to the
next), between the lines ``file: I`` and ``done: I`` (I: the file's index).
Every ``check-sat`` answer is printed at once as ``answer: sat|unsat|unknown``,
so a caller that kills a hung solver keeps the answers it already has and
knows which file hung; ``version: …`` first, ``error: …`` on failure (before
any ``file:`` line: for every file).
"""
from __future__ import annotations

import re
import sys


def _commands(text: str) -> list[str]:
    """The top-level s-expressions of ``text`` (comments, strings and |symbols| aware)."""
    out, depth, start, i, n = [], 0, None, 0, len(text)
    while i < n:
        c = text[i]
        if c == ";":
            while i < n and text[i] != "\n":
                i += 1
            continue
        if c in "\"|":
            j = text.find(c, i + 1)
            i = n if j < 0 else j + 1
            continue
        if c == "(":
            if depth == 0:
                start = i
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0 and start is not None:
                out.append(text[start:i + 1])
                start = None
        i += 1
    return out


def _say(line: str) -> None:
    sys.stdout.write(line.rstrip() + "\n")
    sys.stdout.flush()


def run_z3(text: str, options: dict) -> None:
    import z3
    _say(f"version: z3 {z3.get_version_string()}")
    ctx = z3.Context()
    for k, v in options.items():
        z3.Z3_eval_smtlib2_string(ctx.ref(), f"(set-option :{k} {v})")
    for cmd in _commands(text):
        out = z3.Z3_eval_smtlib2_string(ctx.ref(), cmd).strip()
        if cmd.startswith("(check-sat"):
            _say(f"answer: {out.split()[0] if out else 'unknown'}")
        elif out.startswith("(error"):
            _say(f"error: {out}")
            return


def run_cvc5(text: str, options: dict) -> None:
    import cvc5
    tm = cvc5.TermManager()
    solver = cvc5.Solver(tm)
    version = solver.getVersion()
    _say(f"version: cvc5 {version.decode() if isinstance(version, bytes) else version}")
    solver.setOption("incremental", "true")
    for k, v in options.items():
        solver.setOption(k, v)
    symbols = cvc5.SymbolManager(tm)
    parser = cvc5.InputParser(solver, symbols)
    parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, text, "lemma")
    while True:
        cmd = parser.nextCommand()
        if cmd.isNull():
            break
        out = cmd.invoke(solver, symbols).strip()
        if str(cmd).startswith("(check-sat"):
            _say(f"answer: {out.split()[0] if out else 'unknown'}")
        elif out.startswith("(error"):
            _say(f"error: {out}")
            return


RUNNERS = {"z3": run_z3, "cvc5": run_cvc5}


_OPTION = re.compile(r"[a-z][a-z0-9-]*=")


def main(argv: list[str]) -> int:
    files = [a for a in argv[1:] if not _OPTION.match(a)]
    if len(argv) < 2 or argv[0] not in RUNNERS or not files:
        _say(f"error: usage: _solve.py {{{','.join(RUNNERS)}}} FILE... [OPTION=VALUE ...]")
        return 2
    options = dict(o.split("=", 1) for o in argv[1:] if _OPTION.match(o))
    try:
        __import__(argv[0])
    except ImportError as e:
        _say(f"error: solver {argv[0]} is not installed ({e})")
        return 2
    code = 0
    for i, name in enumerate(files):
        _say(f"file: {i}")
        try:
            with open(name, encoding="utf-8") as f:
                text = f.read()
            RUNNERS[argv[0]](text, options)
        except Exception as e:  # a malformed script, a solver exception: reported, not raised
            _say(f"error: {type(e).__name__}: {e}")
            code = 1
        _say(f"done: {i}")
    return code


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
