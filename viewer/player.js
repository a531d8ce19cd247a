// hribench replay player. Plain JavaScript, no libraries: `hribench view` inlines this file,
// viewer/player.css and the runs' data (JSON in #hribench-data) into one HTML page.
//
// The page plays every run on one clock. Drawing is split into a static layer per canvas
// (grid, walls, whole paths; whole plot curves), drawn once per resize, and a dynamic layer
// drawn per frame from the trace row at the clock's time, so a 600 s trace plays smoothly.
// window.hribenchViewer exposes the state for tests and scripts (see the end of the file).
(function () {
  'use strict';

  const COLORS = {
    grid: '#e6eaef',
    gridMajor: '#c9d1da',
    gridLabel: '#7b8794',
    box: '#9aa5b1',
    boxEdge: '#52606d',
    robotFill: '#a9cbea',
    robotEdge: '#1f5fa8',
    robotPath: '#1f5fa8',
    wheel: '#33414f',
    arm: '#7b2cbf',
    personFill: '#f4a261',
    personEdge: '#b5651d',
    personPath: '#d9822b',
    safe: '#c0392b',
    ssm: '#6a4c93',
    inside: '#d62828',
    outside: '#2a9d48',
    noEcho: '#9aa5b1',
    contact: '#d00000',
    cursor: '#111111',
    clearance: '#1f5fa8',
    tilt: '#7b2cbf',
    speed: '#2a9d48',
    unsafeShade: 'rgba(214, 40, 40, 0.10)',
    reactShade: 'rgba(123, 44, 191, 0.10)',
  };
  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8];
  const TRAIL_S = 5; // bright trail behind each body, s
  const STEP_S = 1; // the paper's Fig. 7a steps
  const HEADING_WINDOW_S = 0.3; // a person's heading: direction of travel over this window

  // marks for measuring the load (tests/view/replay_performance.mjs)
  performance.mark('hribench:start');
  const data = JSON.parse(document.getElementById('hribench-data').textContent);
  performance.mark('hribench:parsed');
  const runs = data.runs.map(prepareRun);
  performance.mark('hribench:prepared');
  const endS = Math.max(...runs.map((r) => r.endS));
  const logPeriodS = Math.min(...runs.map((r) => r.logPeriodS));
  const allEventTimes = Array.from(new Set([].concat(...runs.map((r) => r.events.map((e) => e.t)))))
    .sort((a, b) => a - b);
  const state = { t: 0, playing: false, speed: 1, frames: 0, lastFrameMs: 0, drawMs: [] };

  // ---- data -------------------------------------------------------------------------------

  // A trace column as numbers; an empty field (a sensor with no echo) becomes NaN. Columns
  // come as {decimals, deltas}: integer steps of 10^-decimals (bench/view/src/replay_run.cpp),
  // or as a plain array.
  function column(trace, name) {
    const c = trace[name];
    const values = Array.isArray(c) ? c : c.deltas;
    const out = new Float64Array(values.length);
    if (Array.isArray(c)) {
      for (let i = 0; i < values.length; ++i) out[i] = values[i] === null ? NaN : values[i];
      return out;
    }
    const scale = Math.pow(10, c.decimals);
    let sum = 0;
    for (let i = 0; i < values.length; ++i) {
      if (values[i] === null) {
        out[i] = NaN;
      } else {
        sum += values[i];
        out[i] = sum / scale;
      }
    }
    return out;
  }

  function prepareRun(run, index) {
    const g = run.geometry;
    const tr = run.trace;
    const r = {
      index,
      label: run.label,
      dir: run.dir,
      summary: run.summary,
      g,
      t: column(tr, 't_s'),
      x: column(tr, 'robot_x_m'),
      y: column(tr, 'robot_y_m'),
      heading: column(tr, 'robot_heading_rad'),
      wheels: [column(tr, 'wheel1'), column(tr, 'wheel2'), column(tr, 'wheel3')],
      tipX: column(tr, 'arm_tip_x_m'),
      tipY: column(tr, 'arm_tip_y_m'),
      reacting: column(tr, 'arm_reacting'),
      clearance: column(tr, 'clearance_m'),
      sensors: g.sensor_bearings_deg.map((_, k) => column(tr, 's' + (k + 1) + '_m')),
      people: g.people_radius_m.map((radius, k) => ({
        radius,
        x: column(tr, 'h' + (k + 1) + '_x_m'),
        y: column(tr, 'h' + (k + 1) + '_y_m'),
      })),
    };
    const n = r.t.length;
    r.n = n;
    r.endS = r.t[n - 1];
    r.logPeriodS = g.log_period_s > 0 ? g.log_period_s : 0.01;
    r.safeM = g.safe_distance_m;
    r.ssmM = typeof run.summary.ssm_distance_m === 'number' ? run.summary.ssm_distance_m : null;

    // base speed from the path (centred difference over about 0.1 s) and arm tilt from the tip
    const w = Math.max(1, Math.round(0.05 / r.logPeriodS));
    r.speed = new Float64Array(n);
    r.tilt = new Float64Array(n);
    for (let i = 0; i < n; ++i) {
      const a = Math.max(0, i - w);
      const b = Math.min(n - 1, i + w);
      const dt = r.t[b] - r.t[a];
      r.speed[i] = dt > 0 ? Math.hypot(r.x[b] - r.x[a], r.y[b] - r.y[a]) / dt : 0;
      const lean = Math.hypot(r.tipX[i] - r.x[i], r.tipY[i] - r.y[i]) / g.arm_length_m;
      r.tilt[i] = (Math.asin(Math.min(1, lean)) * 180) / Math.PI;
    }
    r.events = buildEvents(r, run.events, run.missed_pings || []);
    r.contacts = r.events.filter((e) => e.kind === 'contact');
    return r;
  }

  // The events list: events.csv's actuator commands, missed_pings.csv's missed pings, and
  // episodes read from the trace.
  function buildEvents(r, actuatorEvents, missedPings) {
    const events = [];
    for (const p of missedPings) {
      const read = p.reported_m === null ? 'no echo' : 'read ' + p.reported_m.toFixed(2) + ' m';
      events.push({
        t: p.t_s,
        kind: 'missed-ping',
        text: 'missed ping: s' + p.sensor + ', person at ' + p.person_m.toFixed(2) + ' m, ' + read,
      });
    }
    for (const e of actuatorEvents) {
      if (e.actuator === 'arm') {
        const upright = e.command === '90/90';
        events.push({
          t: e.t_s,
          kind: upright ? 'arm-upright' : 'arm',
          text: upright ? 'arm upright' : 'arm reaction ' + e.command,
        });
      } else {
        const stop = e.command === 'stop';
        events.push({
          t: e.t_s,
          kind: stop ? 'base-stop' : 'base',
          text: stop ? 'base stop' : 'base move ' + e.command,
        });
      }
    }
    let intrusion = null; // the open episode: its event, start and lowest clearance
    let contact = false;
    const closeIntrusion = (i) => {
      const lasted = r.t[i] - intrusion.t;
      intrusion.text = 'intrusion: min clearance ' + intrusion.min.toFixed(2) + ' m, lasting ' + lasted.toFixed(2) + ' s';
    };
    for (let i = 0; i < r.n; ++i) {
      const c = r.clearance[i];
      if (!intrusion && c < r.safeM) {
        intrusion = { t: r.t[i], kind: 'intrusion', text: '', min: c };
        events.push(intrusion);
      } else if (intrusion && c >= r.safeM) {
        closeIntrusion(i);
        events.push({ t: r.t[i], kind: 'clear', text: 'clear of the safe distance' });
        intrusion = null;
      }
      if (intrusion) intrusion.min = Math.min(intrusion.min, c);
      if (!contact && c <= 0) {
        events.push({ t: r.t[i], kind: 'contact', text: 'contact', row: i });
      } else if (contact && c > 0) {
        events.push({ t: r.t[i], kind: 'contact-end', text: 'contact ends' });
      }
      contact = c <= 0;
    }
    if (intrusion) {
      closeIntrusion(r.n - 1);
      intrusion.text += ' (open at the end)';
    }
    // stable: at equal times the trace's episodes follow the commands
    return events.map((e, k) => ({ e, k })).sort((a, b) => a.e.t - b.e.t || a.k - b.k).map((p) => p.e);
  }

  // Index of the last row at or before t (rows are in rising time).
  function rowAt(r, t) {
    let lo = 0;
    let hi = r.n - 1;
    if (t >= r.t[hi]) return hi;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (r.t[mid] <= t + 1e-9) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }

  // ---- layout -----------------------------------------------------------------------------

  const el = (tag, cls, text) => {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    return e;
  };
  const count = (n, what) => (typeof n === 'number' ? n : '–') + ' ' + what + (n === 1 ? '' : 's');
  const fmt = (v, digits) => (Number.isFinite(v) ? v.toFixed(digits) : '–');

  document.title = runs.map((r) => r.label).join(' vs ') + ' – hribench replay';
  document.getElementById('title').textContent = runs.map((r) => r.label).join('  |  ');
  const runsEl = document.getElementById('runs');
  runsEl.style.gridTemplateColumns = 'repeat(' + Math.min(runs.length, 3) + ', minmax(0, 1fr))';

  const bounds = worldBounds();

  for (const r of runs) {
    const section = el('section', 'run');
    section.dataset.run = String(r.index);
    section.append(el('h2', null, r.label));
    const s = r.summary;
    section.append(
      el(
        'div',
        'meta',
        [
          r.dir,
          'min clearance ' + fmt(s.min_clearance_m, 3) + ' m',
          count(s.contacts, 'contact'),
          count(s.intrusions, 'intrusion'),
          'safe distance ' + fmt(r.safeM, 2) + ' m',
          r.ssmM !== null ? 'SSM distance ' + fmt(r.ssmM, 2) + ' m' : null,
        ]
          .filter(Boolean)
          .join(' · '),
      ),
    );
    if (!r.g.from_scenario) {
      section.append(
        el('div', 'note', 'Drawn without the scenario (view --scenario FILE): no walls or boxes, default radii.'),
      );
    }
    r.scene = el('canvas', 'scene');
    r.scene.setAttribute('aria-label', 'Top-down scene of ' + r.label);
    section.append(r.scene);
    const legend = el('div', 'legend');
    const item = (color, text) => {
      const span = el('span');
      const dot = el('i');
      dot.style.background = color;
      span.append(dot, text);
      legend.append(span);
    };
    item(COLORS.robotFill, 'robot (arm tip purple)');
    item(COLORS.personFill, 'person');
    item(COLORS.inside, 'echo inside safe distance');
    item(COLORS.outside, 'echo outside');
    item(COLORS.noEcho, 'no echo');
    item(COLORS.contact, 'contact');
    section.append(legend);
    r.readout = el('div', 'readout');
    section.append(r.readout);
    r.plots = el('canvas', 'plots');
    r.plots.setAttribute('aria-label', 'Clearance, arm tilt and base speed over time; click to seek');
    r.plots.addEventListener('click', (ev) => {
      const box = r.plots.getBoundingClientRect();
      const p = r.plotLayout;
      const t = ((ev.clientX - box.left - p.left) / p.width) * endS;
      seek(Math.min(endS, Math.max(0, t)));
    });
    section.append(r.plots);
    r.list = el('ol', 'events');
    r.list.setAttribute('aria-label', 'Events of ' + r.label);
    // one string and one listener for the whole list: a long run has thousands of events,
    // and element-by-element building was the largest part of the page's load time
    const escape = (text) => text.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
    r.list.innerHTML = r.events
      .map((e, k) => `<li class="kind-${e.kind}"><a href="#t=${e.t}" data-t="${e.t}" data-k="${k}">${e.t.toFixed(2)} s · ${escape(e.text)}</a></li>`)
      .join('');
    r.items = Array.from(r.list.children);
    r.list.addEventListener('click', (ev) => {
      const a = ev.target.closest('a[data-k]');
      if (!a) return;
      ev.preventDefault();
      pause();
      seek(r.events[Number(a.dataset.k)].t);
    });
    if (r.events.length === 0) r.list.append(el('li', null, 'no events'));
    section.append(r.list);
    r.currentEvent = -1;
    runsEl.append(section);
  }

  // One world window for every run, so side-by-side scenes share a scale.
  function worldBounds() {
    let x0 = Infinity;
    let y0 = Infinity;
    let x1 = -Infinity;
    let y1 = -Infinity;
    const add = (x, y, m) => {
      x0 = Math.min(x0, x - m);
      x1 = Math.max(x1, x + m);
      y0 = Math.min(y0, y - m);
      y1 = Math.max(y1, y + m);
    };
    for (const r of runs) {
      const reach = r.g.base_radius_m + r.safeM + 0.15;
      for (let i = 0; i < r.n; i += 10) add(r.x[i], r.y[i], reach);
      add(r.x[r.n - 1], r.y[r.n - 1], reach);
      for (const p of r.people) {
        for (let i = 0; i < r.n; i += 10) add(p.x[i], p.y[i], p.radius + 0.15);
      }
      for (const b of r.g.boxes) {
        add(b[0], b[1], 0.1);
        add(b[2], b[3], 0.1);
      }
    }
    return { x0, y0, x1, y1 };
  }

  // ---- scene ------------------------------------------------------------------------------

  function sizeCanvas(canvas, cssW, cssH) {
    const dpr = window.devicePixelRatio || 1;
    canvas.style.height = cssH + 'px';
    canvas.width = Math.round(cssW * dpr);
    canvas.height = Math.round(cssH * dpr);
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return ctx;
  }

  function layoutScene(r) {
    const cssW = r.scene.clientWidth || 400;
    const bw = bounds.x1 - bounds.x0;
    const bh = bounds.y1 - bounds.y0;
    const maxH = Math.max(240, window.innerHeight * 0.62);
    const cssH = Math.round(Math.min(maxH, (cssW * bh) / bw));
    r.ctx = sizeCanvas(r.scene, cssW, cssH);
    const s = Math.min(cssW / bw, cssH / bh);
    const ox = (cssW - bw * s) / 2;
    const oy = (cssH - bh * s) / 2;
    r.view = { s, ox, oy, w: cssW, h: cssH };
    r.px = (x) => ox + (x - bounds.x0) * s;
    r.py = (y) => oy + (bounds.y1 - y) * s;
    r.sceneStatic = drawSceneStatic(r);
  }

  function offscreen(canvas) {
    const c = document.createElement('canvas');
    c.width = canvas.width;
    c.height = canvas.height;
    const ctx = c.getContext('2d');
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return { c, ctx };
  }

  function drawSceneStatic(r) {
    const { c, ctx } = offscreen(r.scene);
    const v = r.view;
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, v.w, v.h);
    // grid: 0.5 m, labelled every metre
    const gx0 = Math.floor(bounds.x0 * 2) / 2;
    const gy0 = Math.floor(bounds.y0 * 2) / 2;
    ctx.lineWidth = 1;
    const labels = []; // drawn after the boxes, so a wall never hides a scale
    for (let gx = gx0; gx <= bounds.x1 + 1e-9; gx += 0.5) {
      const major = Math.abs(gx - Math.round(gx)) < 1e-6;
      ctx.strokeStyle = major ? COLORS.gridMajor : COLORS.grid;
      ctx.beginPath();
      ctx.moveTo(Math.round(r.px(gx)) + 0.5, 0);
      ctx.lineTo(Math.round(r.px(gx)) + 0.5, v.h);
      ctx.stroke();
      if (major) labels.push([Math.round(gx) + ' m', r.px(gx) + 3, v.h - 4]);
    }
    for (let gy = gy0; gy <= bounds.y1 + 1e-9; gy += 0.5) {
      const major = Math.abs(gy - Math.round(gy)) < 1e-6;
      ctx.strokeStyle = major ? COLORS.gridMajor : COLORS.grid;
      ctx.beginPath();
      ctx.moveTo(0, Math.round(r.py(gy)) + 0.5);
      ctx.lineTo(v.w, Math.round(r.py(gy)) + 0.5);
      ctx.stroke();
      if (major) labels.push([Math.round(gy) + ' m', 3, r.py(gy) - 3]);
    }
    // boxes and walls
    for (const b of r.g.boxes) {
      ctx.fillStyle = COLORS.box;
      ctx.strokeStyle = COLORS.boxEdge;
      const x = r.px(b[0]);
      const y = r.py(b[3]);
      ctx.fillRect(x, y, (b[2] - b[0]) * v.s, (b[3] - b[1]) * v.s);
      ctx.strokeRect(x, y, (b[2] - b[0]) * v.s, (b[3] - b[1]) * v.s);
    }
    ctx.font = '10px system-ui, sans-serif';
    for (const [text, x, y] of labels) {
      const w = ctx.measureText(text).width;
      ctx.fillStyle = 'rgba(255, 255, 255, 0.8)';
      ctx.fillRect(x - 1, y - 9, w + 2, 11);
      ctx.fillStyle = COLORS.gridLabel;
      ctx.fillText(text, x, y);
    }
    // whole paths, faint, with a dot every step (1 s)
    const path = (xs, ys, color) => {
      ctx.strokeStyle = color;
      ctx.globalAlpha = 0.3;
      ctx.lineWidth = 1;
      polyline(ctx, r, xs, ys, 0, r.n - 1);
      ctx.stroke();
      ctx.fillStyle = color;
      for (let k = 0; k * STEP_S <= r.endS + 1e-9; ++k) {
        const i = rowAt(r, k * STEP_S);
        ctx.beginPath();
        ctx.arc(r.px(xs[i]), r.py(ys[i]), 1.8, 0, 2 * Math.PI);
        ctx.fill();
      }
      ctx.globalAlpha = 1;
    };
    path(r.x, r.y, COLORS.robotPath);
    for (const p of r.people) path(p.x, p.y, COLORS.personPath);
    return c;
  }

  function trail(r, xs, ys, i, color, width) {
    const ctx = r.ctx;
    const i0 = rowAt(r, r.t[i] - TRAIL_S);
    if (i <= i0) return;
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.lineJoin = 'round';
    polyline(ctx, r, xs, ys, i0, i);
    ctx.stroke();
  }

  // Path of rows i0..i1 as one canvas path, leaving out points within half a pixel of the
  // last one kept: a body standing still for minutes adds nothing to draw.
  function polyline(ctx, r, xs, ys, i0, i1) {
    let lx = r.px(xs[i0]);
    let ly = r.py(ys[i0]);
    ctx.beginPath();
    ctx.moveTo(lx, ly);
    for (let j = i0 + 1; j <= i1; ++j) {
      const x = r.px(xs[j]);
      const y = r.py(ys[j]);
      if (Math.abs(x - lx) + Math.abs(y - ly) >= 0.5 || j === i1) {
        ctx.lineTo(x, y);
        lx = x;
        ly = y;
      }
    }
  }

  function drawScene(r, i) {
    const ctx = r.ctx;
    const g = r.g;
    const s = r.view.s;
    ctx.drawImage(r.sceneStatic, 0, 0, r.view.w, r.view.h);
    const x = r.x[i];
    const y = r.y[i];
    const h = r.heading[i];
    const cx = r.px(x);
    const cy = r.py(y);
    const deg = Math.PI / 180;
    // canvas angles run clockwise (y down): a world angle a is -a on the canvas
    // the last TRAIL_S seconds, lighter than the bodies so a heading never reads as a trail
    ctx.globalAlpha = 0.55;
    trail(r, r.x, r.y, i, COLORS.robotPath, 1.5);
    for (const p of r.people) trail(r, p.x, p.y, i, COLORS.personPath, 1.5);
    ctx.globalAlpha = 1;

    // sensor cones with the latest reading as an arc
    const half = (g.cone_deg / 2) * deg;
    for (let k = 0; k < r.sensors.length; ++k) {
      const a = h + g.sensor_bearings_deg[k] * deg;
      const sx = r.px(x + g.ring_radius_m * Math.cos(a));
      const sy = r.py(y + g.ring_radius_m * Math.sin(a));
      const range = r.sensors[k][i];
      const echo = Number.isFinite(range);
      const color = !echo ? COLORS.noEcho : range < r.safeM ? COLORS.inside : COLORS.outside;
      const reach = (echo ? range : Math.min(g.max_range_m, 1.0)) * s;
      ctx.fillStyle = color;
      ctx.globalAlpha = echo ? 0.12 : 0.06;
      ctx.beginPath();
      ctx.moveTo(sx, sy);
      ctx.arc(sx, sy, reach, -a - half, -a + half);
      ctx.closePath();
      ctx.fill();
      ctx.globalAlpha = 1;
      ctx.strokeStyle = color;
      if (echo) {
        ctx.lineWidth = 3;
        ctx.beginPath();
        ctx.arc(sx, sy, reach, -a - half, -a + half);
        ctx.stroke();
      } else {
        ctx.lineWidth = 1;
        ctx.setLineDash([3, 3]);
        ctx.beginPath();
        ctx.arc(sx, sy, reach, -a - half, -a + half);
        ctx.stroke();
        ctx.setLineDash([]);
      }
      ctx.fillStyle = color;
      ctx.beginPath();
      ctx.arc(sx, sy, 3, 0, 2 * Math.PI);
      ctx.fill();
    }

    // safe-distance circle (from the rim) and the SSM distance when the run has one
    const ring = (radius, color, dash) => {
      ctx.strokeStyle = color;
      ctx.lineWidth = 1.2;
      ctx.setLineDash(dash);
      ctx.beginPath();
      ctx.arc(cx, cy, radius * s, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([]);
    };
    ring(g.base_radius_m + r.safeM, COLORS.safe, [6, 4]);
    if (r.ssmM !== null) ring(g.base_radius_m + r.ssmM, COLORS.ssm, [2, 3]);

    // robot disc, heading, wheels with their drive directions
    const inContact = r.clearance[i] <= 0;
    ctx.fillStyle = COLORS.robotFill;
    ctx.strokeStyle = inContact ? COLORS.contact : COLORS.robotEdge;
    ctx.lineWidth = inContact ? 3 : 1.5;
    ctx.beginPath();
    ctx.arc(cx, cy, g.base_radius_m * s, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    ctx.strokeStyle = COLORS.robotEdge;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(cx, cy);
    ctx.lineTo(cx + g.base_radius_m * s * Math.cos(-h), cy + g.base_radius_m * s * Math.sin(-h));
    ctx.stroke();
    for (let w = 0; w < g.wheel_dirs_deg.length; ++w) {
      const d = h + g.wheel_dirs_deg[w] * deg; // drive direction
      const at = d - Math.PI / 2; // wheel i sits a quarter turn behind its drive direction
      const wx = cx + g.wheel_radius_m * s * Math.cos(-at);
      const wy = cy + g.wheel_radius_m * s * Math.sin(-at);
      const len = Math.max(6, 0.07 * s);
      ctx.save();
      ctx.translate(wx, wy);
      ctx.rotate(-d);
      ctx.fillStyle = COLORS.wheel;
      ctx.fillRect(-len / 2, -Math.max(2, 0.015 * s), len, 2 * Math.max(2, 0.015 * s));
      const cmd = r.wheels[w][i];
      if (cmd !== 0) {
        // arrow along the commanded sense, length by the command
        const tip = (len / 2 + 8) * Math.sign(cmd);
        ctx.strokeStyle = COLORS.wheel;
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.moveTo(0, 0);
        ctx.lineTo(tip, 0);
        ctx.lineTo(tip - 4 * Math.sign(cmd), -3);
        ctx.moveTo(tip, 0);
        ctx.lineTo(tip - 4 * Math.sign(cmd), 3);
        ctx.stroke();
      }
      ctx.restore();
    }

    // arm: a line from the base centre to the tip's ground projection
    const tx = r.px(r.tipX[i]);
    const ty = r.py(r.tipY[i]);
    ctx.strokeStyle = COLORS.arm;
    ctx.lineWidth = 2.5;
    ctx.beginPath();
    ctx.moveTo(cx, cy);
    ctx.lineTo(tx, ty);
    ctx.stroke();
    ctx.fillStyle = COLORS.arm;
    ctx.beginPath();
    ctx.arc(tx, ty, 4, 0, 2 * Math.PI);
    ctx.fill();

    // people: body, heading (direction of travel), label
    for (let k = 0; k < r.people.length; ++k) {
      const p = r.people[k];
      const hx = r.px(p.x[i]);
      const hy = r.py(p.y[i]);
      const rad = p.radius * s;
      ctx.fillStyle = COLORS.personFill;
      ctx.strokeStyle = COLORS.personEdge;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.arc(hx, hy, rad, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
      const j = rowAt(r, r.t[i] - HEADING_WINDOW_S);
      const dx = p.x[i] - p.x[j];
      const dy = p.y[i] - p.y[j];
      if (Math.hypot(dx, dy) > 0.005) {
        const a = Math.atan2(dy, dx);
        const ux = Math.cos(-a);
        const uy = Math.sin(-a);
        ctx.strokeStyle = COLORS.personEdge;
        ctx.lineWidth = 2;
        const ex = hx + ux * (rad + 10);
        const ey = hy + uy * (rad + 10);
        ctx.beginPath();
        ctx.moveTo(hx + ux * rad * 0.45, hy + uy * rad * 0.45);
        ctx.lineTo(ex, ey);
        // arrowhead: two strokes at +-150 deg from the direction of travel
        for (const turn of [2.6, -2.6]) {
          ctx.moveTo(ex, ey);
          ctx.lineTo(ex + 6 * Math.cos(-a + turn), ey + 6 * Math.sin(-a + turn));
        }
        ctx.stroke();
      }
      ctx.fillStyle = COLORS.personEdge;
      ctx.font = '600 11px system-ui, sans-serif';
      ctx.fillText('h' + (k + 1), hx + rad * 0.75 + 2, hy - rad * 0.75 - 2);
    }

    // contacts so far: a cross on the rim towards the nearest person
    for (const c of r.contacts) {
      if (c.t > r.t[i]) break;
      const m = contactPoint(r, c.row);
      const mx = r.px(m[0]);
      const my = r.py(m[1]);
      ctx.strokeStyle = COLORS.contact;
      ctx.lineWidth = 2.5;
      ctx.beginPath();
      ctx.moveTo(mx - 6, my - 6);
      ctx.lineTo(mx + 6, my + 6);
      ctx.moveTo(mx + 6, my - 6);
      ctx.lineTo(mx - 6, my + 6);
      ctx.stroke();
    }
  }

  function contactPoint(r, i) {
    let best = null;
    let bestGap = Infinity;
    for (const p of r.people) {
      const gap = Math.hypot(p.x[i] - r.x[i], p.y[i] - r.y[i]) - p.radius;
      if (gap < bestGap) {
        bestGap = gap;
        best = p;
      }
    }
    const a = Math.atan2(best.y[i] - r.y[i], best.x[i] - r.x[i]);
    return [r.x[i] + r.g.base_radius_m * Math.cos(a), r.y[i] + r.g.base_radius_m * Math.sin(a)];
  }

  // ---- plots ------------------------------------------------------------------------------

  function layoutPlots(r) {
    const cssW = r.plots.clientWidth || 400;
    const strip = 74;
    const gap = 14;
    const cssH = 3 * strip + 2 * gap + 22;
    r.plotCtx = sizeCanvas(r.plots, cssW, cssH);
    const left = 46;
    const right = 8;
    r.plotLayout = {
      left,
      width: cssW - left - right,
      w: cssW,
      h: cssH,
      strips: [0, 1, 2].map((k) => ({ top: 4 + k * (strip + gap), height: strip })),
    };
    r.plotStatic = drawPlotsStatic(r);
  }

  // Min/max of `values` per pixel column, drawn as one path: exact at any zoom, cheap for
  // 60 000 rows.
  function curve(ctx, r, values, x0, width, yOf, color) {
    const cols = Math.max(1, Math.floor(width));
    const lo = new Float64Array(cols).fill(Infinity);
    const hi = new Float64Array(cols).fill(-Infinity);
    const first = new Float64Array(cols).fill(NaN);
    const last = new Float64Array(cols).fill(NaN);
    for (let i = 0; i < r.n; ++i) {
      const v = values[i];
      if (!Number.isFinite(v)) continue;
      const c = Math.min(cols - 1, Math.floor((r.t[i] / endS) * cols));
      if (Number.isNaN(first[c])) first[c] = v;
      last[c] = v;
      if (v < lo[c]) lo[c] = v;
      if (v > hi[c]) hi[c] = v;
    }
    ctx.strokeStyle = color;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    let started = false;
    for (let c = 0; c < cols; ++c) {
      if (Number.isNaN(first[c])) continue;
      const px = x0 + c + 0.5;
      if (!started) ctx.moveTo(px, yOf(first[c]));
      else ctx.lineTo(px, yOf(first[c]));
      ctx.lineTo(px, yOf(lo[c]));
      ctx.lineTo(px, yOf(hi[c]));
      ctx.lineTo(px, yOf(last[c]));
      started = true;
    }
    ctx.stroke();
  }

  function shade(ctx, r, p, strip, flag, color) {
    ctx.fillStyle = color;
    let from = -1;
    for (let i = 0; i <= r.n; ++i) {
      const on = i < r.n && flag(i);
      if (on && from < 0) from = i;
      if (!on && from >= 0) {
        const x0 = p.left + (r.t[from] / endS) * p.width;
        const x1 = p.left + (r.t[Math.min(i, r.n - 1)] / endS) * p.width;
        ctx.fillRect(x0, strip.top, Math.max(1, x1 - x0), strip.height);
        from = -1;
      }
    }
  }

  function drawPlotsStatic(r) {
    const { c, ctx } = offscreen(r.plots);
    const p = r.plotLayout;
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, p.w, p.h);
    let maxClear = r.safeM * 1.5;
    let minClear = 0;
    let maxSpeed = 0.25;
    for (let i = 0; i < r.n; ++i) {
      maxClear = Math.max(maxClear, r.clearance[i]);
      minClear = Math.min(minClear, r.clearance[i]);
      maxSpeed = Math.max(maxSpeed, r.speed[i]);
    }
    const clearCap = Math.max(2.5, r.safeM * 2); // far-away people would flatten the plot
    // a cut-off curve runs flat along the top: say so, or it reads as a constant clearance
    const clearName = maxClear > clearCap ? 'clearance, m (cut off above ' + clearCap.toFixed(1) + ')' : 'clearance, m';
    maxClear = Math.min(maxClear, clearCap);
    const specs = [
      { values: r.clearance, lo: minClear, hi: maxClear, color: COLORS.clearance, name: clearName, digits: 1 },
      { values: r.tilt, lo: 0, hi: 50, color: COLORS.tilt, name: 'arm tilt, deg', digits: 0 },
      { values: r.speed, lo: 0, hi: maxSpeed * 1.1, color: COLORS.speed, name: 'base speed, m/s', digits: 2 },
    ];
    ctx.font = '10px system-ui, sans-serif';
    specs.forEach((spec, k) => {
      const strip = p.strips[k];
      const yOf = (v) =>
        strip.top + strip.height - ((Math.min(spec.hi, Math.max(spec.lo, v)) - spec.lo) / (spec.hi - spec.lo)) * strip.height;
      spec.yOf = yOf;
      if (k === 0) shade(ctx, r, p, strip, (i) => r.clearance[i] < r.safeM, COLORS.unsafeShade);
      if (k === 1) shade(ctx, r, p, strip, (i) => r.reacting[i] > 0, COLORS.reactShade);
      ctx.strokeStyle = COLORS.gridMajor;
      ctx.lineWidth = 1;
      ctx.strokeRect(p.left + 0.5, strip.top + 0.5, p.width, strip.height);
      ctx.fillStyle = COLORS.gridLabel;
      ctx.textAlign = 'right';
      ctx.fillText(spec.hi.toFixed(spec.digits), p.left - 4, strip.top + 9);
      ctx.fillText(spec.lo.toFixed(spec.digits), p.left - 4, strip.top + strip.height);
      ctx.textAlign = 'left';
      ctx.fillStyle = spec.color;
      ctx.fillText(spec.name, p.left + 4, strip.top + 11);
      if (k === 0) {
        ctx.strokeStyle = COLORS.safe;
        ctx.setLineDash([5, 4]);
        ctx.beginPath();
        ctx.moveTo(p.left, yOf(r.safeM));
        ctx.lineTo(p.left + p.width, yOf(r.safeM));
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.fillStyle = COLORS.safe;
        ctx.textAlign = 'right';
        ctx.fillText('safe ' + r.safeM.toFixed(2), p.left + p.width - 4, yOf(r.safeM) - 3);
        ctx.textAlign = 'left';
        if (minClear < 0) {
          ctx.strokeStyle = COLORS.contact;
          ctx.beginPath();
          ctx.moveTo(p.left, yOf(0));
          ctx.lineTo(p.left + p.width, yOf(0));
          ctx.stroke();
        }
      }
      curve(ctx, r, spec.values, p.left, p.width, yOf, spec.color);
    });
    r.plotSpecs = specs;
    // time axis: seconds, with about ten labels
    const every = Math.max(1, Math.ceil(endS / 10));
    const bottom = p.strips[2].top + p.strips[2].height;
    ctx.fillStyle = COLORS.gridLabel;
    ctx.textAlign = 'center';
    for (let t = 0; t <= endS + 1e-9; t += every) {
      const x = p.left + (t / endS) * p.width;
      ctx.fillRect(x, bottom, 1, 4);
      ctx.fillText(t + (t === 0 ? ' s' : ''), x, bottom + 14);
    }
    ctx.textAlign = 'left';
    return c;
  }

  function drawPlots(r, i) {
    const ctx = r.plotCtx;
    const p = r.plotLayout;
    ctx.drawImage(r.plotStatic, 0, 0, p.w, p.h);
    const x = p.left + (state.t / endS) * p.width;
    ctx.strokeStyle = COLORS.cursor;
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(x + 0.5, p.strips[0].top);
    ctx.lineTo(x + 0.5, p.strips[2].top + p.strips[2].height);
    ctx.stroke();
    r.plotSpecs.forEach((spec) => {
      const v = spec.values[i];
      if (!Number.isFinite(v)) return;
      ctx.fillStyle = spec.color;
      ctx.beginPath();
      ctx.arc(x + 0.5, spec.yOf(v), 3, 0, 2 * Math.PI);
      ctx.fill();
    });
  }

  // ---- clock and controls -----------------------------------------------------------------

  const playBtn = document.getElementById('play');
  const speedSel = document.getElementById('speed');
  const slider = document.getElementById('slider');
  const timeOut = document.getElementById('time');
  slider.max = String(endS);

  const stepOf = (t) => Math.floor(t / STEP_S + 1e-9) + 1; // step 1 at t = 0
  const totalSteps = stepOf(endS);

  function render() {
    const t0 = performance.now();
    for (const r of runs) {
      const i = rowAt(r, state.t);
      r.row = i;
      drawScene(r, i);
      drawPlots(r, i);
      const c = r.clearance[i];
      r.readout.innerHTML = '';
      const part = (text, cls) => r.readout.append(el('span', cls, text));
      part('row ' + (i + 1) + ' of ' + r.n);
      part('clearance ' + fmt(c, 3) + ' m', c < r.safeM ? 'unsafe' : null);
      part('arm ' + (r.reacting[i] > 0 ? 'reacting' : 'upright') + ' (' + fmt(r.tilt[i], 0) + '°)');
      part('base ' + fmt(r.speed[i], 2) + ' m/s');
      // the last event at or before now
      let k = -1;
      for (let e = 0; e < r.events.length && r.events[e].t <= state.t + 1e-9; ++e) k = e;
      if (k !== r.currentEvent) {
        if (r.currentEvent >= 0) r.items[r.currentEvent].classList.remove('current');
        if (k >= 0) {
          const li = r.items[k];
          li.classList.add('current');
          // keep it in view inside the list, without scrolling the page
          const top = li.offsetTop - r.list.offsetTop; // both offsets share an offsetParent
          if (top < r.list.scrollTop || top + li.offsetHeight > r.list.scrollTop + r.list.clientHeight) {
            r.list.scrollTop = Math.max(0, top - r.list.clientHeight / 2);
          }
        }
        r.currentEvent = k;
      }
    }
    timeOut.textContent =
      't = ' + state.t.toFixed(2) + ' s of ' + endS.toFixed(2) + ' · step ' + stepOf(state.t) + ' of ' + totalSteps;
    slider.value = String(state.t);
    playBtn.textContent = state.playing ? 'Pause' : 'Play';
    playBtn.classList.toggle('playing', state.playing);
    const ms = performance.now() - t0;
    state.drawMs.push(ms);
    if (state.drawMs.length > 600) state.drawMs.shift();
  }

  let frameRequested = false;
  function requestFrame() {
    if (!frameRequested) {
      frameRequested = true;
      requestAnimationFrame(frame);
    }
  }

  function frame(now) {
    frameRequested = false;
    if (state.playing) {
      const dt = state.lastFrameMs ? (now - state.lastFrameMs) / 1000 : 0;
      state.lastFrameMs = now;
      state.t = Math.min(endS, state.t + dt * state.speed);
      if (state.t >= endS) state.playing = false;
      state.frames++;
    }
    render();
    if (state.playing) requestFrame();
  }

  function seek(t) {
    state.t = Math.min(endS, Math.max(0, t));
    requestFrame();
  }
  function play() {
    if (state.t >= endS) state.t = 0;
    state.playing = true;
    state.lastFrameMs = 0;
    requestFrame();
  }
  function pause() {
    state.playing = false;
    requestFrame();
  }
  function setSpeed(v) {
    state.speed = v;
    speedSel.value = String(v);
  }
  // one log period on the row grid: to the next (or previous) row time
  function stepRows(dir) {
    const k = Math.round(state.t / logPeriodS);
    const onGrid = Math.abs(k * logPeriodS - state.t) < 1e-6; // off the grid after play or a seek
    const next = onGrid ? k + dir : dir > 0 ? Math.ceil(state.t / logPeriodS) : Math.floor(state.t / logPeriodS);
    pause();
    seek(next * logPeriodS);
  }
  function jumpEvent(dir) {
    const eps = 1e-6;
    let target = null;
    if (dir > 0) target = allEventTimes.find((t) => t > state.t + eps);
    else for (const t of allEventTimes) if (t < state.t - eps) target = t;
    if (target !== undefined && target !== null) {
      pause();
      seek(target);
    }
  }

  playBtn.addEventListener('click', () => (state.playing ? pause() : play()));
  speedSel.addEventListener('change', () => setSpeed(Number(speedSel.value)));
  slider.addEventListener('input', () => seek(Number(slider.value)));
  document.getElementById('step-back').addEventListener('click', () => stepRows(-1));
  document.getElementById('step-forward').addEventListener('click', () => stepRows(1));
  document.getElementById('prev-event').addEventListener('click', () => jumpEvent(-1));
  document.getElementById('next-event').addEventListener('click', () => jumpEvent(1));
  document.addEventListener('keydown', (ev) => {
    if (ev.target instanceof HTMLSelectElement || ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const key = ev.key;
    let handled = true;
    if (key === ' ') state.playing ? pause() : play();
    else if (key === 'ArrowRight') ev.shiftKey ? (pause(), seek(state.t + 1)) : stepRows(1);
    else if (key === 'ArrowLeft') ev.shiftKey ? (pause(), seek(state.t - 1)) : stepRows(-1);
    else if (key === 'PageDown' || key === 'n') jumpEvent(1);
    else if (key === 'PageUp' || key === 'p') jumpEvent(-1);
    else if (key === 'Home') seek(0);
    else if (key === 'End') seek(endS);
    else if (key === '+' || key === '=') setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, SPEEDS.indexOf(state.speed) + 1)]);
    else if (key === '-') setSpeed(SPEEDS[Math.max(0, SPEEDS.indexOf(state.speed) - 1)]);
    else handled = false;
    if (handled) ev.preventDefault();
  });

  function layout() {
    for (const r of runs) {
      layoutScene(r);
      layoutPlots(r);
    }
    render();
  }
  let resizeTimer = 0;
  window.addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(layout, 100);
  });
  layout();
  performance.mark('hribench:drawn');
  state.readyMs = performance.now(); // since navigation start: the page's load time

  // ---- for tests and scripts --------------------------------------------------------------

  window.hribenchViewer = {
    /// The clock and what each run's scene shows now; px/py are CSS pixels from the scene
    /// canvas's top-left corner.
    state() {
      return {
        t: state.t,
        end_s: endS,
        step: stepOf(state.t),
        steps: totalSteps,
        playing: state.playing,
        speed: state.speed,
        frames: state.frames,
        ready_ms: state.readyMs,
        colors: COLORS,
        runs: runs.map((r) => {
          const i = r.row;
          return {
            label: r.label,
            row: i,
            t_row: r.t[i],
            robot: { x: r.x[i], y: r.y[i], heading_rad: r.heading[i], px: r.px(r.x[i]), py: r.py(r.y[i]), radius_px: r.g.base_radius_m * r.view.s },
            arm_tip: { x: r.tipX[i], y: r.tipY[i], px: r.px(r.tipX[i]), py: r.py(r.tipY[i]) },
            people: r.people.map((p) => ({ x: p.x[i], y: p.y[i], radius_m: p.radius, px: r.px(p.x[i]), py: r.py(p.y[i]) })),
            clearance_m: r.clearance[i],
            plot: { left: r.plotLayout.left, width: r.plotLayout.width },
            events: r.events.length,
            current_event: r.currentEvent,
          };
        }),
      };
    },
    /// World metres to scene-canvas CSS pixels for run `k`.
    toPixel(k, x, y) {
      return { px: runs[k].px(x), py: runs[k].py(y) };
    },
    seek,
    play,
    pause,
    setSpeed,
    /// Milliseconds spent drawing each of the last frames (at most 600).
    drawTimes() {
      return state.drawMs.slice();
    },
  };
})();
