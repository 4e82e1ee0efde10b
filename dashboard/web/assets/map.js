// TCF fleet dashboard page, the model and the map: keeps a model of the fleet from the
// frames the dashboard process sends (a full frame, then deltas; dashboard/state/web_frames.hpp)
// and draws it on one <canvas> (1000 robots are 1000 circles drawn, not 1000 DOM elements).
// environment.js draws the static world and the global paths; dashboard.js draws the tables
// and keeps the page live. No libraries.
'use strict';

const PAD = 46;
const TABLE_ROWS = 100;  // robots and tasks listed at most; the rest are counted
let view = null;  // data-to-pixel mapping, kept while the content fits

function esc(s) {
  return String(s).replace(/[&<>"']/g, c => ({'&': '&amp;', '<': '&lt;', '>': '&gt;',
                                                 '"': '&quot;', "'": '&#39;'}[c]));
}
function fmt(v, d) { return v === null || v === undefined || !isFinite(v) ? '-' : v.toFixed(d); }

// ---- The model, from frames ----------------------------------------------------------
const model = {version: -1, mission: null, robots: new Map(), info: new Map(),
               trails: new Map(), tasks: new Map(), taskPaths: new Map(), routes: new Map(),
               paths: new Map(), pois: [], replans: [], replies: [], maxTrail: 600, bounds: null,
               replay: null, env: null};
let RF = {}, IF = {}, TF = {};  // field name -> column, from the full frame
const index = names => Object.fromEntries(names.map((n, i) => [n, i]));
// Rows as objects with the frame's field names, for the tables.
const asObject = (row, fields) => Object.fromEntries(Object.entries(fields).map(([k, i]) => [k, row[i]]));

function grow(x, y) {
  if (x === null || y === null || !isFinite(x) || !isFinite(y)) return;
  const b = model.bounds;
  if (!b) { model.bounds = {xmin: x, xmax: x, ymin: y, ymax: y}; return; }
  b.xmin = Math.min(b.xmin, x); b.xmax = Math.max(b.xmax, x);
  b.ymin = Math.min(b.ymin, y); b.ymax = Math.max(b.ymax, y);
}
function growFlat(flat) { for (let i = 1; i + 1 < flat.length; i += 2) grow(flat[i], flat[i + 1]); }

// A trail past maxTrail points keeps every other point and the newest, as the state does.
function appendTrail(flat) {
  const id = flat[0];
  let t = model.trails.get(id);
  if (!t) { t = []; model.trails.set(id, t); }
  for (let i = 1; i + 1 < flat.length; i += 2) t.push(flat[i], flat[i + 1]);
  if (t.length / 2 > model.maxTrail) {
    const kept = [];
    for (let i = 0; i < t.length; i += 4) kept.push(t[i], t[i + 1]);
    if (kept[kept.length - 2] !== t[t.length - 2] || kept[kept.length - 1] !== t[t.length - 1]) {
      kept.push(t[t.length - 2], t[t.length - 1]);
    }
    model.trails.set(id, kept);
  }
  growFlat(flat);
}

// Applies a frame; false when it is a delta that does not follow the model's version.
function applyFrame(f) {
  if (f.full) {
    RF = index(f.robot_fields); IF = index(f.robot_info_fields); TF = index(f.task_fields);
    for (const k of ['robots', 'info', 'trails', 'tasks', 'taskPaths', 'routes', 'paths']) model[k].clear();
    model.maxTrail = f.max_trail_points;
    model.bounds = null;
    view = null;
    model.replans = f.replans; model.replies = f.replies;
    for (const p of f.task_paths) { model.taskPaths.set(p[0], p.slice(1)); growFlat(p); }
    for (const r of f.routes) { model.routes.set(r[0], r.slice(1)); growFlat(r); }
  } else if (f.base !== model.version) {
    return false;
  }
  model.version = f.version;
  model.mission = f.mission;
  model.replay = f.replay || null;
  for (const r of f.robots || []) { model.robots.set(r[RF.id], r); grow(r[RF.x], r[RF.y]); }
  for (const i of f.robot_info || []) model.info.set(i[IF.id], i);
  for (const t of f.trails || []) appendTrail(t);
  // A robot's global path is replaced whole; [id] alone: it follows none now.
  for (const p of f.paths || []) {
    if (p.length > 1) { model.paths.set(p[0], p.slice(1)); growFlat(p); } else model.paths.delete(p[0]);
  }
  for (const t of f.tasks || []) { model.tasks.set(t[TF.id], t); if (t[TF.type]) grow(t[TF.x], t[TF.y]); }
  if (f.pois) {
    model.pois = f.pois;
    for (const p of f.pois) {
      for (const e of p.estimates) grow(e[1], e[2]);
      if (p.truth) grow(p.truth[0], p.truth[1]);
    }
  }
  return true;
}

// ---- The map, on a canvas --------------------------------------------------------------
// Fit bounds into the map with equal scale on both axes; grow (never shrink) the view so
// the map does not jump while robots move.
function updateView(b, w, h) {
  if (!b) return;
  let xmin = b.xmin - 1, xmax = b.xmax + 1, ymin = b.ymin - 1, ymax = b.ymax + 1;
  if (view && view.w === w && view.h === h && xmin >= view.xmin && xmax <= view.xmax &&
      ymin >= view.ymin && ymax <= view.ymax) {
    return;
  }
  if (view && view.w === w && view.h === h) {
    xmin = Math.min(xmin, view.xmin); xmax = Math.max(xmax, view.xmax);
    ymin = Math.min(ymin, view.ymin); ymax = Math.max(ymax, view.ymax);
  }
  const k = Math.min((w - 2 * PAD) / (xmax - xmin), (h - 2 * PAD) / (ymax - ymin));
  const cx = (xmin + xmax) / 2, cy = (ymin + ymax) / 2;
  const hw = (w - 2 * PAD) / (2 * k), hh = (h - 2 * PAD) / (2 * k);
  view = {xmin: cx - hw, xmax: cx + hw, ymin: cy - hh, ymax: cy + hh, k: k, w: w, h: h};
}
function px(x) { return PAD + (x - view.xmin) * view.k; }
function py(y) { return view.h - PAD - (y - view.ymin) * view.k; }

function niceStep(span) {
  const raw = span / 8, mag = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / mag;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
}

function drawGrid(g) {
  const step = niceStep(view.xmax - view.xmin);
  const dec = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  g.strokeStyle = '#eceef1'; g.lineWidth = 1; g.fillStyle = '#666'; g.font = '11px sans-serif';
  g.beginPath();
  g.textAlign = 'center';
  for (let x = Math.ceil(view.xmin / step) * step; x <= view.xmax; x += step) {
    g.moveTo(px(x), PAD); g.lineTo(px(x), view.h - PAD);
    g.fillText(x.toFixed(dec), px(x), view.h - PAD + 16);
  }
  g.textAlign = 'right';
  for (let y = Math.ceil(view.ymin / step) * step; y <= view.ymax; y += step) {
    g.moveTo(PAD, py(y)); g.lineTo(view.w - PAD, py(y));
    g.fillText(y.toFixed(dec), PAD - 6, py(y) + 4);
  }
  g.stroke();
  g.strokeStyle = '#9aa3ad'; g.strokeRect(PAD, PAD, view.w - 2 * PAD, view.h - 2 * PAD);
  g.fillStyle = '#333'; g.font = '12px sans-serif'; g.textAlign = 'center';
  g.fillText('x (m)', view.w / 2, view.h - 8);
  g.save(); g.translate(12, view.h / 2); g.rotate(-Math.PI / 2); g.fillText('y (m)', 0, 0); g.restore();
  g.textAlign = 'left';
}

function polyline(g, flat, from) {
  g.beginPath();
  for (let i = from; i + 1 < flat.length; i += 2) {
    if (i === from) g.moveTo(px(flat[i]), py(flat[i + 1])); else g.lineTo(px(flat[i]), py(flat[i + 1]));
  }
  g.stroke();
}

// Task markers by type, as in the SVG plots: A circle, B diamond, C square, D triangle,
// E star, F plus.
function taskShape(g, type, x, y, r, fill) {
  g.fillStyle = fill; g.strokeStyle = '#222'; g.lineWidth = 0.8;
  g.beginPath();
  const poly = list => { list.forEach((p, i) => i ? g.lineTo(p[0], p[1]) : g.moveTo(p[0], p[1])); g.closePath(); };
  switch (type) {
    case 'B': poly([[x, y - r], [x + r, y], [x, y + r], [x - r, y]]); break;
    case 'C': g.rect(x - r * 0.85, y - r * 0.85, 1.7 * r, 1.7 * r); break;
    case 'D': poly([[x, y - r], [x + 0.87 * r, y + 0.5 * r], [x - 0.87 * r, y + 0.5 * r]]); break;
    case 'E': {
      const p = [];
      for (let i = 0; i < 10; i++) {
        const a = Math.PI / 2 + Math.PI * i / 5, rr = i % 2 ? 0.45 * r : r;
        p.push([x + rr * Math.cos(a), y - rr * Math.sin(a)]);
      }
      poly(p); break;
    }
    case 'F':
      g.moveTo(x - r, y); g.lineTo(x + r, y); g.moveTo(x, y - r); g.lineTo(x, y + r);
      g.strokeStyle = fill; g.lineWidth = 3; g.stroke(); return;
    default: g.arc(x, y, r, 0, 2 * Math.PI);
  }
  g.fill(); g.stroke();
}

function colourOf(id) { const i = model.info.get(id); return i ? i[IF.colour] : '#888888'; }

function drawMap() {
  const canvas = document.getElementById('map');
  const w = Math.max(200, Math.round(canvas.clientWidth)), h = Math.max(200, Math.round(canvas.clientHeight));
  const dpr = window.devicePixelRatio || 1;
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr);
  }
  const g = canvas.getContext('2d');
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, w, h);
  updateView(withEnvironment(model.bounds), w, h);
  if (!view) return;
  drawGrid(g);
  const env = drawEnvironment(g);
  const many = model.robots.size > 100;  // labels and route arrows would cover the map
  g.setLineDash([4, 3]); g.lineWidth = 1.2; g.globalAlpha = 0.8;
  for (const [id, path] of model.taskPaths) {
    const t = model.tasks.get(id);
    g.strokeStyle = t ? colourOf(t[TF.robot]) : '#888'; polyline(g, path, 0);
  }
  g.setLineDash([]); g.lineWidth = 1.5; g.globalAlpha = 0.45;
  for (const [id, route] of model.routes) { g.strokeStyle = colourOf(id); polyline(g, route, 0); }
  const pathsDrawn = drawPaths(g);
  g.globalAlpha = 1; g.lineWidth = many ? 1 : 2.2;
  for (const [id, trail] of model.trails) { g.strokeStyle = colourOf(id); polyline(g, trail, 0); }
  let tasksDrawn = 0;
  g.font = '11px sans-serif';
  for (const t of model.tasks.values()) {
    if (!t[TF.type]) continue;  // known by id only: no location
    const x = px(t[TF.x]), y = py(t[TF.y]), state = t[TF.state], done = state === 'done';
    const colour = colourOf(t[TF.robot]);
    g.globalAlpha = done ? 0.55 : 1;
    if (state === 'active') {
      g.beginPath(); g.arc(x, y, many ? 7 : 12, 0, 2 * Math.PI);
      g.strokeStyle = colour; g.lineWidth = 2; g.stroke();
    }
    taskShape(g, t[TF.type], x, y, many ? 4 : 7, t[TF.robot] < 0 ? '#bbbbbb' : colour);
    if (!many) {
      const order = t[TF.order] > 0 ? ` #${t[TF.order]}` : '';
      const marks = (t[TF.added] ? ' +' : '') + (t[TF.previous_robot] >= 0 ? ` (was r${t[TF.previous_robot]})` : '') +
                    (t[TF.unallocatable] ? ' !' : '');
      g.fillStyle = '#222';
      g.fillText(`T${t[TF.id]} ${t[TF.type]}${order}${marks}${done ? ' \u2713' : ''}`, x + 9, y - 8);
    }
    ++tasksDrawn;
  }
  g.globalAlpha = 1;
  for (const p of model.pois) {
    g.fillStyle = '#6a1b9a';
    for (const e of p.estimates) { g.globalAlpha = 0.6; g.beginPath(); g.arc(px(e[1]), py(e[2]), 2.5, 0, 2 * Math.PI); g.fill(); }
    g.globalAlpha = 1;
    if (p.truth) {
      const x = px(p.truth[0]), y = py(p.truth[1]);
      g.strokeStyle = '#111'; g.lineWidth = 2; g.beginPath();
      g.moveTo(x - 6, y - 6); g.lineTo(x + 6, y + 6); g.moveTo(x - 6, y + 6); g.lineTo(x + 6, y - 6); g.stroke();
    }
    if (p.estimate) {
      const x = px(p.estimate[0]), y = py(p.estimate[1]);
      g.strokeStyle = '#6a1b9a';
      if (p.truth) { g.setLineDash([2, 2]); g.lineWidth = 1; polyline(g, [0, p.estimate[0], p.estimate[1], p.truth[0], p.truth[1]], 1); g.setLineDash([]); }
      g.lineWidth = 2; g.beginPath(); g.arc(x, y, 5, 0, 2 * Math.PI); g.stroke();
    }
    const at = p.estimate || p.truth;
    if (at) { g.fillStyle = '#6a1b9a'; g.fillText(`tag ${p.tag_id}`, px(at[0]) + 8, py(at[1]) + 12); }
  }
  let robotsDrawn = 0;
  for (const r of model.robots.values()) {
    if (r[RF.x] === null) continue;
    const id = r[RF.id], info = model.info.get(id), colour = colourOf(id);
    const lost = r[RF.status] === 'lost', x = px(r[RF.x]), y = py(r[RF.y]), yaw = r[RF.yaw] || 0;
    const safety = Math.max((info ? info[IF.radius_m] : 0) * view.k, many ? 2 : 4);
    const body = Math.max((info ? info[IF.body_radius_m] : 0) * view.k, many ? 1.5 : 3);
    g.beginPath(); g.arc(x, y, safety, 0, 2 * Math.PI);
    g.globalAlpha = 0.12; g.fillStyle = colour; g.fill(); g.globalAlpha = 1;
    if (!many) { g.setLineDash([3, 2]); g.strokeStyle = colour; g.lineWidth = 1; g.stroke(); g.setLineDash([]); }
    g.beginPath(); g.arc(x, y, body, 0, 2 * Math.PI);
    g.fillStyle = lost ? '#b71c1c' : colour; g.fill();
    g.strokeStyle = lost ? '#b71c1c' : '#111'; g.lineWidth = lost ? 2 : 1; g.stroke();
    g.beginPath(); g.moveTo(x, y);
    g.lineTo(x + Math.cos(yaw) * (safety + (many ? 3 : 6)), y - Math.sin(yaw) * (safety + (many ? 3 : 6)));
    g.strokeStyle = '#111'; g.lineWidth = many ? 1 : 2; g.stroke();
    if (!many || lost) {
      g.font = 'bold 11px sans-serif'; g.fillStyle = lost ? '#b71c1c' : '#222';
      g.fillText(`r${id}${lost ? ' LOST' : ''}`, x + safety + 4, y + 4);
    }
    ++robotsDrawn;
  }
  canvas.dataset.robotsDrawn = robotsDrawn;
  canvas.dataset.tasksDrawn = tasksDrawn;
  canvas.dataset.obstaclesDrawn = env.obstacles;
  canvas.dataset.mapCellsDrawn = env.cells;
  canvas.dataset.pathsDrawn = pathsDrawn;
}
