"""The report page: one self-contained HTML file (inline CSS and SVG, a small
inline script for folding and search; no network, no CDN)."""
from __future__ import annotations

from html import escape

from . import drawings as D
from . import sections as S
from .collect import Evidence

CSS = """
:root{--fg:#111;--bg:#fff;--muted:#555;--line:#bbb;--ok:#0a6b2b;--bad:#a40000;--warn:#7a5a00}
*{box-sizing:border-box}
body{font:15px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;
 color:var(--fg);background:var(--bg);margin:0 auto;max-width:1200px;padding:0 16px 48px}
header{border-bottom:2px solid var(--fg);padding:12px 0;margin-bottom:8px}
header h1{font-size:1.5em;margin:0}
nav a{margin-right:12px}
h2{border-bottom:1px solid var(--line);padding-bottom:2px;margin-top:28px}
table{border-collapse:collapse;margin:8px 0;width:100%}
th,td{border:1px solid var(--line);padding:3px 6px;text-align:left;vertical-align:top}
thead th{background:#eee}
table.kv th{width:16em;background:#f6f6f6}
code,pre{font-family:"DejaVu Sans Mono",Menlo,Consolas,monospace;font-size:.9em}
code.sha{word-break:break-all}
pre{overflow-x:auto;background:#f7f7f7;border:1px solid var(--line);padding:6px}
pre.cert{max-height:24em;overflow:auto;white-space:pre-wrap;word-break:break-all}
.verdict{font-weight:600;white-space:nowrap}
.v-certified{color:var(--ok)} .v-confirmed{color:#174ea6}
.v-not-re-checked{color:var(--warn)} .v-failed{color:var(--bad)}
.failures{border:3px solid var(--bad);padding:4px 12px;margin-top:12px}
.failures h2{color:var(--bad);border:0}
.specref{white-space:nowrap;margin-right:6px}
pre.spec{counter-reset:none;line-height:1.35}
pre.spec .line{display:block}
pre.spec .ln{display:inline-block;width:3.2em;color:var(--muted);text-decoration:none;
 user-select:none}
pre.spec .line:target{background:#ffef99;outline:2px solid #000}
svg{max-width:100%;height:auto;background:#fff}
.scroll{overflow:auto;max-height:80vh;border:1px solid var(--line)}
.scroll svg{max-width:none}
svg .workspace{fill:#fff;stroke:#000;stroke-width:2}
svg .margin{fill:none;stroke:#bbb;stroke-opacity:.55}
svg .cobstacle{fill:#999;stroke:#999;stroke-linejoin:round;fill-opacity:.35;stroke-opacity:.35}
svg .obstacle{fill:#555;stroke:#000;stroke-width:1}
svg .region{fill:none;stroke:#000;stroke-width:1.5;stroke-dasharray:6 3}
svg .tunnel{fill:#4a7fd6;fill-opacity:.07;stroke:#2a5fb6;stroke-width:1;stroke-dasharray:1 3}
svg .segment{stroke:#000;stroke-width:2.2;fill:none}
svg .waypoint{fill:#fff;stroke:#000;stroke-width:1.5}
svg .robot{fill:none;stroke:#000;stroke-width:1;stroke-dasharray:2 2}
svg text{font:11px system-ui,"DejaVu Sans",sans-serif}
svg .label{text-anchor:middle;font-weight:600}
svg .obstacle-label{fill:#fff}
svg .step{font-size:10px;paint-order:stroke;stroke:#fff;stroke-width:3px}
svg .edge{stroke:#333;fill:none;stroke-width:1.2}
svg .edge.lasso{stroke:#000;stroke-width:3;stroke-dasharray:7 3}
svg .elabel{font-size:9.5px;text-anchor:middle;paint-order:stroke;stroke:#fff;stroke-width:3px}
svg .node{fill:#fff;stroke:#000;stroke-width:1.5}
svg .node.initial{stroke-width:3.5}
svg .nlabel{text-anchor:middle;font-size:10px}
.legend .k{display:inline-block;margin-right:12px;white-space:nowrap}
.legend svg{vertical-align:middle}
td.math,p.math{font-family:"DejaVu Serif",Georgia,serif}
.hyp{white-space:normal}
table.lemmas td.math{min-width:18em;word-break:break-word}
table.lemmas td:nth-child(3){min-width:8em}
.typo{border:2px dashed var(--bad);padding:4px 12px}
details>summary{cursor:pointer}
figure{margin:12px 0}
#tools{float:right;margin-top:14px}
@media (max-width:800px){table.claims td:nth-child(5),table.claims th:nth-child(5){display:none}}
@media print{
 body{max-width:none;font-size:10.5pt}
 nav,#tools,input{display:none}
 .scroll{max-height:none;overflow:visible}
 section{break-inside:auto} figure,tr{break-inside:avoid}
 a{color:inherit;text-decoration:none}
 details::details-content{content-visibility:visible;display:block}
 details>summary{list-style:none}
}
"""

SCRIPT = """
(function(){
 var q=document.getElementById('strategy-search');
 var count=document.getElementById('strategy-count');
 if(q){q.addEventListener('input',function(){
   var t=q.value.toLowerCase(),n=0;
   var rows=document.querySelectorAll('#strategy-table tbody tr');
   for(var i=0;i<rows.length;i++){var on=!t||rows[i].textContent.toLowerCase().indexOf(t)>=0;
     rows[i].style.display=on?'':'none';if(on)n++;}
   count.textContent=t?(n+' of '+rows.length+' rows'):'';});}
 function all(open){var d=document.querySelectorAll('details');
   for(var i=0;i<d.length;i++)d[i].open=open;}
 var o=document.getElementById('open-all'),c=document.getElementById('close-all');
 if(o)o.addEventListener('click',function(){all(true);});
 if(c)c.addEventListener('click',function(){all(false);});
 window.addEventListener('beforeprint',function(){all(true);});
 document.addEventListener('click',function(e){
   var a=e.target.closest&&e.target.closest('a[href^="#move-"]');
   if(a){var d=document.getElementById(a.getAttribute('href').slice(1));if(d)d.open=true;}});
})();
"""


def render(ev: Evidence) -> str:
    """The whole page as one string."""
    name = (ev.manifest or {}).get("spec") or ev.bundle.name
    symbol, status = S.audit_status(ev)
    parts = [S.failures(ev), S.provenance(ev), S.claims(ev), S.in_words(ev), D.plans(ev),
             D.strategy(ev), D.lemmas(ev), S.rests_on(ev), S.assumptions(ev), S.spec_source(ev)]
    if ev.unreadable:
        parts.insert(2, '<section id="unreadable"><h2>Not shown</h2><ul>' + "".join(
            f"<li>{escape(u)}</li>" for u in ev.unreadable) + "</ul></section>")
    nav = " ".join(f'<a href="#{i}">{t}</a>' for i, t in (
        ("failures", "failures"), ("provenance", "provenance"), ("claims", "claims"),
        ("words", "in words"), ("plans", "plans"), ("strategy", "strategy"),
        ("lemmas", "lemmas"), ("rests-on", "rests on"), ("assumptions", "assumptions"),
        ("spec", "spec")) if f'id="{i}"' in "".join(parts))
    head = (f'<header><div id="tools"><button type="button" id="open-all">open all</button> '
            f'<button type="button" id="close-all">fold all</button></div>'
            f'<h1>Audit report: spec “{escape(str(name))}” — '
            f'{symbol} {escape(status)}</h1><nav>{nav}</nav></header>')
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
            "style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:\">"
            f"<title>rimmp-fm audit report: {escape(str(name))} ({escape(status)})</title>"
            f"<style>{CSS}</style></head><body>{head}<main>{''.join(parts)}</main>"
            f"<script>{SCRIPT}</script></body></html>\n")


__all__ = ["render"]
