"""The size of the objective's automaton, counted before the strategy check needs it.

The strategy checker translates the mission objective (or its negation) with
Spot.  The formula's node count says little about that automaton: a 60-node
guarantee ``!(F a1 & ... & F a15)`` negates into 2^15 states, and Spot's
translation of it runs for minutes.  Spot's own state cap (``output_aborter``)
cannot be passed to ``ltl_to_tgba_fm`` from Python (the binding does not
accept the type), so the translation is counted in a forked child under a CPU
budget (``RLIMIT_CPU``) and a memory cap (``RLIMIT_AS``): the child reports the
automaton's states and edges, or dies at the budget.  Either way nothing is
left running, and the parent learns a number it can compare with its limit.
"""
from __future__ import annotations

import os
import signal
from dataclasses import dataclass



def checker_options(edges: int) -> tuple[str, ...]:
    """What the strategy checker asks Spot for, for an outcome graph of ``edges`` edges:
    any automaton by the cheapest translation, unless the graph is large enough for a
    smaller automaton to pay (the product is about |edges| x |automaton|).  Then still
    "any" acceptance: Spot's generalized Büchi translation can take 300x longer on a
    formula the "any" route translates at once (SYNTCOMP's ltl2dpa22: 10.8 s against
    0.03 s)."""
    return ("any", "low") if edges < 20_000 else ("any", "medium")


@dataclass(frozen=True)
class Translation:
    """What Spot's translation of one formula cost: its states and edges, or
    ``exhausted`` (the child hit the CPU budget or the memory cap)."""

    states: int = 0
    edges: int = 0
    exhausted: bool = False
    reason: str = ""


def _child(text: str, w: int, cpu_seconds: int, memory_bytes: int,
           options: tuple[str, ...]) -> None:
    import faulthandler
    import resource
    try:
        faulthandler.disable()      # Spot's std::bad_alloc at the memory cap aborts: no dump
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 2)
        resource.setrlimit(resource.RLIMIT_CPU, (cpu_seconds, cpu_seconds + 1))
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
        import spot
        aut = spot.translate(text, *options)
        os.write(w, f"{aut.num_states()} {aut.num_edges()}\n".encode())
    except BaseException as e:      # MemoryError, a Spot parse error: say so, then leave
        try:
            os.write(w, f"error {type(e).__name__}\n".encode())
        except OSError:
            pass
    finally:
        os._exit(0)


def translation_size(text: str, cpu_seconds: int = 5, memory_bytes: int = 1 << 30,
                     options: tuple[str, ...] = ("any", "low")) -> Translation:
    """States and edges of Spot's automaton for the LTL ``text`` (Spot syntax, translated
    with ``options``), built in a forked child limited to ``cpu_seconds`` of CPU and
    ``memory_bytes`` of memory."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:                                    # pragma: no cover - the child
        os.close(r)
        _child(text, w, cpu_seconds, memory_bytes, options)
    os.close(w)
    chunks = []
    try:
        while True:
            data = os.read(r, 4096)
            if not data:
                break
            chunks.append(data)
    finally:
        os.close(r)
        _, status = os.waitpid(pid, 0)
    out = b"".join(chunks).decode(errors="replace").split()
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        why = (f"{cpu_seconds} s of CPU" if sig in (signal.SIGXCPU, signal.SIGKILL)
               else f"{memory_bytes >> 20:,} MiB of memory" if sig in (signal.SIGABRT,
                                                                        signal.SIGSEGV)
               else f"its end by {signal.Signals(sig).name}")
        return Translation(exhausted=True, reason=why)
    if len(out) == 2 and out[0].isdigit() and out[1].isdigit():
        return Translation(int(out[0]), int(out[1]))
    if out[1:2] == ["MemoryError"]:
        return Translation(exhausted=True, reason=f"{memory_bytes >> 20:,} MiB of memory")
    return Translation(exhausted=True, reason=f"Spot's answer ({' '.join(out) or 'none'})")


__all__ = ["Translation", "translation_size", "checker_options"]
