// TCF fleet dashboard page, the static world and the global paths: the scenario's obstacles
// and occupied map cells (environment_json.hpp, inlined into the page or fetched from
// /api/environment) and each robot's global path (fleet/path, model.paths), drawn on the
// map's canvas under the robots. Loaded after map.js (its view, px / py, polyline, colourOf).
'use strict';

// The static world (/api/environment, environment_json.hpp), fetched once: its bounds count
// in every view, so the map shows the whole site before the robots reach its corners.
function setEnvironment(env) {
  model.env = env;
  view = null;
}
function withEnvironment(b) {
  const e = model.env && model.env.bounds;
  if (!e) return b;
  if (!b) return e;
  return {xmin: Math.min(b.xmin, e.xmin), xmax: Math.max(b.xmax, e.xmax),
          ymin: Math.min(b.ymin, e.ymin), ymax: Math.max(b.ymax, e.ymax)};
}

// Obstacle styles as `tcf plot` draws them (common/plot/environment_layer.cpp): walls and
// buildings grey, no-fly zones red dashed over pale red, ground-only ones green.
const OBSTACLE_STYLE = {
  all: {stroke: '#616161', fill: '#9e9e9e', alpha: 0.9, dash: []},
  aerial: {stroke: '#d32f2f', fill: '#ef9a9a', alpha: 0.55, dash: [5, 3]},
  ground: {stroke: '#2e7d32', fill: '#a5d6a7', alpha: 0.9, dash: []}};
const MAP_COLOUR = '#424242';

// "12 m" for a height, "no-fly" (and its ceiling) for an aerial zone, '' for an unbounded wall.
function obstacleLabel(o) {
  const h = o.height_m === null ? '' : `${o.height_m} m`;
  if (o.blocks === 'aerial') return h ? `no-fly \u2264 ${h}` : 'no-fly';
  return h;
}

// Map cells (merged rectangles), then the obstacles with their labels; returns the counts.
function drawEnvironment(g) {
  const drawn = {cells: 0, obstacles: 0};
  if (!model.env) return drawn;
  g.fillStyle = MAP_COLOUR;
  for (const c of model.env.map_cells) {
    g.fillRect(px(c[0]), py(c[3]), (c[2] - c[0]) * view.k, (c[3] - c[1]) * view.k);
    ++drawn.cells;
  }
  g.font = '11px sans-serif'; g.textAlign = 'center';
  for (const o of model.env.obstacles) {
    const st = OBSTACLE_STYLE[o.blocks] || OBSTACLE_STYLE.all;
    g.beginPath();
    o.vertices.forEach((v, i) => i ? g.lineTo(px(v[0]), py(v[1])) : g.moveTo(px(v[0]), py(v[1])));
    g.closePath();
    g.globalAlpha = st.alpha; g.fillStyle = st.fill; g.fill(); g.globalAlpha = 1;
    g.setLineDash(st.dash); g.strokeStyle = st.stroke; g.lineWidth = 1.2; g.stroke(); g.setLineDash([]);
    const label = obstacleLabel(o);
    if (label) {
      let cx = 0, cy = 0;
      for (const v of o.vertices) { cx += v[0]; cy += v[1]; }
      g.fillStyle = '#212121';
      g.fillText(label, px(cx / o.vertices.length), py(cy / o.vertices.length) + 4);
    }
    ++drawn.obstacles;
  }
  g.textAlign = 'left';
  return drawn;
}

// Each robot's global path (fleet/path) in its colour, dashed, with its corners as dots.
function drawPaths(g) {
  let drawn = 0;
  g.setLineDash([6, 3]); g.lineWidth = 2; g.globalAlpha = 0.9;
  for (const [id, path] of model.paths) {
    g.strokeStyle = colourOf(id); polyline(g, path, 0);
    g.fillStyle = colourOf(id);
    for (let i = 2; i + 3 < path.length; i += 2) {
      g.beginPath(); g.arc(px(path[i]), py(path[i + 1]), 2.5, 0, 2 * Math.PI); g.fill();
    }
    ++drawn;
  }
  g.setLineDash([]); g.globalAlpha = 1;
  return drawn;
}

