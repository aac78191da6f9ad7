"""Shared by the report tests: the committed bundles, their pages, a tampered copy."""
from __future__ import annotations

import re
import shutil
from html.parser import HTMLParser
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CERTS = ROOT / "certificates"
BUNDLES = sorted(p.name for p in CERTS.iterdir() if (p / "manifest.json").is_file())


def chain_strategy(n: int):
    """A game spec of ``n`` + 1 states and a strategy climbing it: (spec, strategy), with
    2 (n + 1) nodes, an env and a sys node per state, and 2 (n + 1) edges."""
    from rimmp_fm.bench.families import game
    from rimmp_fm.lang.load import load_spec
    nodes, edges = [], []
    for s in range(n + 1):
        nodes += [{"id": 2 * s, "turn": "env", "state": {"s": s}},
                  {"id": 2 * s + 1, "turn": "sys", "state": {"s": s}}]
        edges += [[2 * s, 2 * s + 1, "idle"], [2 * s + 1, 2 * min(s + 1, n), "climb"]]
    return load_spec(game(n).text), {"owner": "sys", "nodes": nodes, "edges": edges,
                                     "initial": [0]}


def page(bundle, **options):
    """(html, evidence) of ``bundle`` audited without solvers unless told otherwise."""
    from rimmp_fm.report import AuditOptions, build_report
    opts = AuditOptions(**{"use_solvers": False, **options})
    return build_report(bundle, options=opts, argv=["test"])


def tampered(tmp_path: Path, name: str = "zigzag") -> Path:
    """A copy of a committed bundle with one byte of a signed file changed."""
    dst = tmp_path / name
    shutil.copytree(CERTS / name, dst)
    spec = dst / "spec.rimmp"
    spec.write_bytes(spec.read_bytes().replace(b"horizon 20", b"horizon 21", 1))
    return dst


class Tags(HTMLParser):
    """Every start tag with its attributes, in document order."""

    def __init__(self, html: str):
        super().__init__()
        self.tags: list[tuple[str, dict]] = []
        self.feed(html)

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))

    def find(self, tag: str, **attrs) -> list[dict]:
        def has(a: dict) -> bool:
            for k, v in attrs.items():
                got = a.get(k.rstrip("_").replace("_", "-"))
                if got is None or (v is not True and v not in got.split()
                                   and v != got):
                    return False
            return True
        return [a for t, a in self.tags if t == tag and has(a)]


def sections(html: str) -> list[str]:
    return re.findall(r'<section id="([^"]+)"', html)
