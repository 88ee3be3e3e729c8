/* The suite report's interactive part: a table of every run, sorted by clicking a column header
 * (numbers numerically, missing values last either way) and filtered by a text box (every word
 * must occur in the row) and by family / planner / status; a row links to its run's report.html
 * where there is one. Below it, a variant's planners side by side: ego paths (x, y) and speed
 * profiles (v over t) overlaid on two canvases, one colour per planner, takeovers marked, dashed
 * where SUMO's expert drove (takeover recovery); chosen with the select, or by clicking a run row.
 * Reads the JSON of the page's "sp-data" script element (cosim/reports/suite_page.py). No network,
 * no libraries. Test hooks: window.suitePage, #sp[data-ready], canvas data-variant / data-paths /
 * data-takeovers. */
(function () {
  "use strict";
  var root = document.getElementById("sp");
  var src = document.getElementById("sp-data");
  if (!root || !src) return;
  var D = JSON.parse(src.textContent);
  var COL = {};
  D.columns.forEach(function (c, i) { COL[c] = i; });
  var SHOWN = [  // [column, header, kind]
    ["family", "family", "text"], ["variant", "variant", "num"], ["planner", "planner", "text"],
    ["status", "status", "text"], ["takeovers", "takeovers", "num"], ["reasons", "reasons", "text"],
    ["collision", "collision", "bool"], ["safety", "Safety", "num"], ["comfort", "Comfort", "num"],
    ["progress", "Progress", "num"], ["nuplan", "nuPlan", "num"], ["l2_yaw_m", "L2 yaw [m]", "num"],
    ["min_ttc_s", "min TTC [s]", "num"], ["autonomous_km", "autonomous km", "num"],
    ["wall_s", "wall [s]", "num"], ["report", "report", "link"]];
  var overlays = D.overlays || [], byKey = {};
  overlays.forEach(function (o) { byKey[o.key] = o; });
  var state = {sort: null, dir: 1, shown: [], variant: null, view: {f: 1}, map: null};

  function el(tag, attrs, text) {
    var e = document.createElement(tag);
    for (var k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function variantKey(r) {
    var v = r[COL.variant];
    return r[COL.family] + "/" + (typeof v === "number" ? String(v).padStart(3, "0") : v);  // suite_page._variant_key
  }
  function cellText(r, s) {
    var v = r[COL[s[0]]];
    if (v === null || v === undefined || v === "") return "-";
    if (s[2] === "bool") return v ? "yes" : "no";
    if (s[2] === "num" && typeof v === "number") {
      if (s[0] === "variant" || s[0] === "takeovers") return String(v);
      if (s[0] === "wall_s") return v.toFixed(1);
      return Math.abs(v) >= 100 ? v.toFixed(0) : v.toFixed(3);
    }
    return String(v);
  }
  function searchText(r) {
    return [r[COL.run_id], r[COL.family], r[COL.planner], r[COL.status], r[COL.reasons], r[COL.error]]
      .join(" ").toLowerCase();
  }
  var texts = D.runs.map(searchText), trs = [];

  // ---- controls and table ------------------------------------------------------------------
  root.appendChild(el("p", {"class": "sp-help"}, "Click a column header to sort (again: reverse; missing values stay last); " +
    "type to filter (every word must occur in the run's id, family, planner, status, reasons or error); " +
    "click a run row to see its variant's planners side by side below."));
  var bar = el("div", {"class": "sp-bar"});
  var filter = el("input", {type: "search", "class": "sp-filter", placeholder: "filter runs", "aria-label": "filter runs"});
  bar.appendChild(filter);
  var selects = {};
  ["family", "planner", "status"].forEach(function (c) {
    var s = el("select", {"class": "sp-" + c, "aria-label": c});
    s.appendChild(el("option", {value: ""}, "every " + c));
    var seen = {};
    D.runs.forEach(function (r) { if (r[COL[c]] !== null) seen[r[COL[c]]] = 1; });
    Object.keys(seen).sort().forEach(function (v) { s.appendChild(el("option", {value: v}, v)); });
    selects[c] = s;
    var lab = el("label", {}, c + " ");
    lab.appendChild(s);
    bar.appendChild(lab);
  });
  var count = el("span", {"class": "sp-count"});
  bar.appendChild(count);
  root.appendChild(bar);
  var scroll = el("div", {"class": "sp-scroll"});
  var table = el("table", {"class": "sp-table"});
  var head = el("tr"), tbody = el("tbody");
  SHOWN.forEach(function (s) {
    var th = el("th", {"data-col": s[0], "class": s[2] === "num" ? "sp-num" : ""}, s[1]);
    if (s[2] !== "link") {
      th.classList.add("sp-sortable");
      th.title = "sort by " + s[1];
      th.addEventListener("click", function () { sortBy(s[0]); });
    }
    head.appendChild(th);
  });
  var thead = el("thead");
  thead.appendChild(head);
  table.appendChild(thead);
  table.appendChild(tbody);
  scroll.appendChild(table);
  root.appendChild(scroll);

  function compare(a, b, key) {
    var x = D.runs[a][COL[key]], y = D.runs[b][COL[key]];
    var nx = x === null || x === undefined || x === "", ny = y === null || y === undefined || y === "";
    if (nx || ny) return nx === ny ? a - b : (nx ? 1 : -1);  // missing last, whatever the direction
    var c = typeof x === "number" || typeof x === "boolean" ? (+x) - (+y) : String(x).localeCompare(String(y));
    return c ? c * state.dir : a - b;
  }
  function sortBy(key) {
    state.dir = state.sort === key ? -state.dir : 1;
    state.sort = key;
    render();
  }
  function render() {
    var words = filter.value.toLowerCase().split(/\s+/).filter(Boolean);
    var idx = [];
    for (var i = 0; i < D.runs.length; i++) {
      var r = D.runs[i], ok = true;
      for (var c in selects) if (selects[c].value && String(r[COL[c]]) !== selects[c].value) ok = false;
      for (var w = 0; ok && w < words.length; w++) if (texts[i].indexOf(words[w]) < 0) ok = false;
      if (ok) idx.push(i);
    }
    if (state.sort) idx.sort(function (a, b) { return compare(a, b, state.sort); });
    state.shown = idx;
    var frag = document.createDocumentFragment();
    idx.forEach(function (i) { frag.appendChild(trs[i] || (trs[i] = row(D.runs[i]))); });  // built once
    tbody.textContent = "";
    tbody.appendChild(frag);
    count.textContent = idx.length + " of " + D.runs.length + " runs";
    head.querySelectorAll("th").forEach(function (th) {
      var on = th.getAttribute("data-col") === state.sort;
      th.setAttribute("aria-sort", on ? (state.dir > 0 ? "ascending" : "descending") : "none");
      th.classList.toggle("sp-up", on && state.dir > 0);
      th.classList.toggle("sp-down", on && state.dir < 0);
    });
  }
  function row(r) {
    var tr = el("tr", {"data-run": r[COL.run_id]});
    var key = variantKey(r);
    if (byKey[key]) {
      tr.classList.add("sp-has-overlay");
      tr.setAttribute("data-variant", key);
      if (key === state.variant) tr.classList.add("sp-selected");
    }
    if (r[COL.status] !== "ok") tr.classList.add("sp-error");
    SHOWN.forEach(function (s) {
      var td = el("td", {"class": s[2] === "num" ? "sp-num" : ""});
      var v = r[COL[s[0]]];
      if (s[2] === "link") {
        if (v) { var a = el("a", {}, "report"); a.href = v; td.appendChild(a); } else td.textContent = "-";
      } else {
        td.textContent = cellText(r, s);
        if (s[0] === "status" && r[COL.error]) td.title = r[COL.error];
        if (s[0] === "planner" && D.colours[v]) td.style.borderLeft = "4px solid " + D.colours[v];
      }
      if (v === null || v === undefined) td.classList.add("sp-na");
      tr.appendChild(td);
    });
    return tr;
  }
  tbody.addEventListener("click", function (e) {
    if (e.target.closest("a")) return;
    var tr = e.target.closest("tr");
    var key = tr && tr.getAttribute("data-variant");
    if (key) { showVariant(key); ovBox.scrollIntoView({block: "nearest"}); }
  });
  filter.addEventListener("input", render);
  for (var c in selects) selects[c].addEventListener("change", render);

  // ---- overlays ----------------------------------------------------------------------------
  var ovBox = el("div", {"class": "sp-overlay"});
  root.appendChild(ovBox);
  ovBox.appendChild(el("h3", {}, "A variant's planners side by side"));
  ovBox.appendChild(el("p", {"class": "sp-note"}, D.note));
  var ovSelect = el("select", {"class": "sp-variant", "aria-label": "variant"});
  overlays.forEach(function (o) {
    var k = 0;
    o.traces.forEach(function (t) { k += t.takeovers || 0; });
    ovSelect.appendChild(el("option", {value: o.key}, o.key + " (" + o.traces.length + " planners, " + k + " takeovers)"));
  });
  var legend = el("div", {"class": "sp-legend"});
  var pathCv = el("canvas", {"class": "sp-path"}), speedCv = el("canvas", {"class": "sp-speed"});
  if (overlays.length) {
    var lab = el("label", {}, "variant ");
    lab.appendChild(ovSelect);
    ovBox.appendChild(lab);
    ovBox.appendChild(legend);
    var plots = el("div", {"class": "sp-plots"});
    plots.appendChild(pathCv);
    plots.appendChild(speedCv);
    ovBox.appendChild(plots);
    ovBox.appendChild(el("p", {"class": "sp-help"}, "Left: ego paths, x and y [m], equal scale; right: speed [m/s] over " +
      "simulated time [s]. Triangles: takeovers; dashed: SUMO's expert drove (takeover recovery); circle: start. " +
      "Wheel over the paths to zoom, drag to pan, double click to see them whole."));
    ovSelect.addEventListener("change", function () { showVariant(ovSelect.value); });
  }

  function ticks(lo, hi, n) {
    var span = hi - lo, step = Math.pow(10, Math.floor(Math.log10(span / n)));
    [1, 2, 5, 10].some(function (m) { if (span / (step * m) <= n) { step *= m; return true; } return false; });
    var out = [];
    for (var v = Math.ceil(lo / step) * step; v <= hi + 1e-9; v += step) out.push(+v.toFixed(6));
    return out;
  }
  function decode(t) {
    var u = D.units, n = t.x.length, o = {x: [], y: [], v: [], t: [], m: t.m};
    for (var i = 0; i < n; i++) {
      o.x.push(t.x[i] === null ? NaN : t.x[i] * u.pos);
      o.y.push(t.y[i] === null ? NaN : t.y[i] * u.pos);
      o.v.push(t.v[i] === null ? NaN : t.v[i] * u.speed);
      o.t.push(t.t0 + i * t.dt);
    }
    o.tk = t.tk.map(function (k) { return {t: k[0], x: k[1] * u.pos, y: k[2] * u.pos, v: k[3] * u.speed, reason: k[4]}; });
    return o;
  }
  function setup(cv) {
    var w = cv.clientWidth || 560, h = cv.clientHeight || 360, r = window.devicePixelRatio || 1;
    cv.width = Math.round(w * r);
    cv.height = Math.round(h * r);
    var g = cv.getContext("2d");
    g.setTransform(r, 0, 0, r, 0, 0);
    g.clearRect(0, 0, w, h);
    g.font = "11px sans-serif";
    return {g: g, w: w, h: h};
  }
  function bounds(vals, pad) {
    var lo = Infinity, hi = -Infinity;
    vals.forEach(function (a) { a.forEach(function (v) { if (isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); } }); });
    if (!isFinite(lo)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-6) { lo -= 1; hi += 1; }
    return [lo - pad * (hi - lo), hi + pad * (hi - lo)];
  }
  // axes box with ticks; returns the data <-> pixel maps. equal: one metre as long along x as
  // along y (the narrower range widened), zoomed by view.f about view.cx, view.cy [m] when set
  function axes(c, xr, yr, xl, yl, equal, view) {
    var L = 48, R = 10, T = 10, B = 32, W = c.w - L - R, H = c.h - T - B;
    if (equal) {
      var s = Math.max((xr[1] - xr[0]) / W, (yr[1] - yr[0]) / H), cx = (xr[0] + xr[1]) / 2, cy = (yr[0] + yr[1]) / 2;
      if (view && view.f > 1) { s /= view.f; cx = view.cx; cy = view.cy; }
      xr = [cx - s * W / 2, cx + s * W / 2];
      yr = [cy - s * H / 2, cy + s * H / 2];
    }
    var X = function (v) { return L + (v - xr[0]) / (xr[1] - xr[0]) * W; };
    var Y = function (v) { return T + H - (v - yr[0]) / (yr[1] - yr[0]) * H; };
    var g = c.g;
    g.strokeStyle = "#e4e4e4"; g.fillStyle = "#555"; g.lineWidth = 1;
    g.textAlign = "center"; g.textBaseline = "top";
    ticks(xr[0], xr[1], 6).forEach(function (v) {
      g.beginPath(); g.moveTo(X(v), T); g.lineTo(X(v), T + H); g.stroke(); g.fillText(String(v), X(v), T + H + 3);
    });
    g.textAlign = "right"; g.textBaseline = "middle";
    ticks(yr[0], yr[1], 5).forEach(function (v) {
      g.beginPath(); g.moveTo(L, Y(v)); g.lineTo(L + W, Y(v)); g.stroke(); g.fillText(String(v), L - 4, Y(v));
    });
    g.strokeStyle = "#999"; g.strokeRect(L, T, W, H);
    g.textAlign = "center"; g.textBaseline = "bottom"; g.fillText(xl, L + W / 2, c.h - 1);
    g.save(); g.translate(11, T + H / 2); g.rotate(-Math.PI / 2); g.textBaseline = "middle"; g.fillText(yl, 0, 0); g.restore();
    g.save(); g.beginPath(); g.rect(L, T, W, H); g.clip();
    return {X: X, Y: Y, x: function (px) { return xr[0] + (px - L) / W * (xr[1] - xr[0]); },
            y: function (py) { return yr[0] + (T + H - py) / H * (yr[1] - yr[0]); },
            mid: [(xr[0] + xr[1]) / 2, (yr[0] + yr[1]) / 2]};
  }
  function line(g, xs, ys, m, X, Y, colour, width) {
    g.strokeStyle = colour; g.lineWidth = width;
    for (var i = 1; i < xs.length; i++) {
      if (!isFinite(xs[i]) || !isFinite(ys[i]) || !isFinite(xs[i - 1]) || !isFinite(ys[i - 1])) continue;
      g.setLineDash(m.charAt(i) === "1" ? [5, 4] : []);
      g.beginPath(); g.moveTo(X(xs[i - 1]), Y(ys[i - 1])); g.lineTo(X(xs[i]), Y(ys[i])); g.stroke();
    }
    g.setLineDash([]);
  }
  function triangle(g, px, py, colour) {
    g.beginPath(); g.moveTo(px, py + 6); g.lineTo(px - 6, py - 5); g.lineTo(px + 6, py - 5); g.closePath();
    g.fillStyle = colour; g.fill(); g.strokeStyle = "#000"; g.lineWidth = 1.2; g.stroke();
  }
  function draw() {
    var o = byKey[state.variant];
    if (!o) return;
    var tr = o.decoded || (o.decoded = o.traces.map(decode));
    var colour = function (i) { return D.colours[o.traces[i].planner] || "#444"; };
    // the first planner widest, so that paths on top of each other all show
    var width = function (i, top) { return 1.5 + (top - 1.5) * (tr.length - 1 - i) / Math.max(1, tr.length - 1); };
    var c = setup(pathCv);
    var m = axes(c, bounds(tr.map(function (t) { return t.x; }), 0.05), bounds(tr.map(function (t) { return t.y; }), 0.05),
                 "x [m]", "y [m]", true, state.view);
    state.map = m;
    var marks = 0;
    tr.forEach(function (t, i) {
      line(c.g, t.x, t.y, t.m, m.X, m.Y, colour(i), width(i, 4.5));
      var j = 0;
      while (j < t.x.length && !isFinite(t.x[j])) j++;
      if (j < t.x.length) {
        c.g.beginPath(); c.g.arc(m.X(t.x[j]), m.Y(t.y[j]), 4, 0, 2 * Math.PI);
        c.g.fillStyle = "#fff"; c.g.fill(); c.g.strokeStyle = colour(i); c.g.lineWidth = 2; c.g.stroke();
      }
    });
    tr.forEach(function (t, i) { t.tk.forEach(function (k) { triangle(c.g, m.X(k.x), m.Y(k.y), colour(i)); marks++; }); });
    c.g.restore();
    pathCv.setAttribute("data-variant", o.key);
    pathCv.setAttribute("data-paths", String(tr.length));
    pathCv.setAttribute("data-takeovers", String(marks));
    pathCv.setAttribute("data-zoom", String(state.view.f));
    var s = setup(speedCv);
    var vr = bounds(tr.map(function (t) { return t.v; }), 0), lo = Math.min(0, vr[0]);
    var n = axes(s, bounds(tr.map(function (t) { return t.t; }), 0), [lo, vr[1] + 0.08 * (vr[1] - lo)], "t [s]", "v [m/s]", false);
    tr.forEach(function (t, i) { line(s.g, t.t, t.v, t.m, n.X, n.Y, colour(i), width(i, 3)); });
    tr.forEach(function (t, i) { t.tk.forEach(function (k) { triangle(s.g, n.X(k.t), n.Y(k.v), colour(i)); }); });
    s.g.restore();
    speedCv.setAttribute("data-variant", o.key);
    speedCv.setAttribute("data-paths", String(tr.length));
    speedCv.setAttribute("data-takeovers", String(marks));
  }
  function showVariant(key) {
    if (!byKey[key]) return false;
    state.variant = key;
    state.view = {f: 1};
    ovSelect.value = key;
    legend.textContent = "";
    byKey[key].traces.forEach(function (t) {
      var s = el("span");
      var sw = el("i");
      sw.style.background = D.colours[t.planner] || "#444";
      s.appendChild(sw);
      s.appendChild(document.createTextNode(t.planner + ": " + (t.takeovers || 0) + " takeover(s)" +
        (t.nuplan === null ? "" : ", nuPlan " + t.nuplan.toFixed(3)) + (t.status === "ok" ? "" : " (" + t.status + ")")));
      legend.appendChild(s);
    });
    tbody.querySelectorAll("tr").forEach(function (tr) {
      tr.classList.toggle("sp-selected", tr.getAttribute("data-variant") === key);
    });
    draw();
    return true;
  }
  window.addEventListener("resize", draw);
  // the path plot: wheel zooms about the cursor, drag pans, double click shows the whole paths
  function cursor(e) { var b = pathCv.getBoundingClientRect(); return [e.clientX - b.left, e.clientY - b.top]; }
  pathCv.addEventListener("wheel", function (e) {
    if (!state.map) return;
    e.preventDefault();
    var p = cursor(e), m = state.map, v = state.view, x = m.x(p[0]), y = m.y(p[1]);
    var f = Math.min(1000, Math.max(1, v.f * (e.deltaY < 0 ? 1.25 : 0.8)));
    state.view = {f: f, cx: x + (m.mid[0] - x) * v.f / f, cy: y + (m.mid[1] - y) * v.f / f};  // x, y stay put
    draw();
  }, {passive: false});
  var drag = null;
  pathCv.addEventListener("mousedown", function (e) { if (state.view.f > 1) drag = cursor(e); });
  window.addEventListener("mouseup", function () { drag = null; });
  pathCv.addEventListener("mousemove", function (e) {
    if (!drag || !state.map) return;
    var p = cursor(e), m = state.map;
    state.view.cx -= m.x(p[0]) - m.x(drag[0]);
    state.view.cy -= m.y(p[1]) - m.y(drag[1]);
    drag = p;
    draw();
  });
  pathCv.addEventListener("dblclick", function () { state.view = {f: 1}; draw(); });

  render();
  if (overlays.length) showVariant(overlays[0].key);
  window.suitePage = {
    state: function () {
      return {total: D.runs.length, shown: state.shown.length, sort: state.sort, dir: state.dir,
              variant: state.variant, overlays: overlays.length,
              first: state.shown.length ? D.runs[state.shown[0]][COL.run_id] : null};
    },
    showVariant: showVariant, sortBy: sortBy
  };
  root.setAttribute("data-ready", "1");
})();
