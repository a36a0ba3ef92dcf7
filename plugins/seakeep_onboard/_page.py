"""The onboard page: one self-contained HTML document (inline CSS and script, nothing fetched elsewhere)."""

from __future__ import annotations

import html
import json

from ._payload import zone_names
from ._windows import windows_html

DISCLAIMER = ("Supporting tool only (IMO MSC.1/Circ.1228 §1.3): this guidance does not replace the master's "
              "judgement, good seamanship or the approved stability information.")

STYLE = """
body{font:14px/1.4 system-ui,sans-serif;margin:0;color:#212529;background:#f8f9fa}
header{background:#0b2545;color:#fff;padding:.6rem 1rem}header h1{font-size:1.15rem;margin:0}
.disclaimer{background:#fff3bf;border-bottom:1px solid #e6c200;padding:.4rem 1rem;font-size:.9rem}
main{display:flex;flex-wrap:wrap;gap:1rem;padding:1rem}section{background:#fff;border:1px solid #dee2e6;
border-radius:6px;padding:.8rem}#polar-panel{flex:0 0 auto}#side{flex:1 1 320px;min-width:300px}
fieldset{border:1px solid #ced4da;margin:0 0 .6rem;padding:.4rem .6rem}label{display:inline-block;
margin:.15rem .6rem .15rem 0}input[inputmode]{width:5.2rem}input[name=spectrum_file]{width:14rem}
#sea-now{word-break:break-all}#message{min-height:1.4em;font-weight:600}#message.error{color:#c92a2a}#message.ok{color:#2b8a3e}
.warn{color:#a61e4d;font-size:.9rem}#polar g.marker,#polar g.waves,#polar g.axes,#polar g.labels,
#polar g.imo-zone{pointer-events:none}
.cell:hover{stroke:#000;stroke-width:1.5}#cell-info{min-height:3.2em;white-space:pre-line;font-family:ui-monospace,monospace;background:#f1f3f5;padding:.4rem}
.legend span{display:inline-block;padding:0 .5rem;margin-right:.3rem;border-radius:3px;color:#fff}
table{border-collapse:collapse}td,th{border:1px solid #dee2e6;padding:.15rem .4rem;text-align:right}
"""

SCRIPT = """
const $ = (id) => document.getElementById(id);
function fmt(x, n) { return (x === undefined || x === null || x === '') ? '–' : Number(x).toPrecision(n); }
function showCell(c) {
  const d = c.dataset;
  let text = `course ${fmt(d.heading_deg, 3)}°, ${fmt(d.speed_kn, 3)} kn: utilisation ${fmt(d.utilisation, 3)}`
    + ` (${['green', 'amber', 'red'][+d.status]})\\ngoverning: ${d.governing}`;
  const units = (d.units === '-' || d.units === '1') ? '' : ` ${d.units}`;
  if (d.value !== undefined) text += `: ${fmt(d.value, 3)} / allowable ${fmt(d.allowable, 3)}${units}`;
  $('cell-info').textContent = text;
  $('cell-info').dataset.utilisation = d.utilisation;
}
function applyToggles() {
  document.querySelectorAll('input.zone-toggle').forEach((box) => {
    document.querySelectorAll(`g.imo-zone[data-zone="${box.value}"]`).forEach((g) => {
      g.style.display = box.checked ? '' : 'none';
    });
  });
}
$('polar').addEventListener('mouseover', (ev) => { if (ev.target.classList.contains('cell')) showCell(ev.target); });
document.querySelectorAll('input.zone-toggle').forEach((box) => box.addEventListener('change', applyToggles));
$('sea-form').addEventListener('submit', async (ev) => {
  ev.preventDefault();
  const data = {};
  for (const [k, v] of new FormData($('sea-form')).entries()) { if (v !== '') data[k] = v; }
  const msg = $('message');
  msg.className = ''; msg.textContent = 'computing…';
  try {
    const r = await fetch('/api/sea-state', {method: 'POST', headers: {'Content-Type': 'application/json'},
                                              body: JSON.stringify(data)});
    const j = await r.json();
    if (!r.ok) { msg.className = 'error'; msg.textContent = j.error; msg.dataset.field = j.field || ''; return; }
    $('polar').innerHTML = j.svg;
    applyToggles();
    $('sea-now').textContent = JSON.stringify(j.sea_state);
    $('cell-info').textContent = 'hover a cell'; delete $('cell-info').dataset.utilisation;
    msg.className = 'ok'; msg.dataset.field = '';
    msg.textContent = `updated: Hs ${fmt(j.hs_m, 3)} m, worst utilisation ${fmt(j.worst, 3)} `
      + `(${(1000 * j.compute_s).toFixed(0)} ms)`;
    $('warnings').textContent = j.warnings.join(' ');
    document.body.dataset.updates = (+(document.body.dataset.updates || 0) + 1).toString();
  } catch (e) { msg.className = 'error'; msg.textContent = 'the server did not answer: ' + e; }
});
applyToggles();
"""


def _field(name: str, label: str, value="", step="any") -> str:
    return (f'<label>{html.escape(label)} <input name="{name}" id="{name}" inputmode="decimal" '
            f'value="{html.escape(str(value))}" data-step="{step}"></label>')


def _form(session) -> str:
    options = "".join(f'<option value="{html.escape(n)}">' for n in session.spectrum_files())
    folder = ("" if session.spectra_dir is None else
              f'<fieldset><legend>or a measured spectrum from {html.escape(str(session.spectra_dir))}</legend>'
              '<label>file <input name="spectrum_file" id="spectrum_file" list="spectra" autocomplete="off" '
              'inputmode="text">'
              f'</label><datalist id="spectra">{options}</datalist></fieldset>')
    return ('<form id="sea-form" autocomplete="off" novalidate>'
            '<fieldset><legend>wind sea (JONSWAP, cos-2s spreading)</legend>'
            + _field("sea_hs_m", "Hs [m]", 3.0) + _field("sea_tp_s", "Tp [s]", 9.0)
            + _field("sea_from_deg", "from [° true]", 0.0) + _field("sea_spreading_s", "spreading s", 10)
            + '</fieldset><fieldset><legend>swell (optional)</legend>'
            + _field("swell_hs_m", "Hs [m]") + _field("swell_tp_s", "Tp [s]")
            + _field("swell_from_deg", "from [° true]")
            + _field("swell_spreading_s", "spreading s")
            + '</fieldset>' + folder + '<fieldset><legend>present ship</legend>'
            + _field("course_deg", "course [° true]", 0.0) + _field("speed_kn", "speed [kn]", 0.0)
            + '</fieldset><button type="submit" id="submit">update polar</button>'
            '<div id="message" role="status" aria-live="polite"></div></form>')


def render_page(session) -> str:
    """The whole page for ``session`` (an :class:`OnboardSession`), as one HTML string."""
    zones = "".join(f'<label><input type="checkbox" class="zone-toggle" value="{html.escape(z)}" checked> '
                    f'{html.escape(z.replace("_", " "))}</label>'
                    for z in (name.removeprefix("imo_") for name in zone_names(session.dataset)))
    legend = ('<div class="legend"><span style="background:#2f9e44">green &lt; '
              f'{session.amber_from:g}</span><span style="background:#f59f00">amber ≤ 1</span>'
              '<span style="background:#e03131">red &gt; 1</span> utilisation = max over criteria of '
              'statistic / allowable</div>')
    sea = html.escape(json.dumps(session.request.description))
    return ('<!doctype html><html lang="en"><head><meta charset="utf-8"><meta name="viewport" '
            'content="width=device-width,initial-scale=1"><title>seakeep onboard</title>'
            f'<style>{STYLE}</style></head><body data-updates="0"><header><h1>seakeep onboard — '
            f'{html.escape(session.title)}</h1></header><div class="disclaimer" id="disclaimer">{DISCLAIMER}</div>'
            f'<main><section id="polar-panel"><div id="polar">{session.svg}</div>{legend}'
            f'<div id="zones">IMO MSC.1/Circ.1228 zones: {zones or "none on this grid"}</div>'
            '<div id="cell-info" aria-live="polite">hover a cell</div></section>'
            f'<div id="side"><section>{_form(session)}<p>shown: <code id="sea-now">{sea}</code></p>'
            f'<p id="warnings" class="warn">{html.escape(" ".join(session.payload["warnings"]))}</p></section>'
            f'<section id="windows"><h2>Weather windows</h2>{windows_html(session.windows)}</section></div>'
            f'</main><script>{SCRIPT}</script></body></html>')
