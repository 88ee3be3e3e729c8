/* The run report's interactive replay: a top-down canvas of the run (map, ego, expert, road users,
 * plan and proposals, stop lines, markers) with a time slider, play/pause/step/speed, pan (drag),
 * zoom (wheel) and ego-follow, and linked time-series plots whose cursor follows the replay.
 * Reads the JSON of the page's "rv-data" script element (cosim/reports/replay_data.py: ints in the units of
 * data.units, null for missing, ragged lists cut by offsets). No network, no libraries.
 * Draws only what is in view; the plots are drawn once and only their cursor moves.
 * Test hooks: window.rvViewer, and the map canvas's data-step / data-ego-* attributes. */
(function () {
  "use strict";
  var root = document.getElementById("rv");
  var src = document.getElementById("rv-data");
  if (!root || !src) return;
  var raw = JSON.parse(src.textContent);
  var U = raw.units, C = raw.colours, T = raw.n, DT = raw.dt;
  var HOLD_S = 1.0;  // [s] logged proposals stay on show this long after their planning step
  var MARK = {takeover: "\u25BC", collision: "\u2716", ttc: "\u25C6", event: "\u25CF"};
  var MARK_COLOUR = {takeover: "#000000", collision: "#d62728", ttc: "#ff7f0e", event: "#2ca02c"};

  // ---- decoding ------------------------------------------------------------------------------
  function num(a, unit) {
    var out = new Float64Array(a ? a.length : 0);
    for (var i = 0; i < out.length; i++) out[i] = a[i] === null ? NaN : a[i] * unit;
    return out;
  }
  function ints(a) { return Int32Array.from(a || []); }
  function shapes(r, unit) {
    var out = [], x = num(r.x, unit), y = num(r.y, unit);
    for (var k = 0; k + 1 < r.start.length; k++) {
      var a = r.start[k], b = r.start[k + 1], x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
      for (var j = a; j < b; j++) {
        x0 = Math.min(x0, x[j]); x1 = Math.max(x1, x[j]); y0 = Math.min(y0, y[j]); y1 = Math.max(y1, y[j]);
      }
      out.push({x: x.subarray(a, b), y: y.subarray(a, b), box: [x0, y0, x1, y1]});
    }
    return out;
  }
  var t = num(raw.t, U.time);
  var ego = {x: num(raw.ego.x, U.pos), y: num(raw.ego.y, U.pos), yaw: num(raw.ego.yaw, U.yaw),
             v: num(raw.ego.v, U.value), mode: ints(raw.ego.mode), length: raw.ego.length, width: raw.ego.width};
  var ex = raw.expert && {x: num(raw.expert.x, U.pos), y: num(raw.expert.y, U.pos), yaw: num(raw.expert.yaw, U.yaw),
                          v: num(raw.expert.v, U.value), length: raw.expert.length, width: raw.expert.width};
  var users = {name: raw.users.name, kind: raw.users.kind, length: num(raw.users.length, U.pos),
               width: num(raw.users.width, U.pos)};
  var ag = {start: ints(raw.agents.start), user: ints(raw.agents.user), x: num(raw.agents.x, U.pos),
            y: num(raw.agents.y, U.pos), yaw: num(raw.agents.yaw, U.yaw), v: num(raw.agents.v, U.value)};
  var plan = {step: ints(raw.plan.step), start: ints(raw.plan.start), x: num(raw.plan.x, U.pos), y: num(raw.plan.y, U.pos)};
  var pr = raw.proposals;
  var props = {step: ints(pr.step), start: ints(pr.start), chosen: ints(pr.chosen), safe: ints(pr.safe),
               pstart: ints(pr.pstart), x: num(pr.x, U.proposal), y: num(pr.y, U.proposal)};
  var sg = {x: num(raw.signals.x, U.pos), y: num(raw.signals.y, U.pos), hd: num(raw.signals.heading, U.yaw),
            tls: raw.signals.tls, state: raw.signals.state};
  var map = {lanes: shapes(raw.map.lanes, U.pos), laneW: num(raw.map.lanes.width, U.pos),
             junctions: shapes(raw.map.junctions, U.pos), crosswalks: shapes(raw.map.crosswalks, U.pos),
             bays: shapes(raw.map.bays, U.pos), bayW: num(raw.map.bays.width, U.pos), route: shapes(raw.route, U.pos)};
  var S = raw.series, B = raw.bounds;
  var series = {};
  ["limit", "lon_accel", "lat_accel", "jerk_lon", "jerk", "ttc", "gap"].forEach(function (k) { series[k] = num(S[k], U.value); });
  var markers = raw.markers || [];
  var t0 = T ? t[0] : 0, t1 = T ? t[T - 1] : 1, span = Math.max(t1 - t0, DT);

  function paths(list, closed) {
    list.forEach(function (s) {
      var p = new Path2D();
      for (var j = 0; j < s.x.length; j++) (j ? p.lineTo(s.x[j], s.y[j]) : p.moveTo(s.x[j], s.y[j]));
      if (closed) p.closePath();
      s.path = p;
    });
  }
  paths(map.lanes, false); paths(map.junctions, true); paths(map.crosswalks, true); paths(map.bays, false);
  paths(map.route, false);

  // the last index of sorted array a with a[k] <= v, -1 when none
  function lastAtMost(a, v) {
    var lo = 0, hi = a.length;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (a[mid] <= v) lo = mid + 1; else hi = mid; }
    return lo - 1;
  }
  function stepAt(time) { return Math.max(0, Math.min(T - 1, lastAtMost(t, time + 1e-6))); }

  // ---- DOM ------------------------------------------------------------------------------------
  function el(tag, cls, parent, text) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  root.textContent = "";
  root.tabIndex = 0;
  var bar = el("div", "rv-bar", root);
  var bPlay = el("button", "rv-play", bar, "\u25B6"); bPlay.title = "play / pause (space)";
  var bBack = el("button", "rv-back", bar, "\u25C0|"); bBack.title = "one step back (left arrow)";
  var bFwd = el("button", "rv-fwd", bar, "|\u25B6"); bFwd.title = "one step on (right arrow)";
  var selSpeed = el("select", "rv-speed", bar); selSpeed.title = "playback speed";
  [0.25, 0.5, 1, 2, 4, 8, 16].forEach(function (v) {
    var o = el("option", "", selSpeed, v + "\u00D7"); o.value = v; if (v === 1) o.selected = true;
  });
  var slider = el("input", "rv-slider", bar); slider.type = "range"; slider.min = 0; slider.max = Math.max(T - 1, 0);
  slider.step = 1; slider.value = 0; slider.title = "time";
  var timeLabel = el("span", "rv-time", bar);
  function check(label, on) {
    var l = el("label", "", bar), c = el("input", "", l); c.type = "checkbox"; c.checked = on;
    l.appendChild(document.createTextNode(" " + label));
    return c;
  }
  var cFollow = check("follow ego", true);
  var cProps = check("proposals", true);
  var cExpert = ex ? check("expert", true) : null;
  var stage = el("div", "rv-stage", root);
  var canvas = el("canvas", "rv-map", stage);
  var tip = el("div", "rv-tip", stage);
  var legend = el("div", "rv-legend", root);
  [["ego", C.ego], ["expert", C.expert], ["road users", C.agents], ["route", C.route], ["chosen plan", C.plan],
   ["proposals (safe)", C.proposals], ["proposals (rejected)", C.proposals_unsafe], ["stop line r/y/g", C.signal_r],
   ["crosswalk", C.crosswalks], ["bay", C.bays], ["expert drives", C.recovery]].forEach(function (p) {
    if (p[0] === "expert" && !ex) return;
    var s = el("span", "", legend), i = el("i", "", s); i.style.background = p[1];
    s.appendChild(document.createTextNode(p[0]));
  });
  Object.keys(MARK).forEach(function (k) {
    var s = el("span", "", legend), i = el("b", "", s, MARK[k]); i.style.color = MARK_COLOUR[k];
    s.appendChild(document.createTextNode(k === "ttc" ? "min TTC" : k));
  });
  el("div", "rv-help", root, "Drag to pan, wheel to zoom, hover a road user for its id; click a plot or a marker " +
     "to jump there. Keys: space play/pause, arrows step (shift: 1 s).");
  var timeline = el("div", "rv-timeline", root);
  var plotBox = el("div", "rv-plots", root);

  // ---- view state -----------------------------------------------------------------------------
  var st = {step: 0, scale: 6, cx: T ? ego.x[0] : 0, cy: T ? ego.y[0] : 0, playing: false, speed: 1,
            simT: t0, last: 0, W: 0, H: 0, dpr: 1, queued: false};
  var ctx = canvas.getContext("2d");

  function toScreen(x, y) { return [(x - st.cx) * st.scale + st.W / 2, st.H / 2 - (y - st.cy) * st.scale]; }
  function toWorld(px, py) { return [st.cx + (px - st.W / 2) / st.scale, st.cy - (py - st.H / 2) / st.scale]; }
  function nice(v) {
    var p = Math.pow(10, Math.floor(Math.log10(v))), m = v / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  }
  function inView(box, v) { return box[2] >= v[0] && box[0] <= v[2] && box[3] >= v[1] && box[1] <= v[3]; }

  function boxPath(c, x, y, yaw, l, w) {
    var cs = Math.cos(yaw), sn = Math.sin(yaw), hl = l / 2, hw = w / 2;
    c.beginPath();
    c.moveTo(x + cs * hl - sn * hw, y + sn * hl + cs * hw);
    c.lineTo(x + cs * hl + sn * hw, y + sn * hl - cs * hw);
    c.lineTo(x - cs * hl + sn * hw, y - sn * hl - cs * hw);
    c.lineTo(x - cs * hl - sn * hw, y - sn * hl + cs * hw);
    c.closePath();
  }
  function polyline(c, xs, ys, a, b, ox, oy) {
    c.beginPath();
    for (var j = a; j < b; j++) (j > a ? c.lineTo(ox + xs[j], oy + ys[j]) : c.moveTo(ox + xs[j], oy + ys[j]));
  }

  // what is on show at step i
  function planAt(i) {
    var k = lastAtMost(plan.step, i);
    if (k < 0) return -1;
    return (ego.mode[i] === 0 || plan.step[k] === i) ? k : -1;
  }
  function proposalsAt(i) {
    var k = lastAtMost(props.step, i);
    return (k >= 0 && t[i] - t[props.step[k]] < HOLD_S - 1e-9) ? k : -1;
  }

  function drawMap() {
    var c = ctx, i = st.step, s = st.scale, W = st.W, H = st.H, px = 1 / s;
    if (cFollow.checked && T) { st.cx = ego.x[i]; st.cy = ego.y[i]; }
    c.setTransform(st.dpr, 0, 0, st.dpr, 0, 0);
    c.fillStyle = "#fafafa"; c.fillRect(0, 0, W, H);
    if (!T) return;
    var lo = toWorld(0, H), hi = toWorld(W, 0), view = [lo[0], lo[1], hi[0], hi[1]];
    c.setTransform(st.dpr * s, 0, 0, -st.dpr * s, st.dpr * (W / 2 - st.cx * s), st.dpr * (H / 2 + st.cy * s));
    c.lineJoin = "round";
    c.fillStyle = C.junctions;
    map.junctions.forEach(function (j) { if (inView(j.box, view)) c.fill(j.path); });
    c.strokeStyle = C.lanes; c.lineCap = "butt";
    map.lanes.forEach(function (l, k) { if (inView(l.box, view)) { c.lineWidth = map.laneW[k]; c.stroke(l.path); } });
    c.strokeStyle = C.lane_lines; c.lineWidth = 0.6 * px;
    map.lanes.forEach(function (l) { if (inView(l.box, view)) c.stroke(l.path); });
    c.strokeStyle = C.bays; c.globalAlpha = 0.9;
    map.bays.forEach(function (b, k) { if (inView(b.box, view)) { c.lineWidth = map.bayW[k]; c.stroke(b.path); } });
    c.globalAlpha = 1; c.fillStyle = C.crosswalks; c.strokeStyle = C.crosswalk_edge; c.lineWidth = px;
    map.crosswalks.forEach(function (w) { if (inView(w.box, view)) { c.fill(w.path); c.stroke(w.path); } });
    c.strokeStyle = C.route; c.lineWidth = 2 * px;
    map.route.forEach(function (r) { c.stroke(r.path); });
    // stop lines by state
    c.lineWidth = 4 * px;
    for (var l = 0; l < sg.state.length; l++) {
      var ch = sg.state[l].charAt(i);
      if (ch === "-" || ch === "") continue;
      var nx = -Math.sin(sg.hd[l]) * 1.75, ny = Math.cos(sg.hd[l]) * 1.75;
      c.strokeStyle = C["signal_" + ch] || "#000";
      c.beginPath(); c.moveTo(sg.x[l] - nx, sg.y[l] - ny); c.lineTo(sg.x[l] + nx, sg.y[l] + ny); c.stroke();
    }
    // proposals: rejected grey, safe faint purple, the chosen one dashed purple
    var k = cProps.checked ? proposalsAt(i) : -1;
    if (k >= 0) {
      var ox = ego.x[props.step[k]], oy = ego.y[props.step[k]], a = props.start[k], b = props.start[k + 1];
      c.lineWidth = px; c.globalAlpha = raw.proposals_alpha;
      [0, 1].forEach(function (safe) {
        c.strokeStyle = safe ? C.proposals : C.proposals_unsafe;
        for (var p = a; p < b; p++) {
          if (props.safe[p] !== safe || p - a === props.chosen[k]) continue;
          polyline(c, props.x, props.y, props.pstart[p], props.pstart[p + 1], ox, oy); c.stroke();
        }
      });
      c.globalAlpha = 1;
      if (props.chosen[k] >= 0) {
        var q = a + props.chosen[k];
        c.strokeStyle = C.plan; c.lineWidth = 2 * px; c.setLineDash([6 * px, 4 * px]);
        polyline(c, props.x, props.y, props.pstart[q], props.pstart[q + 1], ox, oy); c.stroke();
        c.setLineDash([]);
      }
    }
    // road users
    c.fillStyle = C.agents; c.strokeStyle = C.agents_edge; c.lineWidth = 0.8 * px;
    for (var j = ag.start[i]; j < ag.start[i + 1]; j++) {
      var u = ag.user[j], x = ag.x[j], y = ag.y[j], r = Math.max(users.length[u], users.width[u]);
      if (x + r < view[0] || x - r > view[2] || y + r < view[1] || y - r > view[3]) continue;
      if (users.kind[u] === 1) { c.beginPath(); c.arc(x, y, Math.max(0.35, 3 * px), 0, 2 * Math.PI); }
      else boxPath(c, x, y, ag.yaw[j], users.length[u], users.width[u]);
      c.fill(); c.stroke();
    }
    // expert, ego, plan
    if (ex && (!cExpert || cExpert.checked) && isFinite(ex.x[i])) {
      boxPath(c, ex.x[i], ex.y[i], ex.yaw[i], ex.length, ex.width);
      c.globalAlpha = 0.35; c.fillStyle = C.expert; c.fill(); c.globalAlpha = 1;
      c.strokeStyle = C.expert; c.lineWidth = 1.5 * px; c.stroke();
    }
    boxPath(c, ego.x[i], ego.y[i], ego.yaw[i], ego.length, ego.width);
    c.fillStyle = C.ego; c.fill(); c.strokeStyle = C.ego_edge; c.lineWidth = px; c.stroke();
    var hx = Math.cos(ego.yaw[i]), hy = Math.sin(ego.yaw[i]), f = ego.length / 2 - 0.5;
    c.strokeStyle = "#ffffff"; c.lineWidth = 0.3;
    c.beginPath(); c.moveTo(ego.x[i] + hx * f - hy * ego.width * 0.35, ego.y[i] + hy * f + hx * ego.width * 0.35);
    c.lineTo(ego.x[i] + hx * f + hy * ego.width * 0.35, ego.y[i] + hy * f - hx * ego.width * 0.35); c.stroke();
    var pk = planAt(i);
    if (pk >= 0) {
      c.strokeStyle = C.plan; c.lineWidth = 2 * px;
      polyline(c, plan.x, plan.y, plan.start[pk], plan.start[pk + 1], 0, 0); c.stroke();
    }
    // screen space: markers, axes, scale bar, time
    c.setTransform(st.dpr, 0, 0, st.dpr, 0, 0);
    c.textAlign = "center"; c.textBaseline = "middle"; c.font = "14px sans-serif";
    markers.forEach(function (m) {
      var p = toScreen(m.x, m.y);
      if (p[0] < -10 || p[0] > W + 10 || p[1] < -10 || p[1] > H + 10) return;
      c.lineWidth = 3; c.strokeStyle = "#ffffff"; c.strokeText(MARK[m.kind] || "?", p[0], p[1] - 9);
      c.fillStyle = MARK_COLOUR[m.kind] || "#000"; c.fillText(MARK[m.kind] || "?", p[0], p[1] - 9);
    });
    drawAxes(c, view);
    var info = "t = " + t[i].toFixed(1) + " s, " + (ego.mode[i] ? "expert drives (takeover recovery)" : "planner drives") +
               ", ego " + ego.v[i].toFixed(1) + " m/s" + (k >= 0 && props.step[k] !== i ?
               ", proposals of t = " + t[props.step[k]].toFixed(1) + " s" : "");
    c.textAlign = "left"; c.textBaseline = "top"; c.font = "13px sans-serif";
    c.fillStyle = "rgba(255,255,255,0.85)"; c.fillRect(30, 4, c.measureText(info).width + 12, 20);
    c.fillStyle = "#222"; c.fillText(info, 36, 7);
    var e = toScreen(ego.x[i], ego.y[i]);
    canvas.dataset.step = i; canvas.dataset.t = t[i].toFixed(2);
    canvas.dataset.egoX = ego.x[i].toFixed(2); canvas.dataset.egoY = ego.y[i].toFixed(2);
    canvas.dataset.egoPx = e[0].toFixed(1); canvas.dataset.egoPy = e[1].toFixed(1);
  }

  function drawAxes(c, view) {
    var W = st.W, H = st.H, g = nice(90 / st.scale);
    c.strokeStyle = "rgba(0,0,0,0.07)"; c.lineWidth = 1; c.fillStyle = "#666"; c.font = "10px sans-serif";
    c.textAlign = "center"; c.textBaseline = "bottom";
    for (var x = Math.ceil(view[0] / g) * g; x <= view[2]; x += g) {
      var p = toScreen(x, 0)[0];
      c.beginPath(); c.moveTo(p, 0); c.lineTo(p, H); c.stroke();
      c.fillText(x.toFixed(0), p, H - 2);
    }
    c.textAlign = "left"; c.textBaseline = "middle";
    for (var y = Math.ceil(view[1] / g) * g; y <= view[3]; y += g) {
      var q = toScreen(0, y)[1];
      c.beginPath(); c.moveTo(0, q); c.lineTo(W, q); c.stroke();
      c.fillText(y.toFixed(0), 2, q);
    }
    c.textAlign = "right"; c.textBaseline = "bottom"; c.fillText("x, y [m]", W - 4, H - 14);
    var len = nice(100 / st.scale), w = len * st.scale, x0 = W - 20 - w, y0 = H - 26;
    c.strokeStyle = "#222"; c.lineWidth = 2;
    c.beginPath(); c.moveTo(x0, y0 - 4); c.lineTo(x0, y0); c.lineTo(x0 + w, y0); c.lineTo(x0 + w, y0 - 4); c.stroke();
    c.textAlign = "center"; c.fillStyle = "#222"; c.font = "11px sans-serif";
    c.fillText(len + " m", x0 + w / 2, y0 - 3);
  }

  // ---- plots ----------------------------------------------------------------------------------
  var L = 64, R = 12;  // [px] plot margins: y labels on the left
  function tx(time, w) { return L + (time - t0) / span * (w - L - R); }
  function xt(px, w) { return t0 + (px - L) / Math.max(w - L - R, 1) * span; }
  var shadeMode = [];  // [t_start, t_end) of the expert's stretches
  (function () {
    for (var i = 0; i < T; i++) {
      if (ego.mode[i] && (i === 0 || !ego.mode[i - 1])) shadeMode.push([t[i], t[i]]);
      if (ego.mode[i]) shadeMode[shadeMode.length - 1][1] = t[i] + DT;
    }
  })();
  var takeoverTimes = markers.filter(function (m) { return m.kind === "takeover"; }).map(function (m) { return m.t; });
  var ttcTop = B.ttc_top;
  var ttcShown = series.ttc.map(function (v) { return isFinite(v) ? Math.min(v, ttcTop) : ttcTop; });
  var names = S.status_names, statusIdx = Int32Array.from(S.status);
  var others = names.filter(function (n) { return n !== "" && n !== "nominal"; });
  var safeSteps = Int32Array.from(S.safe_count.step), safeN = Float64Array.from(S.safe_count.safe),
      loggedN = Float64Array.from(S.safe_count.logged);
  function at(arr, idx) { var o = new Float64Array(T); for (var j = 0; j < T; j++) o[j] = NaN;
    for (var q = 0; q < idx.length; q++) o[idx[q]] = arr[q]; return o; }
  var panels = [
    {label: "speed [m/s]", lines: [{y: ego.v, c: C.ego}].concat(ex ? [{y: ex.v, c: C.expert, dash: [5, 3]}] : [])
      .concat([{y: series.limit, c: "grey", dash: [2, 2]}])},
    {label: "lon. accel. [m/s\u00B2]", lines: [{y: series.lon_accel, c: C.ego}], bounds: B.lon_accel},
    {label: "jerk [m/s\u00B3]", lines: [{y: series.jerk_lon, c: C.ego}, {y: series.jerk, c: "darkred", w: 0.8, a: 0.6}],
     bounds: B.jerk_lon.concat([B.jerk[1]])},
    {label: "lat. accel. [m/s\u00B2]", lines: [{y: series.lat_accel, c: C.ego}], bounds: B.lat_accel},
    {label: "TTC [s] (top: none in " + B.ttc_horizon + " s)", lines: [{y: ttcShown, c: C.ego}], bounds: [B.ttc],
     lo: 0, hi: ttcTop * 1.04},
    {label: "lead gap [m]", lines: [{y: series.gap, c: C.ego}], bounds: [B.gap], lo: 0},
  ];
  if (safeSteps.length || others.length) {
    panels.push({label: "safe proposals" + (others.length ? "; status band" : ""), status: true, lo: 0,
                 lines: safeSteps.length ? [{y: at(loggedN, safeSteps), c: C.proposals_unsafe, dots: true},
                                            {y: at(safeN, safeSteps), c: C.proposals, dots: true}] : []});
  }
  panels.push({label: "driver", mode: true, height: 34});
  var STATUS_COLOURS = ["#d62728", "#ff7f0e", "#8c564b", "#7f7f7f", "#17becf"];

  panels.forEach(function (p) {
    p.canvas = el("canvas", "", plotBox);
    p.canvas.style.height = (p.height || 92) + "px";
    p.canvas.title = p.label + ": click or drag to jump";
    if (p.mode) return;
    var lo = Infinity, hi = -Infinity;
    p.lines.forEach(function (l) { for (var j = 0; j < l.y.length; j++) if (isFinite(l.y[j])) {
      lo = Math.min(lo, l.y[j]); hi = Math.max(hi, l.y[j]); } });
    (p.bounds || []).forEach(function (b) { lo = Math.min(lo, b); hi = Math.max(hi, b); });
    if (!isFinite(lo)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-6) { hi = lo + 1; }
    var pad = 0.06 * (hi - lo);
    p.lo = p.lo !== undefined ? p.lo : lo - pad;
    p.hi = p.hi !== undefined ? p.hi : hi + pad;
  });

  function drawPanelStatic(p, last) {
    var w = p.canvas.clientWidth, h = p.canvas.clientHeight, d = st.dpr;
    var off = p.off || (p.off = document.createElement("canvas"));
    off.width = Math.max(1, Math.round(w * d)); off.height = Math.max(1, Math.round(h * d));
    p.canvas.width = off.width; p.canvas.height = off.height;
    var c = off.getContext("2d"), top = 4, bottom = last ? 16 : 4, ph = h - top - bottom;
    p.y = function (v) { return top + (p.hi - v) / (p.hi - p.lo) * ph; };
    c.setTransform(d, 0, 0, d, 0, 0);
    c.fillStyle = "#fff"; c.fillRect(0, 0, w, h);
    c.fillStyle = C.recovery; c.globalAlpha = 0.5;
    shadeMode.forEach(function (s) { c.fillRect(tx(s[0], w), top, Math.max(tx(s[1], w) - tx(s[0], w), 1), ph); });
    c.globalAlpha = 1;
    c.strokeStyle = "#ccc"; c.lineWidth = 1; c.strokeRect(L, top, w - L - R, ph);
    c.font = "10px sans-serif"; c.fillStyle = "#333"; c.textBaseline = "middle"; c.textAlign = "right";
    if (p.mode) {
      c.fillText("driver", L - 4, top + ph / 2);
      c.textAlign = "left"; c.fillText("planner (white) / expert (blue)", L + 4, top + ph / 2);
    } else {
      var g = nice((p.hi - p.lo) / 3);
      for (var v = Math.ceil(p.lo / g) * g; v <= p.hi + 1e-9; v += g) {
        var yy = p.y(v);
        c.strokeStyle = "rgba(0,0,0,0.08)"; c.beginPath(); c.moveTo(L, yy); c.lineTo(w - R, yy); c.stroke();
        var isTop = p.label.indexOf("TTC") === 0 && Math.abs(v - ttcTop) < 1e-6;
        c.fillText(isTop ? "none" : +v.toFixed(2) + "", L - 4, yy);
      }
      c.save(); c.translate(10, top + ph / 2); c.rotate(-Math.PI / 2); c.textAlign = "center";
      c.fillText(p.label.split(" (")[0], 0, 0); c.restore();
      if (p.label.indexOf("TTC") === 0) { c.textAlign = "right"; c.fillText("none", L - 4, p.y(ttcTop)); }
      c.setLineDash([2, 3]); c.strokeStyle = "#777";
      (p.bounds || []).forEach(function (b) { var yy = p.y(b); c.beginPath(); c.moveTo(L, yy); c.lineTo(w - R, yy); c.stroke(); });
      c.setLineDash([]);
      if (p.status) {
        for (var j = 0; j < T; j++) {
          var n = names[statusIdx[j]];
          if (n === "" || n === "nominal") continue;
          c.fillStyle = STATUS_COLOURS[others.indexOf(n) % STATUS_COLOURS.length];
          c.fillRect(tx(t[j], w), top, Math.max((w - L - R) / T, 1), 5);
        }
        c.textAlign = "left"; c.fillStyle = "#333";
        c.fillText(others.map(function (n, q) { return n; }).join(", "), L + 4, top + 12);
      }
      c.save(); c.beginPath(); c.rect(L, top, w - L - R, ph); c.clip();
      p.lines.forEach(function (l) {
        c.strokeStyle = l.c; c.fillStyle = l.c; c.lineWidth = l.w || 1.3; c.globalAlpha = l.a || 1;
        c.setLineDash(l.dash || []);
        if (l.dots) {
          for (var j = 0; j < T; j++) if (isFinite(l.y[j])) c.fillRect(tx(t[j], w) - 1, p.y(l.y[j]) - 1, 2.5, 2.5);
        } else {
          c.beginPath(); var pen = false;
          for (var q = 0; q < l.y.length && q < T; q++) {
            if (!isFinite(l.y[q])) { pen = false; continue; }
            var X = tx(t[q], w), Y = p.y(l.y[q]);
            if (pen) c.lineTo(X, Y); else { c.moveTo(X, Y); pen = true; }
          }
          c.stroke();
        }
        c.globalAlpha = 1; c.setLineDash([]);
      });
      c.restore();
    }
    c.strokeStyle = "#000"; c.setLineDash([4, 3]); c.lineWidth = 1;
    takeoverTimes.forEach(function (tt) { var X = tx(tt, w); c.beginPath(); c.moveTo(X, top); c.lineTo(X, top + ph); c.stroke(); });
    c.setLineDash([]);
    if (last) {
      c.fillStyle = "#333"; c.textAlign = "center"; c.textBaseline = "top";
      var gt = nice(span / 8);
      for (var tt = Math.ceil(t0 / gt) * gt; tt <= t1 + 1e-9; tt += gt) c.fillText(+tt.toFixed(2) + "", tx(tt, w), h - 14);
      c.textAlign = "right"; c.fillText("t [s]", w - R, h - 14);
    }
  }

  function drawCursors() {
    var i = st.step;
    panels.forEach(function (p) {
      var c = p.canvas.getContext("2d"), w = p.canvas.clientWidth, h = p.canvas.clientHeight;
      c.setTransform(1, 0, 0, 1, 0, 0); c.drawImage(p.off, 0, 0);
      c.setTransform(st.dpr, 0, 0, st.dpr, 0, 0);
      var X = tx(t[i], w);
      c.strokeStyle = "#1f77b4"; c.lineWidth = 1.5; c.beginPath(); c.moveTo(X, 0); c.lineTo(X, h); c.stroke();
      if (!p.mode && p.lines.length) {
        var v = p.lines[0].y[i];
        c.font = "11px sans-serif"; c.fillStyle = "#1f77b4"; c.textBaseline = "top";
        c.textAlign = X > w - 90 ? "right" : "left";
        c.fillText(isFinite(v) ? (p.label.indexOf("TTC") === 0 && v >= ttcTop ? "none" : v.toFixed(2)) : "-",
                   X + (X > w - 90 ? -4 : 4), 5);
      }
    });
  }

  // ---- markers on the timeline ----------------------------------------------------------------
  var markerEls = markers.map(function (m) {
    var b = el("button", "rv-mk rv-mk-" + m.kind, timeline, MARK[m.kind] || "?");
    b.type = "button"; b.title = m.label + (m.detail ? " \u2014 " + m.detail : "") + " (t = " + m.t.toFixed(1) + " s)";
    b.dataset.t = m.t; b.dataset.step = m.step; b.dataset.kind = m.kind;
    b.addEventListener("click", function () { jump(m); });
    return b;
  });
  function placeMarkers() {
    var w = timeline.clientWidth;
    markerEls.forEach(function (b) { b.style.left = tx(+b.dataset.t, w) + "px"; });
  }
  function jump(m) {
    pause();
    if (!cFollow.checked) { st.cx = m.x; st.cy = m.y; }
    setStep(m.step);
  }

  // ---- state changes --------------------------------------------------------------------------
  function redraw() {
    if (st.queued) return;
    st.queued = true;
    requestAnimationFrame(function () { st.queued = false; drawMap(); drawCursors(); });
  }
  function setStep(i) {
    st.step = Math.max(0, Math.min(T - 1, i | 0));
    st.simT = t[st.step];
    slider.value = st.step;
    timeLabel.textContent = "t = " + (T ? t[st.step].toFixed(1) : "0.0") + " s";
    redraw();
  }
  function jumpTime(time) { pause(); setStep(stepAt(time)); }
  function pause() { st.playing = false; bPlay.textContent = "\u25B6"; }
  function play() {
    if (st.step >= T - 1) setStep(0);
    st.playing = true; bPlay.textContent = "\u275A\u275A"; st.last = performance.now();
    requestAnimationFrame(tick);
  }
  function tick(now) {
    if (!st.playing) return;
    st.simT += Math.max(0, now - st.last) / 1000 * st.speed; st.last = Math.max(now, st.last);
    var i = stepAt(st.simT);
    if (i !== st.step) { var keep = st.simT; setStep(i); st.simT = keep; }
    if (st.step >= T - 1) { pause(); return; }
    requestAnimationFrame(tick);
  }
  function resize() {
    st.dpr = window.devicePixelRatio || 1;
    st.W = canvas.clientWidth; st.H = canvas.clientHeight;
    canvas.width = Math.max(1, Math.round(st.W * st.dpr)); canvas.height = Math.max(1, Math.round(st.H * st.dpr));
    panels.forEach(function (p, k) { drawPanelStatic(p, k === panels.length - 1); });
    placeMarkers();
    drawMap(); drawCursors();
  }

  // ---- input ----------------------------------------------------------------------------------
  bPlay.addEventListener("click", function () { st.playing ? pause() : play(); });
  bBack.addEventListener("click", function () { pause(); setStep(st.step - 1); });
  bFwd.addEventListener("click", function () { pause(); setStep(st.step + 1); });
  selSpeed.addEventListener("change", function () { st.speed = +selSpeed.value; });
  slider.addEventListener("input", function () { pause(); setStep(+slider.value); });
  [cFollow, cProps, cExpert].forEach(function (c) { if (c) c.addEventListener("change", redraw); });
  var drag = null;
  canvas.addEventListener("pointerdown", function (e) {
    drag = {x: e.offsetX, y: e.offsetY, cx: st.cx, cy: st.cy, moved: false};
    canvas.setPointerCapture(e.pointerId); canvas.classList.add("rv-dragging");
  });
  canvas.addEventListener("pointermove", function (e) {
    if (drag) {
      var dx = e.offsetX - drag.x, dy = e.offsetY - drag.y;
      if (!drag.moved && Math.abs(dx) + Math.abs(dy) < 3) return;
      drag.moved = true; cFollow.checked = false;
      st.cx = drag.cx - dx / st.scale; st.cy = drag.cy + dy / st.scale;
      tip.style.display = "none"; redraw(); return;
    }
    hover(e.offsetX, e.offsetY);
  });
  canvas.addEventListener("pointerup", function (e) {
    var d = drag; drag = null; canvas.classList.remove("rv-dragging");
    if (d && !d.moved) { var m = markerNear(e.offsetX, e.offsetY); if (m) jump(m); }
  });
  canvas.addEventListener("pointerleave", function () { if (!drag) tip.style.display = "none"; });
  canvas.addEventListener("wheel", function (e) {
    e.preventDefault();
    var f = Math.exp(-e.deltaY * 0.0015), s = Math.max(0.05, Math.min(200, st.scale * f));
    if (!cFollow.checked) {
      var w = toWorld(e.offsetX, e.offsetY);
      st.cx = w[0] - (e.offsetX - st.W / 2) / s; st.cy = w[1] + (e.offsetY - st.H / 2) / s;
    }
    st.scale = s; redraw();
  }, {passive: false});
  panels.forEach(function (p) {
    function seek(e) { pause(); setStep(stepAt(xt(e.offsetX, p.canvas.clientWidth))); }
    p.canvas.addEventListener("pointerdown", function (e) { p.canvas.setPointerCapture(e.pointerId); seek(e); });
    p.canvas.addEventListener("pointermove", function (e) { if (e.buttons & 1) seek(e); });
  });
  document.addEventListener("keydown", function (e) {
    var tag = (e.target && e.target.tagName) || "";
    if (tag === "INPUT" && e.target.type !== "checkbox" || tag === "SELECT" || tag === "TEXTAREA") return;
    var n = e.shiftKey ? Math.max(1, Math.round(1 / DT)) : 1;
    if (e.key === " ") { e.preventDefault(); st.playing ? pause() : play(); }
    else if (e.key === "ArrowRight") { e.preventDefault(); pause(); setStep(st.step + n); }
    else if (e.key === "ArrowLeft") { e.preventDefault(); pause(); setStep(st.step - n); }
  });
  document.addEventListener("click", function (e) {
    var a = e.target.closest && e.target.closest('a[href^="#t="]');
    if (!a) return;
    e.preventDefault();
    jumpTime(parseFloat(a.getAttribute("href").slice(3)));
    root.scrollIntoView({block: "start"});
  });

  function markerNear(px, py) {
    var best = null, bd = 12;
    markers.forEach(function (m) {
      var p = toScreen(m.x, m.y), d = Math.hypot(p[0] - px, p[1] - 9 - py);
      if (d < bd) { bd = d; best = m; }
    });
    return best;
  }
  function inBox(wx, wy, x, y, yaw, l, w, tol) {
    var dx = wx - x, dy = wy - y, c = Math.cos(yaw), s = Math.sin(yaw);
    return Math.abs(c * dx + s * dy) <= l / 2 + tol && Math.abs(-s * dx + c * dy) <= w / 2 + tol;
  }
  function hover(px, py) {
    var i = st.step, w = toWorld(px, py), tol = 3 / st.scale, text = null;
    var m = markerNear(px, py);
    if (m) text = m.label + (m.detail ? " \u2014 " + m.detail : "") + " (t = " + m.t.toFixed(1) + " s; click to jump)";
    for (var j = ag.start[i]; !text && j < ag.start[i + 1]; j++) {
      var u = ag.user[j], ped = users.kind[u] === 1;
      var hit = ped ? Math.hypot(w[0] - ag.x[j], w[1] - ag.y[j]) <= Math.max(0.35, 3 / st.scale) + tol
                    : inBox(w[0], w[1], ag.x[j], ag.y[j], ag.yaw[j], users.length[u], users.width[u], tol);
      if (hit) text = users.name[u] + " \u00B7 " + (raw.kinds[users.kind[u]] || "?") + " \u00B7 " + ag.v[j].toFixed(1) + " m/s";
    }
    if (!text && inBox(w[0], w[1], ego.x[i], ego.y[i], ego.yaw[i], ego.length, ego.width, tol))
      text = "ego \u00B7 " + ego.v[i].toFixed(1) + " m/s";
    if (!text && ex && isFinite(ex.x[i]) && inBox(w[0], w[1], ex.x[i], ex.y[i], ex.yaw[i], ex.length, ex.width, tol))
      text = "expert reference \u00B7 " + ex.v[i].toFixed(1) + " m/s";
    if (!text) { tip.style.display = "none"; return; }
    tip.textContent = text; tip.style.display = "block";
    tip.style.left = Math.min(px + 12, st.W - tip.offsetWidth - 4) + "px"; tip.style.top = (py + 12) + "px";
  }

  // ---- test hooks and start -------------------------------------------------------------------
  window.rvViewer = {
    setStep: setStep, jumpTime: jumpTime,
    state: function () { return {step: st.step, t: t[st.step], follow: cFollow.checked, scale: st.scale,
                                 cx: st.cx, cy: st.cy, playing: st.playing, n: T}; },
    agentsOnScreen: function () {
      var out = [], i = st.step;
      for (var j = ag.start[i]; j < ag.start[i + 1]; j++) {
        var p = toScreen(ag.x[j], ag.y[j]);
        if (p[0] >= 0 && p[0] <= st.W && p[1] >= 0 && p[1] <= st.H)
          out.push({id: users.name[ag.user[j]], kind: raw.kinds[users.kind[ag.user[j]]], px: p[0], py: p[1]});
      }
      return out;
    },
    markers: markers,
    // mean wall time [ms] of drawing a frame (map and plot cursors), over n steps from step a
    benchDraw: function (a, n) {
      var t0 = performance.now();
      for (var q = 0; q < n; q++) { st.step = Math.min(T - 1, a + q); drawMap(); drawCursors(); }
      return (performance.now() - t0) / Math.max(n, 1);
    }
  };
  st.scale = Math.max(1, Math.min(20, 520 / 80));
  if (typeof ResizeObserver !== "undefined") new ResizeObserver(resize).observe(root);
  resize();
  var h = /^#t=([0-9.]+)$/.exec(location.hash);
  setStep(h ? stepAt(parseFloat(h[1])) : 0);
  root.dataset.ready = "1";
})();
