"""The report pages of the committed bundles, loaded in headless Chromium.

Skipped, naming why, where no Chromium binary exists (``.ci/run`` installs
Debian's ``chromium``; ``RIMMP_CHROMIUM`` names another binary).  The browser
is driven over the DevTools protocol on a pipe (:mod:`report_browser`): the
rendered DOM is queried, console errors, exceptions and network requests are
collected, and screenshots are taken.
"""
from __future__ import annotations

import io
import json

import pytest

from report_browser import Browser, find_chromium
from report_cases import BUNDLES, CERTS, chain_strategy, page, tampered

CHROMIUM = find_chromium()
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="no Chromium binary (chromium, chromium-browser, google-chrome) "
                             "on PATH: install it with `apt-get install chromium`, or set "
                             "RIMMP_CHROMIUM")


@pytest.fixture(scope="module")
def reports(tmp_path_factory):
    d = tmp_path_factory.mktemp("reports")
    out = {}
    for name in BUNDLES:
        html, ev = page(CERTS / name)
        path = d / f"{name}-report.html"
        path.write_text(html, encoding="utf-8")
        out[name] = (path, ev)
    return out


@pytest.fixture(scope="module")
def browser():
    b = Browser(CHROMIUM)
    try:
        b.open()
        yield b
    finally:
        b.close()


def _q(b, selector: str, expr: str = "e => e.length") -> object:
    return b.eval(f"({expr})(document.querySelectorAll({json.dumps(selector)}))")


@pytest.mark.parametrize("name", BUNDLES)
def test_every_claim_row_shows_the_audits_verdict(browser, reports, name):
    path, ev = reports[name]
    browser.load(path)
    rows = _q(browser, "tr.claim-row", "rs => Array.from(rs).map(r => [r.dataset.claim, "
                                       "r.querySelector('.verdict').textContent.trim()])")
    from rimmp_fm.report.sections import SYMBOL
    want = [[v["claim"], f"{SYMBOL[v['verdict']]} {v['verdict']}"]
            for v in ev.audit["verdicts"]]
    assert rows == want and want


@pytest.mark.parametrize("name", BUNDLES)
def test_the_page_has_no_console_error_and_requests_nothing(browser, reports, name):
    path, _ = reports[name]
    browser.load(path)
    browser.eval("document.getElementById('open-all').click()")   # the script runs
    assert browser.problems() == []
    assert browser.requests() == [path.resolve().as_uri()]


@pytest.mark.parametrize("name", BUNDLES)
def test_the_plans_are_rendered_one_path_per_segment_one_polygon_per_tunnel(browser, reports,
                                                                           name):
    path, ev = reports[name]
    browser.load(path)
    plans = [p for p in ev.plans.values()] + [p for _, _, p in ev.move_plans]
    svgs = _q(browser, "svg.plan", "ss => Array.from(ss).map(s => ["
                                   "s.querySelectorAll('path.segment').length, "
                                   "s.querySelectorAll('polygon.tunnel').length, "
                                   "s.querySelectorAll('circle.waypoint').length])")
    assert svgs == [[len(p.waypoints) - 1, len(p.tunnels), len(p.waypoints)] for p in plans]
    if name == "zigzag":
        # drawn, not just present: the segments have a length on the screen
        boxes = _q(browser, "svg.plan path.segment",
                   "ps => Array.from(ps).map(p => p.getBBox().width + p.getBBox().height)")
        assert boxes and all(b > 0 for b in boxes)


def test_a_move_of_the_strategy_opens_from_the_table(browser, reports):
    path, ev = reports["warehouse"]
    browser.load(path)
    assert _q(browser, "details.move[open]") == 0
    browser.eval("document.querySelector('a[href=\"#move-0\"]').click()")
    assert _q(browser, "details.move[open]") == 1
    h = browser.eval("document.querySelector('#move-0 svg.plan').getBoundingClientRect().height")
    assert h > 50


def test_the_strategy_table_search_filters_rows(browser, reports):
    path, _ = reports["warehouse"]
    browser.load(path)
    total = _q(browser, "#strategy-table tbody tr")
    browser.eval("(() => {const q = document.getElementById('strategy-search');"
                 "q.value = 'ship(o1'; q.dispatchEvent(new Event('input'));})()")
    shown = _q(browser, "#strategy-table tbody tr",
               "rs => Array.from(rs).filter(r => r.style.display !== 'none').length")
    assert 0 < shown < total


def _pixels(png: bytes):
    from PIL import Image
    img = Image.open(io.BytesIO(png)).convert("RGB")
    return img, img.getcolors(maxcolors=1 << 20) or []


@pytest.mark.parametrize("name", ["zigzag", "warehouse"])
def test_a_screenshot_is_not_blank_and_the_same_twice(browser, reports, name):
    path, _ = reports[name]
    shots = []
    for _ in range(2):
        browser.load(path)
        browser.eval("document.getElementById('plans') ? "
                     "document.getElementById('plans').scrollIntoView() : "
                     "document.getElementById('strategy').scrollIntoView()")
        shots.append(browser.screenshot())
    img, colors = _pixels(shots[0])
    assert img.size[0] > 600 and len(colors) > 20, "a blank or near-blank screenshot"
    dark = sum(n for n, (r, g, b) in colors if r + g + b < 200)
    assert dark > 0.002 * img.size[0] * img.size[1], "nothing drawn in black"
    assert _pixels(shots[1])[0].tobytes() == img.tobytes()


def test_a_tampered_bundles_page_opens_with_the_failure(browser, tmp_path):
    html, ev = page(tampered(tmp_path))
    path = tmp_path / "tampered.html"
    path.write_text(html, encoding="utf-8")
    browser.load(path)
    first = browser.eval("document.querySelector('main > section').id")
    assert first == "failures"
    text = browser.eval("document.querySelector('#failures').innerText")
    assert "spec.rimmp" in text and "sha256 differs from the manifest" in text
    assert browser.problems() == []


def test_the_harness_sees_console_errors_exceptions_and_requests(browser, tmp_path):
    bad = tmp_path / "bad.html"
    bad.write_text("<!DOCTYPE html><html><body><img src='http://127.0.0.1:9/x.png'>"
                   "<script>console.error('broken'); undefined_function();</script>"
                   "</body></html>", encoding="utf-8")
    browser.load(bad)
    problems = browser.problems()
    assert any("broken" in p for p in problems)
    assert any(p.startswith("exception") for p in problems)
    assert "http://127.0.0.1:9/x.png" in browser.requests()


@pytest.mark.parametrize("name", BUNDLES)
def test_the_page_fits_a_laptop_screen_without_sideways_scrolling(browser, reports, name):
    path, _ = reports[name]
    browser.send("Emulation.setDeviceMetricsOverride", {"width": 1024, "height": 700,
                                                        "deviceScaleFactor": 1,
                                                        "mobile": False})
    try:
        browser.load(path)
        assert browser.eval("document.documentElement.scrollWidth") <= 1024
    finally:
        browser.send("Emulation.clearDeviceMetricsOverride")


def test_printing_hides_the_controls_and_shows_folded_content(browser, reports):
    import base64
    path, _ = reports["warehouse"]
    browser.load(path)
    browser.send("Emulation.setEmulatedMedia", {"media": "print"})
    try:
        assert browser.eval("getComputedStyle(document.querySelector('nav')).display") == "none"
        h = browser.eval("document.querySelector('details.move svg.plan')"
                         ".getBoundingClientRect().height")
        assert h > 50, "a folded move's plan is printed"
    finally:
        browser.send("Emulation.setEmulatedMedia", {"media": ""})
    pdf = base64.b64decode(browser.send("Page.printToPDF", {})["data"])
    assert pdf.startswith(b"%PDF") and pdf.count(b"/Type /Page") > 3


def test_a_2002_node_strategy_opens_with_its_summary_and_a_working_search(browser, tmp_path):
    from rimmp_fm.report.collect import AuditOptions, Evidence
    from rimmp_fm.report.page import render
    n = 1000
    spec, strategy = chain_strategy(n)
    ev = Evidence(CERTS, {"status": "passed", "verdicts": [
        {"claim": "mission", "statement": "realizable: the strategy", "verdict": "certified",
         "detail": ""}], "failures": []}, 0, 0.0, AuditOptions(), [], "")
    ev.spec, ev.strategy = spec, strategy
    path = tmp_path / "big.html"
    path.write_text(render(ev), encoding="utf-8")
    browser.load(path)
    assert browser.problems() == []
    assert _q(browser, "svg.graph") == 0 and _q(browser, "p.summary") == 1
    assert _q(browser, "#strategy-table tbody tr") == n + 1
    browser.eval("(() => {const q = document.getElementById('strategy-search');"
                 "q.value = '1998'; q.dispatchEvent(new Event('input'));})()")
    assert browser.eval("document.getElementById('strategy-count').textContent") == \
        f"2 of {n + 1} rows"     # node 1998, and the row whose next node it is
