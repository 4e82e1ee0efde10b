// TCF fleet dashboard page: draws the snapshot the dashboard process serves (/api/state)
// and redraws on every Server-Sent Event (/events). No libraries; plain DOM and SVG.
'use strict';

const SVG_NS = 'http://www.w3.org/2000/svg';
const PAD = 46;
let MAP_W = 900, MAP_H = 700;  // the map's viewBox, matched to the panel's shape
let view = null;  // data-to-pixel mapping, kept while the content fits

// Follows the map element's size so the map fills its panel; a new shape resets the view.
function fitViewBox(svg) {
  const w = Math.round(svg.clientWidth), h = Math.round(svg.clientHeight);
  if (w < 200 || h < 200) return;
  const width = 900, height = Math.round(900 * h / w);
  if (width !== MAP_W || height !== MAP_H) {
    MAP_W = width; MAP_H = height; view = null;
    svg.setAttribute('viewBox', `0 0 ${MAP_W} ${MAP_H}`);
  }
}

function esc(s) {
  return String(s).replace(/[&<>"']/g, c => ({'&': '&amp;', '<': '&lt;', '>': '&gt;',
                                                 '"': '&quot;', "'": '&#39;'}[c]));
}
function fmt(v, d) { return v === null || v === undefined || !isFinite(v) ? '-' : v.toFixed(d); }

// Fit bounds into the map with equal scale on both axes; grow (never shrink) the view so
// the map does not jump while robots move.
function updateView(b) {
  if (!b) return;
  let xmin = b.xmin - 1, xmax = b.xmax + 1, ymin = b.ymin - 1, ymax = b.ymax + 1;
  if (view && xmin >= view.xmin && xmax <= view.xmax && ymin >= view.ymin && ymax <= view.ymax) {
    return;
  }
  if (view) {
    xmin = Math.min(xmin, view.xmin); xmax = Math.max(xmax, view.xmax);
    ymin = Math.min(ymin, view.ymin); ymax = Math.max(ymax, view.ymax);
  }
  const k = Math.min((MAP_W - 2 * PAD) / (xmax - xmin), (MAP_H - 2 * PAD) / (ymax - ymin));
  const cx = (xmin + xmax) / 2, cy = (ymin + ymax) / 2;
  const hw = (MAP_W - 2 * PAD) / (2 * k), hh = (MAP_H - 2 * PAD) / (2 * k);
  view = {xmin: cx - hw, xmax: cx + hw, ymin: cy - hh, ymax: cy + hh, k: k};
}
function px(x) { return PAD + (x - view.xmin) * view.k; }
function py(y) { return MAP_H - PAD - (y - view.ymin) * view.k; }
function pts(list) { return list.map(p => px(p[0]).toFixed(1) + ',' + py(p[1]).toFixed(1)).join(' '); }

function niceStep(span) {
  const raw = span / 8, mag = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / mag;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
}

function grid() {
  let s = '<g class="grid">';
  const step = niceStep(view.xmax - view.xmin);
  const dec = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  for (let x = Math.ceil(view.xmin / step) * step; x <= view.xmax; x += step) {
    s += `<line x1="${px(x)}" y1="${PAD}" x2="${px(x)}" y2="${MAP_H - PAD}" class="gl"/>` +
         `<text x="${px(x)}" y="${MAP_H - PAD + 16}" class="tick" text-anchor="middle">${x.toFixed(dec)}</text>`;
  }
  for (let y = Math.ceil(view.ymin / step) * step; y <= view.ymax; y += step) {
    s += `<line x1="${PAD}" y1="${py(y)}" x2="${MAP_W - PAD}" y2="${py(y)}" class="gl"/>` +
         `<text x="${PAD - 6}" y="${py(y) + 4}" class="tick" text-anchor="end">${y.toFixed(dec)}</text>`;
  }
  s += `<rect x="${PAD}" y="${PAD}" width="${MAP_W - 2 * PAD}" height="${MAP_H - 2 * PAD}" class="frame"/>`;
  s += `<text x="${MAP_W / 2}" y="${MAP_H - 8}" class="axis" text-anchor="middle">x (m)</text>`;
  s += `<text x="12" y="${MAP_H / 2}" class="axis" text-anchor="middle" transform="rotate(-90 12 ${MAP_H / 2})">y (m)</text>`;
  return s + '</g>';
}

// Task markers by type, as in the SVG plots: A circle, B diamond, C square, D triangle,
// E star, F plus.
function taskShape(type, x, y, fill) {
  const r = 7;
  const poly = list => `<polygon points="${list.map(p => p[0].toFixed(1) + ',' + p[1].toFixed(1)).join(' ')}" fill="${fill}" stroke="#222" stroke-width="0.8"/>`;
  switch (type) {
    case 'B': return poly([[x, y - r], [x + r, y], [x, y + r], [x - r, y]]);
    case 'C': return `<rect x="${x - r * 0.85}" y="${y - r * 0.85}" width="${1.7 * r}" height="${1.7 * r}" fill="${fill}" stroke="#222" stroke-width="0.8"/>`;
    case 'D': return poly([[x, y - r], [x + 0.87 * r, y + 0.5 * r], [x - 0.87 * r, y + 0.5 * r]]);
    case 'E': {
      const p = [];
      for (let i = 0; i < 10; i++) {
        const a = Math.PI / 2 + Math.PI * i / 5, rr = i % 2 ? 0.45 * r : r;
        p.push([x + rr * Math.cos(a), y - rr * Math.sin(a)]);
      }
      return poly(p);
    }
    case 'F': return `<path d="M${x - r} ${y} H${x + r} M${x} ${y - r} V${y + r}" stroke="${fill}" stroke-width="3"/>`;
    default: return `<circle cx="${x}" cy="${y}" r="${r}" fill="${fill}" stroke="#222" stroke-width="0.8"/>`;
  }
}

function arrowHead(x0, y0, x1, y1, colour) {
  const dx = x1 - x0, dy = y1 - y0, len = Math.hypot(dx, dy);
  if (len < 16) return '';
  const ux = dx / len, uy = dy / len, mx = (x0 + x1) / 2, my = (y0 + y1) / 2, h = 9, w = 4;
  const tip = [mx + ux * h / 2, my + uy * h / 2], bx = mx - ux * h / 2, by = my - uy * h / 2;
  return `<polygon class="seq-arrow" points="${tip[0].toFixed(1)},${tip[1].toFixed(1)} ${(bx - uy * w).toFixed(1)},${(by + ux * w).toFixed(1)} ${(bx + uy * w).toFixed(1)},${(by - ux * w).toFixed(1)}" fill="${colour}"/>`;
}

function drawMap(map) {
  const svg = document.getElementById('map');
  fitViewBox(svg);
  updateView(map.bounds);
  if (!view) { svg.innerHTML = ''; return; }
  let s = grid();
  s += '<g class="task-paths">';
  for (const t of map.tasks) {
    if (t.path.length > 1) s += `<polyline class="task-path" points="${pts(t.path)}" fill="none" stroke="${t.colour}" stroke-width="1.2" stroke-dasharray="4 3" opacity="0.8"/>`;
  }
  s += '</g><g class="routes">';
  for (const r of map.routes) {
    if (r.points.length < 2) continue;
    s += `<polyline class="route" data-robot="${r.robot}" points="${pts(r.points)}" fill="none" stroke="${r.colour}" stroke-width="1.5" opacity="0.45"/>`;
    for (let i = 1; i < r.points.length; i++) {
      s += arrowHead(px(r.points[i - 1][0]), py(r.points[i - 1][1]), px(r.points[i][0]), py(r.points[i][1]), r.colour);
    }
  }
  s += '</g><g class="trails">';
  for (const r of map.robots) {
    if (r.trail.length > 1) s += `<polyline class="trail" data-robot="${r.id}" points="${pts(r.trail)}" fill="none" stroke="${r.colour}" stroke-width="2.2"/>`;
  }
  s += '</g><g class="tasks">';
  for (const t of map.tasks) {
    const x = px(t.x), y = py(t.y), done = t.state === 'done';
    const fill = t.robot < 0 ? '#bbbbbb' : t.colour;
    s += `<g class="task-marker st-${esc(t.state)}" id="task-${t.id}" data-task="${t.id}" opacity="${done ? 0.55 : 1}">`;
    if (t.state === 'active') s += `<circle cx="${x}" cy="${y}" r="12" fill="none" stroke="${t.colour}" stroke-width="2"/>`;
    s += taskShape(t.type, x, y, fill);
    const order = t.order > 0 ? ` #${t.order}` : '';
    const marks = (t.added ? ' +' : '') + (t.previous_robot >= 0 ? ` (was r${t.previous_robot})` : '') + (t.unallocatable ? ' !' : '');
    s += `<text x="${x + 9}" y="${y - 8}" class="label">T${t.id} ${esc(t.type)}${order}${marks}${done ? ' \u2713' : ''}</text></g>`;
  }
  s += '</g><g class="pois">';
  for (const p of map.pois) {
    s += `<g class="poi-marker" id="poi-${p.tag_id}" data-tag="${p.tag_id}">`;
    for (const e of p.estimates) s += `<circle cx="${px(e.x)}" cy="${py(e.y)}" r="2.5" fill="#6a1b9a" opacity="0.6"/>`;
    if (p.truth) {
      const x = px(p.truth.x), y = py(p.truth.y);
      s += `<path class="poi-truth" d="M${x - 6} ${y - 6} L${x + 6} ${y + 6} M${x - 6} ${y + 6} L${x + 6} ${y - 6}" stroke="#111" stroke-width="2"/>`;
    }
    if (p.estimate) {
      const x = px(p.estimate.x), y = py(p.estimate.y);
      if (p.truth) s += `<line x1="${x}" y1="${y}" x2="${px(p.truth.x)}" y2="${py(p.truth.y)}" stroke="#6a1b9a" stroke-dasharray="2 2"/>`;
      s += `<circle class="poi-estimate" cx="${x}" cy="${y}" r="5" fill="none" stroke="#6a1b9a" stroke-width="2"/>`;
    }
    const at = p.estimate || p.truth;
    if (at) s += `<text x="${px(at.x) + 8}" y="${py(at.y) + 12}" class="label poi-label">tag ${p.tag_id}</text>`;
    s += '</g>';
  }
  s += '</g><g class="robots">';
  for (const r of map.robots) {
    if (r.x === undefined) continue;
    const x = px(r.x), y = py(r.y), yaw = r.yaw || 0;
    const safety = Math.max(r.radius_m * view.k, 4), body = Math.max(r.body_radius_m * view.k, 3);
    const hx = x + Math.cos(yaw) * (safety + 6), hy = y - Math.sin(yaw) * (safety + 6);
    s += `<g class="robot-marker${r.lost ? ' lost' : ''}" id="robot-${r.id}" data-robot="${r.id}">` +
         `<circle class="safety" cx="${x}" cy="${y}" r="${safety.toFixed(1)}" fill="${r.colour}" fill-opacity="0.12" stroke="${r.colour}" stroke-dasharray="3 2"/>` +
         `<circle class="body" cx="${x}" cy="${y}" r="${body.toFixed(1)}" fill="${r.lost ? '#b71c1c' : r.colour}" stroke="#111"/>` +
         `<line class="heading" x1="${x}" y1="${y}" x2="${hx.toFixed(1)}" y2="${hy.toFixed(1)}" stroke="#111" stroke-width="2"/>` +
         `<text x="${x + safety + 4}" y="${y + 4}" class="label robot-label">r${r.id}${r.lost ? ' LOST' : ''}</text></g>`;
  }
  svg.innerHTML = s + '</g>';
}

function drawLegend(map) {
  const robots = map.robots.map(r => `<span><i class="swatch" style="background:${r.colour}"></i>r${r.id} ${esc(r.type)}</span>`).join('');
  document.getElementById('map-legend').innerHTML = robots +
    '<span>tasks: A &#9679; B &#9670; C &#9632; D &#9650; E &#9733; F +</span>' +
    '<span>dashed ring: safety radius</span><span>&#10005; POI truth, &#9675; estimate</span>';
}

function row(cells) { return '<tr>' + cells.map(c => `<td${c[1] ? ' class="' + c[1] + '"' : ''}>${c[0]}</td>`).join('') + '</tr>'; }

function drawTables(t, colours) {
  const m = t.mission;
  document.getElementById('mission-title').textContent =
    `${m.scenario || '?'} \u00b7 ${m.algorithm || '?'} \u00b7 plan ${m.plan_id} \u00b7 ${m.state}`;
  const pct = m.tasks_total > 0 ? 100 * m.tasks_done / m.tasks_total : 0;
  document.getElementById('mission-panel').innerHTML =
    `<div class="bar"><div style="width:${pct.toFixed(1)}%"></div></div>` +
    '<div class="kv">' +
    `<span class="k">progress</span><span id="progress">${m.tasks_done} / ${m.tasks_total} tasks done (${m.tasks_assigned} assigned)</span>` +
    `<span class="k">step</span><span>${Math.max(0, m.step)} (t = ${fmt(m.time_s, 1)} s)</span>` +
    `<span class="k">makespan</span><span>estimate ${fmt(m.makespan_estimate_s, 1)} s, planned ${fmt(m.planned_makespan_s, 1)} s</span>` +
    `<span class="k">total cost C</span><span>${fmt(m.total_cost_m, 2)} m planned</span>` +
    `<span class="k">min separation</span><span>${fmt(m.min_separation_m, 2)} m</span>` +
    (m.reason ? `<span class="k">reason</span><span>${esc(m.reason)}</span>` : '') + '</div>';
  document.querySelector('#robots-table tbody').innerHTML = t.robots.map(r => row([
    [`<i class="swatch" style="background:${colours[r.id] || '#888'}"></i>r${r.id}`],
    [esc(r.type)],
    [r.x === null ? '-' : `${fmt(r.x, 2)}, ${fmt(r.y, 2)}`, 'num'],
    [r.current_task >= 0 ? 'T' + r.current_task : '-'],
    [`${fmt(r.usage_m, 2)} / ${fmt(r.planned_usage_m, 2)}`, 'num'],
    [`${r.tasks_done}/${r.tasks_total}`, 'num'],
    [esc(r.status), 'st-' + esc(r.status)]])).join('');
  document.querySelector('#tasks-table tbody').innerHTML = t.tasks.map(k => row([
    ['T' + k.id + taskMarker(k)], [esc(k.type)],
    [(k.robot >= 0 ? 'r' + k.robot : '-') + (k.previous_robot >= 0 ? ` <span class="prev">(was r${k.previous_robot})</span>` : '')],
    [k.order || '-', 'num'],
    [esc(k.state) + (k.unallocatable ? ' <span class="st-unallocatable">unallocatable</span>' : ''), 'st-' + esc(k.state)],
    [k.start_step >= 0 ? k.start_step : '-', 'num'],
    [k.finish_step >= 0 ? k.finish_step : '-', 'num'], [esc(k.change), 'change']])).join('');
  drawChanges(t);
  const p3 = p => p ? `${fmt(p.x, 2)}, ${fmt(p.y, 2)}` : '-';
  document.querySelector('#pois-table tbody').innerHTML = t.pois.map(p => row([
    [p.tag_id], [p3(p.estimate), 'num'], [p.observations, 'num'], [p.robots, 'num'],
    [p3(p.truth), 'num'], [fmt(p.error_m, 3), 'num']])).join('');
}

// Marks in the task column: + added after the first plan, > re-assigned, ! unallocatable.
function taskMarker(k) {
  const marks = (k.added ? '+' : '') + (k.previous_robot >= 0 ? '>' : '') + (k.unallocatable ? '!' : '');
  return marks ? ` <span class="mark">${esc(marks)}</span>` : '';
}
const ids = list => list.length ? list.map(id => 'T' + id).join(' ') : '-';

// The plan changes panel: one row per re-plan, then the latest request replies.
function drawChanges(t) {
  const m = t.mission;
  document.getElementById('changes-summary').textContent = t.replans.length || t.replies.length
    ? `${m.replans} re-plans: ${m.tasks_reassigned} tasks re-assigned, ${m.tasks_added} added, ` +
      `${m.tasks_cancelled} cancelled, ${m.tasks_unallocatable} unallocatable`
    : 'none yet';
  document.querySelector('#replans-table tbody').innerHTML = t.replans.map(r => row([
    [r.plan_id, 'num'], [r.step, 'num'], [esc(r.reason)],
    [`${r.tasks_moved.length} <span class="ids">${ids(r.tasks_moved)}</span>`, 'num'],
    [`${r.tasks_added.length} <span class="ids">${ids(r.tasks_added)}</span>`, 'num'],
    [`${r.tasks_cancelled.length} <span class="ids">${ids(r.tasks_cancelled)}</span>`, 'num'],
    [`${r.unallocatable.length} <span class="ids">${ids(r.unallocatable)}</span>`, 'num'],
    [fmt(r.runtime_s * 1e3, 1), 'num']])).join('');
  document.querySelector('#replies-table tbody').innerHTML = t.replies.map(r => row([
    [esc(r.request_id)], [r.accepted ? 'accepted' : 'rejected', r.accepted ? 'st-done' : 'st-failed'],
    [r.task_id >= 0 ? 'T' + r.task_id : '-'], [r.robot >= 0 ? 'r' + r.robot : '-'],
    [r.accepted ? r.plan_id : '-', 'num'], [r.accepted ? r.step : '-', 'num'],
    [esc(r.reason)]])).join('');
}

let latest = null;
function render(snapshot) {
  latest = snapshot;
  const colours = {};
  for (const r of snapshot.map.robots) colours[r.id] = r.colour;
  drawMap(snapshot.map);
  drawLegend(snapshot.map);
  drawTables(snapshot.tables, colours);
  document.body.dataset.version = snapshot.version;
  document.body.dataset.finished = snapshot.tables.mission.finished;
  if (snapshot.replay) document.body.dataset.replayDone = snapshot.replay.done;
}

function setConnection(text, cls) {
  const el = document.getElementById('connection');
  el.textContent = text;
  el.className = 'conn ' + cls;
}

let lastVersion = -1;
let replaying = null;  // null when live, else the replay progress of the latest snapshot
function showConnection(open) {
  if (replaying) {
    setConnection(replaying.done ? 'replay done' : 'replay', 'conn-replay');
  } else {
    setConnection(open ? 'live' : 'disconnected', open ? 'conn-live' : 'conn-lost');
  }
}
function accept(snapshot) {
  if (!snapshot || !snapshot.map) return;
  const replayFinished = snapshot.replay && snapshot.replay.done && !(replaying && replaying.done);
  if (snapshot.version <= lastVersion && !replayFinished) return;
  lastVersion = snapshot.version;
  replaying = snapshot.replay || null;
  render(snapshot);
  if (replaying) showConnection(true);
}

// The server inlines the snapshot current when the page was requested, so the map is drawn
// during page load; the event stream then keeps it live.
const initial = document.getElementById('initial-snapshot');
if (initial) accept(JSON.parse(initial.textContent));
fetch('/api/state').then(r => r.json()).then(accept).catch(() => setConnection('no data', 'conn-lost'));
window.addEventListener('resize', () => { view = null; if (latest) render(latest); });
const events = new EventSource('/events');
events.onopen = () => showConnection(true);
events.onerror = () => showConnection(false);
events.onmessage = e => { accept(JSON.parse(e.data)); };
