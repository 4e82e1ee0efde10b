// TCF fleet dashboard page, the tables and the connection: draws the model (map.js) after
// every frame from /events (Server-Sent Events). Large fleets list their top rows: the
// robots lost first, then those with the most tasks left; the tasks in progress first.
'use strict';

function drawLegend() {
  let robots = '';
  if (model.info.size <= 20) {
    for (const i of model.info.values()) robots += `<span><i class="swatch" style="background:${i[IF.colour]}"></i>r${i[IF.id]} ${esc(i[IF.type])}</span>`;
  }
  document.getElementById('map-legend').innerHTML = robots +
    '<span>tasks: A &#9679; B &#9670; C &#9632; D &#9650; E &#9733; F +</span>' +
    '<span>ring: safety radius</span><span>&#10005; POI truth, &#9675; estimate</span>' +
    (model.paths.size ? '<span>- - global path</span>' : '') + environmentLegend();
}

// One entry per kind of obstacle present (and the map), as the SVG plots' legend.
function environmentLegend() {
  if (!model.env) return '';
  const kinds = {all: 'wall, building', aerial: 'no-fly zone', ground: 'ground-only'};
  let out = model.env.map_cells.length ? `<span><i class="swatch" style="background:${MAP_COLOUR}"></i>map</span>` : '';
  for (const [k, name] of Object.entries(kinds)) {
    if (model.env.obstacles.some(o => o.blocks === k)) {
      out += `<span><i class="swatch" style="background:${OBSTACLE_STYLE[k].fill};border:1px solid ${OBSTACLE_STYLE[k].stroke}"></i>${name}</span>`;
    }
  }
  return out;
}

function row(cells, id) {
  return `<tr${id ? ' id="' + id + '"' : ''}>` + cells.map(c => `<td${c[1] ? ' class="' + c[1] + '"' : ''}>${c[0]}</td>`).join('') + '</tr>';
}
function moreRow(n, what, cols) { return n > 0 ? `<tr class="more"><td colspan="${cols}">+${n} more ${what}</td></tr>` : ''; }

// Robots that need attention first, as the terminal's top rows (top_robot_rows).
function robotOrder(a, b) {
  const lost = r => r.status === 'lost', left = r => r.tasks_total - r.tasks_done;
  const dist = r => r.planned_usage_m === null ? 0 : r.planned_usage_m - r.usage_m;
  if (lost(a) !== lost(b)) return lost(a) ? -1 : 1;
  if (lost(a)) return a.id - b.id;
  if (left(a) !== left(b)) return left(b) - left(a);
  if (dist(a) !== dist(b)) return dist(b) - dist(a);
  return a.id - b.id;
}
const TASK_RANK = {active: 0, waiting: 1, travelling: 2, failed: 3, assigned: 4, unassigned: 5, cancelled: 6, done: 7};

function fleetSummary(robots) {
  const by = {};
  for (const r of robots) by[r.status] = (by[r.status] || 0) + 1;
  const parts = ['busy', 'waiting', 'idle', 'done', 'lost'].filter(s => by[s]).map(s => `${s} ${by[s]}`);
  return `${robots.length} robots` + (parts.length ? ': ' + parts.join(', ') : '');
}

function drawTables() {
  const m = model.mission;
  document.getElementById('mission-title').textContent =
    `${m.scenario || '?'} \u00b7 ${m.algorithm || '?'} \u00b7 plan ${m.plan_id} \u00b7 ${m.state}`;
  const pct = m.tasks_total > 0 ? 100 * m.tasks_done / m.tasks_total : 0;
  const robots = [...model.robots.values()].map(r => asObject(r, RF));
  document.getElementById('mission-panel').innerHTML =
    `<div class="bar"><div style="width:${pct.toFixed(1)}%"></div></div>` +
    '<div class="kv">' +
    `<span class="k">progress</span><span id="progress">${m.tasks_done} / ${m.tasks_total} tasks done (${m.tasks_assigned} assigned)</span>` +
    `<span class="k">fleet</span><span id="fleet-summary">${esc(fleetSummary(robots))}</span>` +
    `<span class="k">step</span><span>${Math.max(0, m.step)} (t = ${fmt(m.time_s, 1)} s)</span>` +
    `<span class="k">makespan</span><span>estimate ${fmt(m.makespan_estimate_s, 1)} s, planned ${fmt(m.planned_makespan_s, 1)} s</span>` +
    `<span class="k">total cost C</span><span>${fmt(m.total_cost_m, 2)} m planned</span>` +
    `<span class="k">min separation</span><span>${fmt(m.min_separation_m, 2)} m</span>` +
    (m.reason ? `<span class="k">reason</span><span>${esc(m.reason)}</span>` : '') + '</div>';
  robots.sort(robots.length > TABLE_ROWS ? robotOrder : (a, b) => a.id - b.id);
  document.querySelector('#robots-table tbody').innerHTML = robots.slice(0, TABLE_ROWS).map(r => row([
    [`<i class="swatch" style="background:${colourOf(r.id)}"></i>r${r.id}`],
    [esc((model.info.get(r.id) || [])[IF.type] || '')],
    [r.x === null ? '-' : `${fmt(r.x, 2)}, ${fmt(r.y, 2)}`, 'num'],
    [r.current_task >= 0 ? 'T' + r.current_task : '-'],
    [`${fmt(r.usage_m, 2)} / ${fmt(r.planned_usage_m, 2)}`, 'num'],
    [`${r.tasks_done}/${r.tasks_total}`, 'num'],
    [esc(r.status), 'st-' + esc(r.status)]], 'robot-row-' + r.id)).join('') +
    moreRow(robots.length - TABLE_ROWS, 'robots', 7);
  const tasks = [...model.tasks.values()].map(t => asObject(t, TF));
  tasks.sort((a, b) => (TASK_RANK[a.state] ?? 8) - (TASK_RANK[b.state] ?? 8) || a.id - b.id);
  if (tasks.length <= TABLE_ROWS) tasks.sort((a, b) => a.id - b.id);
  document.querySelector('#tasks-table tbody').innerHTML = tasks.slice(0, TABLE_ROWS).map(k => row([
    ['T' + k.id + taskMarker(k)], [esc(k.type)],
    [(k.robot >= 0 ? 'r' + k.robot : '-') + (k.previous_robot >= 0 ? ` <span class="prev">(was r${k.previous_robot})</span>` : '')],
    [k.order || '-', 'num'],
    [esc(k.state) + (k.unallocatable ? ' <span class="st-unallocatable">unallocatable</span>' : ''), 'st-' + esc(k.state)],
    [k.start_step >= 0 ? k.start_step : '-', 'num'],
    [k.finish_step >= 0 ? k.finish_step : '-', 'num'], [esc(k.change), 'change']], 'task-row-' + k.id)).join('') +
    moreRow(tasks.length - TABLE_ROWS, 'tasks', 8);
  drawChanges(m);
  const p2 = p => p ? `${fmt(p[0], 2)}, ${fmt(p[1], 2)}` : '-';
  document.querySelector('#pois-table tbody').innerHTML = model.pois.map(p => row([
    [p.tag_id], [p2(p.estimate), 'num'], [p.observations, 'num'], [p.robots, 'num'],
    [p2(p.truth), 'num'], [fmt(p.error_m, 3), 'num']])).join('');
}

// Marks in the task column: + added after the first plan, > re-assigned, ! unallocatable.
function taskMarker(k) {
  const marks = (k.added ? '+' : '') + (k.previous_robot >= 0 ? '>' : '') + (k.unallocatable ? '!' : '');
  return marks ? ` <span class="mark">${esc(marks)}</span>` : '';
}
const ids = list => list.length ? list.map(id => 'T' + id).join(' ') : '-';

// The plan changes panel: one row per re-plan, then the latest request replies.
function drawChanges(m) {
  document.getElementById('changes-summary').textContent = model.replans.length || model.replies.length
    ? `${m.replans} re-plans: ${m.tasks_reassigned} tasks re-assigned, ${m.tasks_added} added, ` +
      `${m.tasks_cancelled} cancelled, ${m.tasks_unallocatable} unallocatable`
    : 'none yet';
  document.querySelector('#replans-table tbody').innerHTML = model.replans.map(r => row([
    [r.plan_id, 'num'], [r.step, 'num'], [esc(r.reason)],
    [`${r.tasks_moved.length} <span class="ids">${ids(r.tasks_moved)}</span>`, 'num'],
    [`${r.tasks_added.length} <span class="ids">${ids(r.tasks_added)}</span>`, 'num'],
    [`${r.tasks_cancelled.length} <span class="ids">${ids(r.tasks_cancelled)}</span>`, 'num'],
    [`${r.unallocatable.length} <span class="ids">${ids(r.unallocatable)}</span>`, 'num'],
    [fmt(r.runtime_s * 1e3, 1), 'num']])).join('');
  document.querySelector('#replies-table tbody').innerHTML = model.replies.map(r => row([
    [esc(r.request_id)], [r.accepted ? 'accepted' : 'rejected', r.accepted ? 'st-done' : 'st-failed'],
    [r.task_id >= 0 ? 'T' + r.task_id : '-'], [r.robot >= 0 ? 'r' + r.robot : '-'],
    [r.accepted ? r.plan_id : '-', 'num'], [r.accepted ? r.step : '-', 'num'],
    [esc(r.reason)]])).join('');
}

// Frames arrive faster than a page may want to draw: draw once per animation frame.
let drawPending = false;
function render() {
  drawPending = false;
  if (!model.mission) return;
  drawMap();
  drawLegend();
  drawTables();
  document.body.dataset.version = model.version;
  document.body.dataset.robots = model.robots.size;
  document.body.dataset.finished = model.mission.finished;
  if (model.replay) document.body.dataset.replayDone = model.replay.done;
}
function scheduleRender() {
  if (drawPending) return;
  drawPending = true;
  requestAnimationFrame(render);
}

function setConnection(text, cls) {
  const el = document.getElementById('connection');
  el.textContent = text;
  el.className = 'conn ' + cls;
}
function showConnection(open) {
  if (model.replay) {
    setConnection(model.replay.done ? 'replay done' : 'replay', 'conn-replay');
  } else {
    setConnection(open ? 'live' : 'disconnected', open ? 'conn-live' : 'conn-lost');
  }
}
function accept(frame, now) {
  if (!frame || frame.version === undefined || !applyFrame(frame)) return;
  if (now) render(); else scheduleRender();
  if (model.replay) showConnection(true);
}

// The server inlines its latest full frame, so the map is drawn during page load; the
// event stream then sends that frame again, the deltas since, and every new frame.
// The static world is inlined the same way (else fetched from /api/environment).
const inlinedEnvironment = document.getElementById('environment');
if (inlinedEnvironment) setEnvironment(JSON.parse(inlinedEnvironment.textContent));
const initial = document.getElementById('initial-snapshot');
if (initial) accept(JSON.parse(initial.textContent), true);
window.addEventListener('resize', () => { view = null; scheduleRender(); });
if (!inlinedEnvironment) {
  fetch('/api/environment').then(r => r.json()).then(env => { setEnvironment(env); scheduleRender(); })
    .catch(() => {});  // no environment: the open plane
}
const events = new EventSource('/events');
events.onopen = () => showConnection(true);
events.onerror = () => showConnection(false);
events.onmessage = e => { accept(JSON.parse(e.data), false); };
