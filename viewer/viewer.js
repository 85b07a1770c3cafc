// kinonav viewer: draws the JSON island #kinonav-data written by kinonav plan / simulate / bench.
// No framework, no network: Canvas 2D only. The data's shape (all lengths in metres, times in
// seconds, world frame REP-103 unless named body):
//   common  kind ("plan" | "run" | "benchmark"), title
//   map     {width, height, resolution, origin: [x, y], rle: [cost, count, ...]} Nav2 costs, rows
//           from the bottom (cy = 0) up (src/render/ViewerMap.cpp)
//   robot   {name, footprint: [[x, y], ...], limits: {max_vel_x, max_vel_x_backwards, max_vel_y,
//           max_vel_theta, acc_lim_x, acc_lim_y, acc_lim_theta}}
//   trajectory columns {t, x, y, yaw, vx, vy, wz, ax, ay, speed, bvx, bvy, bax, bay, dwz}
//   plan    trajectory, front_end, start, goal, via, status, reason, summary
//   run     outcome, executed, plans [{t0, duration_s, length_m, t, x, y}], cycles {t, global_s,
//           local_s, costmap_s, check_s, replanned, commanding, clearance_m}, period_s, world
//           {added, removed}, moving [{name, body, t, x, y}], start, goals, collisions, events
//   benchmark planners, maps, problems [{index, map_index, start, goal, runs {planner: [...]},
//           progress {planner: [[[t, cost], ...], ...]}, solutions {planner: [{x, y} | null, ...]}}]
// Test hook: window.kinonavViewer (setTime, time, robotPose, setLayer, layers, mapChecksum,
// selectProblem, solutionCount, errors, ready).
(function () {
  "use strict";

  var hook = { errors: [], ready: false };
  window.kinonavViewer = hook;

  function reportError(message) {
    hook.errors.push(String(message));
    var box = document.getElementById("kv-errors");
    if (box) {
      box.hidden = false;
      box.textContent = "viewer error:\n" + hook.errors.join("\n");
    }
  }
  window.addEventListener("error", function (e) { reportError(e.message + (e.lineno ? " (line " + e.lineno + ")" : "")); });
  var consoleError = console.error;
  console.error = function () {
    reportError(Array.prototype.join.call(arguments, " "));
    consoleError.apply(console, arguments);
  };

  // ---------------------------------------------------------------- helpers
  function el(tag, attrs, parent) {
    var e = document.createElement(tag);
    if (attrs) for (var k in attrs) {
      if (k === "text") e.textContent = attrs[k];
      else if (k === "className") e.className = attrs[k];
      else e.setAttribute(k, attrs[k]);
    }
    if (parent) parent.appendChild(e);
    return e;
  }
  function fmt(v, digits) {
    if (v === null || v === undefined || !isFinite(v)) return "–";
    return Number(v).toFixed(digits === undefined ? 2 : digits);
  }
  function clamp(v, lo, hi) { return Math.max(lo, Math.min(hi, v)); }
  // Index i with t[i] <= time < t[i + 1] (clamped), by bisection.
  function bracket(t, time) {
    var lo = 0, hi = t.length - 1;
    if (hi <= 0 || time <= t[0]) return 0;
    if (time >= t[hi]) return hi;
    while (hi - lo > 1) {
      var mid = (lo + hi) >> 1;
      if (t[mid] <= time) lo = mid; else hi = mid;
    }
    return lo;
  }
  function wrapAngle(a) { return Math.atan2(Math.sin(a), Math.cos(a)); }
  // Linear interpolation of the columns of a trajectory at a time (yaw along the shorter way).
  function sampleAt(traj, time, keys) {
    var t = traj.t, i = bracket(t, time), j = Math.min(i + 1, t.length - 1);
    var f = j > i && t[j] > t[i] ? clamp((time - t[i]) / (t[j] - t[i]), 0, 1) : 0;
    var out = { t: time };
    keys.forEach(function (k) {
      var a = traj[k][i], b = traj[k][j];
      if (a === null || b === null) { out[k] = null; return; }
      out[k] = k === "yaw" ? wrapAngle(a + f * wrapAngle(b - a)) : a + f * (b - a);
    });
    return out;
  }
  function speedColor(v, vmax) {
    // Blue (slow) to green to red (at the limit): the same reading as run.png.
    var s = clamp(vmax > 0 ? v / vmax : 0, 0, 1);
    var r = Math.round(255 * clamp(2 * s - 0.6, 0, 1)), g = Math.round(200 * (1 - Math.abs(2 * s - 1))),
        b = Math.round(255 * clamp(1 - 2 * s, 0, 1));
    return "rgb(" + r + "," + g + "," + b + ")";
  }
  var tooltip = null;
  function showTooltip(text, x, y) {
    if (!tooltip) tooltip = el("div", { className: "kv-tooltip" }, document.body);
    tooltip.hidden = false;
    tooltip.textContent = text;
    tooltip.style.left = (x + 14) + "px";
    tooltip.style.top = (y + 10) + "px";
  }
  function hideTooltip() { if (tooltip) tooltip.hidden = true; }
  function fitCanvas(canvas) {
    var r = canvas.getBoundingClientRect(), dpr = window.devicePixelRatio || 1;
    var w = Math.max(1, Math.round(r.width * dpr)), h = Math.max(1, Math.round(r.height * dpr));
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
    return dpr;
  }

  // ---------------------------------------------------------------- costmap raster
  var LAYER_OF = function (cost) {
    if (cost === 254) return "lethal";
    if (cost === 253) return "inscribed";
    if (cost === 255) return "unknown";
    if (cost > 0) return "inflated";
    return "free";
  };
  function decodeMap(map) {
    var n = map.width * map.height, cells = new Uint8Array(n), k = 0;
    for (var i = 0; i + 1 < map.rle.length; i += 2) {
      var v = map.rle[i], c = map.rle[i + 1];
      if (k + c > n) throw new Error("map: run-length data longer than width x height");
      cells.fill(v, k, k + c);
      k += c;
    }
    if (k !== n) throw new Error("map: run-length data covers " + k + " of " + n + " cells");
    return cells;
  }
  function mapImage(map, cells, layers) {
    var canvas = document.createElement("canvas");
    canvas.width = map.width;
    canvas.height = map.height;
    var ctx = canvas.getContext("2d"), img = ctx.createImageData(map.width, map.height), d = img.data;
    for (var cy = 0; cy < map.height; ++cy) {
      var row = (map.height - 1 - cy) * map.width;  // image row 0 is the top of the map
      for (var cx = 0; cx < map.width; ++cx) {
        var cost = cells[cy * map.width + cx], p = 4 * (row + cx), r = 255, g = 255, b = 255;
        var layer = LAYER_OF(cost);
        if (layer === "lethal" && layers.lethal) { r = 30; g = 30; b = 34; }
        else if (layer === "inscribed" && layers.inscribed) { r = 170; g = 120; b = 210; }
        else if (layer === "inflated" && layers.inflated) {
          var s = cost / 252;
          r = Math.round(255 - 120 * s); g = Math.round(255 - 70 * s); b = 255;
        } else if (layer === "unknown") { r = 190; g = 190; b = 196; }
        else if (layer !== "free") { r = 248; g = 248; b = 250; }  // a layer switched off
        d[p] = r; d[p + 1] = g; d[p + 2] = b; d[p + 3] = 255;
      }
    }
    ctx.putImageData(img, 0, 0);
    return canvas;
  }

  // ---------------------------------------------------------------- map view (zoom, pan, hover)
  function MapView(canvas, map, options) {
    this.canvas = canvas;
    this.map = map;
    this.cells = decodeMap(map);
    this.layers = options.layers;
    this.draw = options.draw;           // function (ctx, view) drawing the overlays
    this.hoverText = options.hoverText; // function (x, y) -> extra text
    this.focus = options.focus || null;  // [xmin, ymin, xmax, ymax] to show first (else the whole map)
    this.home();
    this.rebuild();
    var self = this, drag = null;
    canvas.addEventListener("wheel", function (e) {
      e.preventDefault();
      var w = self.toWorld(e.offsetX, e.offsetY), k = e.deltaY < 0 ? 1.2 : 1 / 1.2;
      self.zoom = clamp(self.zoom * k, 0.5, 80);
      var w2 = self.toWorld(e.offsetX, e.offsetY);
      self.cx += w[0] - w2[0];
      self.cy += w[1] - w2[1];
      self.render();
    }, { passive: false });
    canvas.addEventListener("mousedown", function (e) { drag = [e.clientX, e.clientY]; canvas.classList.add("dragging"); });
    window.addEventListener("mouseup", function () { drag = null; canvas.classList.remove("dragging"); });
    canvas.addEventListener("mousemove", function (e) {
      if (drag) {
        var s = self.scale() / (window.devicePixelRatio || 1);
        self.cx -= (e.clientX - drag[0]) / s;
        self.cy += (e.clientY - drag[1]) / s;
        drag = [e.clientX, e.clientY];
        self.render();
        return;
      }
      var w = self.toWorld(e.offsetX, e.offsetY), cost = self.costAt(w[0], w[1]);
      var text = "x " + fmt(w[0]) + "  y " + fmt(w[1]) + "\ncost " + (cost === null ? "outside" : cost + " (" + LAYER_OF(cost) + ")");
      if (self.hoverText) text += self.hoverText(w[0], w[1]);
      showTooltip(text, e.clientX, e.clientY);
    });
    canvas.addEventListener("mouseleave", hideTooltip);
    canvas.addEventListener("dblclick", function () { self.home(); self.render(); });
    window.addEventListener("resize", function () { self.render(); });
  }
  // The first view (double-click returns to it): the focus box with a margin, or the whole map.
  MapView.prototype.home = function () {
    var m = this.map, W = m.width * m.resolution, H = m.height * m.resolution;
    this.zoom = 1;
    this.cx = m.origin[0] + 0.5 * W;
    this.cy = m.origin[1] + 0.5 * H;
    var f = this.focus;
    if (f && isFinite(f[0]) && isFinite(f[3])) {
      var w = Math.max(f[2] - f[0], 2) * 1.3 + 2, h = Math.max(f[3] - f[1], 2) * 1.3 + 2;
      this.zoom = clamp(Math.min(W / w, H / h), 1, 80);
      this.cx = 0.5 * (f[0] + f[2]);
      this.cy = 0.5 * (f[1] + f[3]);
    }
  };
  MapView.prototype.rebuild = function () { this.image = mapImage(this.map, this.cells, this.layers); };
  MapView.prototype.scale = function () {  // device pixels per metre
    var m = this.map, fit = Math.min(this.canvas.width / (m.width * m.resolution), this.canvas.height / (m.height * m.resolution));
    return 0.96 * fit * this.zoom;
  };
  MapView.prototype.toScreen = function (x, y) {  // device pixels
    var s = this.scale();
    return [0.5 * this.canvas.width + (x - this.cx) * s, 0.5 * this.canvas.height - (y - this.cy) * s];
  };
  MapView.prototype.toWorld = function (px, py) {  // from CSS pixels
    var dpr = window.devicePixelRatio || 1, s = this.scale();
    return [this.cx + (px * dpr - 0.5 * this.canvas.width) / s, this.cy - (py * dpr - 0.5 * this.canvas.height) / s];
  };
  MapView.prototype.costAt = function (x, y) {
    var m = this.map, cx = Math.floor((x - m.origin[0]) / m.resolution), cy = Math.floor((y - m.origin[1]) / m.resolution);
    if (cx < 0 || cy < 0 || cx >= m.width || cy >= m.height) return null;
    return this.cells[cy * m.width + cx];
  };
  MapView.prototype.render = function () {
    var dpr = fitCanvas(this.canvas), ctx = this.canvas.getContext("2d"), m = this.map;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = "#eef0f3";
    ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
    var tl = this.toScreen(m.origin[0], m.origin[1] + m.height * m.resolution), s = this.scale();
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.image, tl[0], tl[1], m.width * m.resolution * s, m.height * m.resolution * s);
    this.dpr = dpr;
    if (this.draw) this.draw(ctx, this);
  };
  // Drawing helpers in world coordinates.
  MapView.prototype.polyline = function (ctx, xs, ys, color, width, dash) {
    if (!xs || xs.length < 2) return;
    ctx.beginPath();
    for (var i = 0; i < xs.length; ++i) {
      var p = this.toScreen(xs[i], ys[i]);
      if (i === 0) ctx.moveTo(p[0], p[1]); else ctx.lineTo(p[0], p[1]);
    }
    ctx.strokeStyle = color;
    ctx.lineWidth = width * this.dpr;
    ctx.setLineDash(dash ? dash.map(function (d) { return d * this.dpr; }, this) : []);
    ctx.stroke();
    ctx.setLineDash([]);
  };
  MapView.prototype.polygon = function (ctx, pts, fill, stroke, width) {
    if (!pts || pts.length < 3) return;
    ctx.beginPath();
    for (var i = 0; i < pts.length; ++i) {
      var p = this.toScreen(pts[i][0], pts[i][1]);
      if (i === 0) ctx.moveTo(p[0], p[1]); else ctx.lineTo(p[0], p[1]);
    }
    ctx.closePath();
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = (width || 1.5) * this.dpr; ctx.stroke(); }
  };
  MapView.prototype.disc = function (ctx, x, y, radius, fill, stroke) {
    var p = this.toScreen(x, y);
    ctx.beginPath();
    ctx.arc(p[0], p[1], Math.max(radius * this.scale(), 1), 0, 2 * Math.PI);
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = 1.5 * this.dpr; ctx.stroke(); }
  };
  MapView.prototype.shape = function (ctx, shape, offset, fill, stroke) {
    var ox = offset ? offset[0] : 0, oy = offset ? offset[1] : 0;
    if (shape.disc) this.disc(ctx, shape.disc[0] + ox, shape.disc[1] + oy, shape.radius, fill, stroke);
    else this.polygon(ctx, shape.polygon.map(function (p) { return [p[0] + ox, p[1] + oy]; }), fill, stroke);
  };
  MapView.prototype.marker = function (ctx, x, y, yaw, color, label) {
    if (x === null || y === null || x === undefined) return;
    var p = this.toScreen(x, y), r = 7 * this.dpr;
    ctx.beginPath();
    ctx.arc(p[0], p[1], r, 0, 2 * Math.PI);
    ctx.fillStyle = color;
    ctx.fill();
    ctx.strokeStyle = "#fff";
    ctx.lineWidth = 2 * this.dpr;
    ctx.stroke();
    if (yaw !== null && yaw !== undefined && isFinite(yaw)) {
      ctx.beginPath();
      ctx.moveTo(p[0], p[1]);
      ctx.lineTo(p[0] + 2.4 * r * Math.cos(yaw), p[1] - 2.4 * r * Math.sin(yaw));
      ctx.strokeStyle = color;
      ctx.stroke();
    }
    if (label) {
      ctx.fillStyle = "#111";
      ctx.font = (12 * this.dpr) + "px system-ui, sans-serif";
      ctx.fillText(label, p[0] + r + 3, p[1] - r);
    }
  };
  MapView.prototype.footprint = function (ctx, robot, x, y, yaw, fill, stroke) {
    var c = Math.cos(yaw), s = Math.sin(yaw);
    var pts = robot.footprint.map(function (p) { return [x + c * p[0] - s * p[1], y + s * p[0] + c * p[1]]; });
    if (pts.length >= 3) this.polygon(ctx, pts, fill, stroke, 2);
    else this.disc(ctx, x, y, 0.1, fill, stroke);
    var a = this.toScreen(x, y), b = this.toScreen(x + 0.4 * c, y + 0.4 * s);
    ctx.beginPath();
    ctx.moveTo(a[0], a[1]);
    ctx.lineTo(b[0], b[1]);
    ctx.strokeStyle = stroke;
    ctx.lineWidth = 2 * this.dpr;
    ctx.stroke();
  };
  // The executed (or planned) path as segments coloured by speed.
  MapView.prototype.speedPath = function (ctx, traj, vmax, width) {
    var n = traj.t.length, step = Math.max(1, Math.floor(n / 3000));
    ctx.lineWidth = width * this.dpr;
    ctx.lineCap = "round";
    for (var i = 0; i + step < n; i += step) {
      var a = this.toScreen(traj.x[i], traj.y[i]), b = this.toScreen(traj.x[i + step], traj.y[i + step]);
      ctx.beginPath();
      ctx.moveTo(a[0], a[1]);
      ctx.lineTo(b[0], b[1]);
      ctx.strokeStyle = speedColor(traj.speed[i], vmax);
      ctx.stroke();
    }
    ctx.lineCap = "butt";
  };

  // ---------------------------------------------------------------- time plots with a cursor
  // series: [{name, t: [], v: [], color, step}], bands: [{value, label}] (limits), opts: {title, unit, period}
  function TimePlot(parent, opts) {
    this.opts = opts;
    el("div", { className: "kv-plot-title", text: opts.title }, parent);
    var legend = el("div", { className: "kv-legend" }, parent);
    opts.series.forEach(function (s) {
      if (!s.name) return;  // further runs of a planner already in the legend
      var span = el("span", null, legend);
      var i = el("i", null, span);
      i.style.background = s.color;
      span.appendChild(document.createTextNode(s.name));
    });
    if (opts.limits && opts.limits.length) {
      var span = el("span", null, legend), i = el("i", null, span);
      i.style.background = "#c0392b";
      span.appendChild(document.createTextNode("limits"));
    }
    this.canvas = el("canvas", { className: "kv-plot" }, parent);
    var t0 = Infinity, t1 = -Infinity, v0 = Infinity, v1 = -Infinity;
    opts.series.forEach(function (s) {
      for (var i = 0; i < s.t.length; ++i) {
        if (s.v[i] === null || !isFinite(s.v[i])) continue;
        t0 = Math.min(t0, s.t[i]); t1 = Math.max(t1, s.t[i]);
        v0 = Math.min(v0, s.v[i]); v1 = Math.max(v1, s.v[i]);
      }
    });
    (opts.limits || []).forEach(function (l) { if (isFinite(l.value)) { v0 = Math.min(v0, l.value); v1 = Math.max(v1, l.value); } });
    if (!isFinite(t0)) { t0 = 0; t1 = 1; v0 = 0; v1 = 1; this.empty = true; }
    if (opts.t0 !== undefined) { t0 = opts.t0; t1 = opts.t1; }
    if (t1 <= t0) t1 = t0 + 1;
    if (v1 <= v0) { v1 = v0 + 1; }
    var pad = 0.06 * (v1 - v0);
    this.t0 = t0; this.t1 = t1; this.v0 = v0 - pad; this.v1 = v1 + pad;
    if (opts.floor !== undefined && v0 >= opts.floor) this.v0 = opts.floor;  // e.g. times: never below 0
    this.cursor = null;
    var self = this;
    this.canvas.addEventListener("mousemove", function (e) {
      var t = self.timeAt(e.offsetX);
      var lines = ["t " + fmt(t, 2) + " s"];
      opts.series.forEach(function (s) {
        if (!s.t.length) return;
        var i = bracket(s.t, t);
        if (!s.step && i + 1 < s.t.length && Math.abs(s.t[i + 1] - t) < Math.abs(s.t[i] - t)) ++i;
        lines.push(s.name + " " + fmt(s.v[i], 3) + (opts.unit ? " " + opts.unit : ""));
      });
      showTooltip(lines.join("\n"), e.clientX, e.clientY);
    });
    this.canvas.addEventListener("mouseleave", hideTooltip);
    this.canvas.addEventListener("click", function (e) { if (opts.onPick) opts.onPick(self.timeAt(e.offsetX)); });
  }
  TimePlot.prototype.geometry = function () {
    var dpr = window.devicePixelRatio || 1;
    return { left: 46 * dpr, right: this.canvas.width - 8 * dpr, top: 6 * dpr, bottom: this.canvas.height - 18 * dpr, dpr: dpr };
  };
  TimePlot.prototype.timeAt = function (cssX) {
    var g = this.geometry(), x = cssX * g.dpr;
    return this.t0 + clamp((x - g.left) / (g.right - g.left), 0, 1) * (this.t1 - this.t0);
  };
  TimePlot.prototype.render = function () {
    fitCanvas(this.canvas);
    var ctx = this.canvas.getContext("2d"), g = this.geometry(), self = this;
    var X = function (t) { return g.left + (t - self.t0) / (self.t1 - self.t0) * (g.right - g.left); };
    var Y = function (v) { return g.bottom - (v - self.v0) / (self.v1 - self.v0) * (g.bottom - g.top); };
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.font = (10 * g.dpr) + "px system-ui, sans-serif";
    ctx.fillStyle = "#555";
    ctx.strokeStyle = "#e3e5e8";
    ctx.lineWidth = 1;
    for (var k = 0; k <= 4; ++k) {
      var v = this.v0 + k / 4 * (this.v1 - this.v0), y = Y(v);
      ctx.beginPath(); ctx.moveTo(g.left, y); ctx.lineTo(g.right, y); ctx.stroke();
      ctx.fillText(fmt(v, Math.abs(this.v1 - this.v0) < 0.2 ? 3 : 2), 2 * g.dpr, y + 3 * g.dpr);
    }
    for (var q = 0; q <= 5; ++q) {
      var t = this.t0 + q / 5 * (this.t1 - this.t0);
      ctx.fillText(fmt(t, 1), X(t) - 8 * g.dpr, this.canvas.height - 4 * g.dpr);
    }
    (this.opts.limits || []).forEach(function (l) {
      if (!isFinite(l.value)) return;
      ctx.strokeStyle = "#c0392b";
      ctx.setLineDash([5 * g.dpr, 4 * g.dpr]);
      ctx.beginPath(); ctx.moveTo(g.left, Y(l.value)); ctx.lineTo(g.right, Y(l.value)); ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = "#c0392b";
      ctx.fillText(l.label, g.right - ctx.measureText(l.label).width - 2, Y(l.value) - 2 * g.dpr);
    });
    this.opts.series.forEach(function (s) {
      ctx.strokeStyle = s.color;
      ctx.lineWidth = 1.4 * g.dpr;
      ctx.beginPath();
      var pen = false, lastY = 0, step = Math.max(1, Math.floor(s.t.length / 2000));
      for (var i = 0; i < s.t.length; i += step) {
        if (s.v[i] === null || !isFinite(s.v[i])) { pen = false; continue; }
        var x = X(s.t[i]), y = Y(s.v[i]);
        if (!pen) { ctx.moveTo(x, y); pen = true; }
        else if (s.step) { ctx.lineTo(x, lastY); ctx.lineTo(x, y); }  // held until the next cycle
        else ctx.lineTo(x, y);
        lastY = y;
      }
      ctx.stroke();
    });
    if (this.empty) {
      ctx.fillStyle = "#8e1b10";
      ctx.fillText("no data", g.left + 8, g.top + 14 * g.dpr);
    }
    if (this.cursor !== null) {
      ctx.strokeStyle = "#111";
      ctx.lineWidth = 1.2 * g.dpr;
      ctx.beginPath(); ctx.moveTo(X(this.cursor), g.top); ctx.lineTo(X(this.cursor), g.bottom); ctx.stroke();
    }
  };

  // ---------------------------------------------------------------- layer checkboxes
  function layerBoxes(parent, layers, names, onChange) {
    var box = el("div", { className: "kv-layers" }, parent);
    names.forEach(function (n) {
      var label = el("label", null, box), input = el("input", { type: "checkbox", "data-layer": n[0] }, label);
      input.checked = !!layers[n[0]];
      label.appendChild(document.createTextNode(" " + n[1]));
      input.addEventListener("change", function () { onChange(n[0], input.checked); });
    });
    return box;
  }

  function checksum(canvas) {
    var d = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data, h = 2166136261;
    for (var i = 0; i < d.length; i += 4) { h ^= d[i] + 3 * d[i + 1] + 7 * d[i + 2]; h = Math.imul(h, 16777619) >>> 0; }
    return h;
  }

  // ---------------------------------------------------------------- plan and run views
  function outcomeBadge(text, cls) {
    var o = document.getElementById("kv-outcome");
    o.textContent = text;
    o.className = cls;
  }

  function timedView(data, app) {
    var isRun = data.kind === "run";
    var traj = isRun ? data.executed : data.trajectory;
    var robot = data.robot, limits = robot.limits, vmax = limits.max_vel_x || 1;
    var hasTraj = traj && traj.t && traj.t.length > 0;
    var tStart = hasTraj ? traj.t[0] : 0, tEnd = hasTraj ? traj.t[traj.t.length - 1] : 0;
    var state = { t: tStart, playing: false, speed: 1, plan: -1 };
    var layers = { lethal: true, inscribed: true, inflated: true, plans: true, allplans: false, executed: true,
                   footprint: true, moving: true, world: true, via: true, frontend: true };

    // Outcome first: a failed plan or run says so at the top, above whatever there is to draw.
    var mapPanel = el("section", { className: "kv-panel kv-map-panel" }, app);
    if (isRun) {
      var o = data.outcome;
      outcomeBadge(o.result, o.success ? "ok" : "bad");
      if (!o.success) {
        var msg = o.result + (o.collisions ? " — " + o.collisions + " collision(s)" : "") +
                  (o.error ? " — last error: " + o.error : "");
        el("div", { className: "kv-banner bad", text: msg }, mapPanel);
      }
    } else {
      var ok = data.status === "exact";
      outcomeBadge(data.status || "unknown", ok ? "ok" : (hasTraj ? "warn" : "bad"));
      if (!ok) el("div", { className: "kv-banner " + (hasTraj ? "warn" : "bad"),
                           text: (hasTraj ? "approximate solution" : "no solution") + (data.reason ? ": " + data.reason : "") }, mapPanel);
    }
    if (!hasTraj) el("div", { className: "kv-banner bad", text: isRun ? "the run has no executed states" : "no trajectory to show: the map and the query only" }, mapPanel);

    var canvas = el("canvas", { id: "kv-map" }, mapPanel);
    var controls = el("div", { className: "kv-controls" }, mapPanel);
    var play = el("button", { id: "kv-play", text: "▶ play" }, controls);
    var back = el("button", { id: "kv-step-back", text: "◀ step", title: "one step back" }, controls);
    var fwd = el("button", { id: "kv-step", text: "step ▶", title: "one step forward" }, controls);
    var speedSel = el("select", { id: "kv-speed" }, controls);
    [1, 4, 16].forEach(function (k) { el("option", { value: k, text: "×" + k }, speedSel); });
    var slider = el("input", { id: "kv-time", type: "range", min: tStart, max: tEnd, step: "any", value: tStart }, controls);
    var timeLabel = el("span", { id: "kv-time-label" }, controls);
    var planSel = null;
    if (isRun && data.plans.length) {
      planSel = el("select", { id: "kv-plan", title: "global plan shown" }, controls);
      el("option", { value: -1, text: "plan at the cursor" }, planSel);
      data.plans.forEach(function (p, i) {
        el("option", { value: i, text: "plan " + (i + 1) + " at " + fmt(p.t0, 1) + " s (" + fmt(p.length_m, 1) + " m)" }, planSel);
      });
      planSel.addEventListener("change", function () { state.plan = Number(planSel.value); view.render(); });
    }
    var layerNames = [["lethal", "lethal"], ["inscribed", "inscribed"], ["inflated", "inflated"]];
    if (isRun) layerNames = layerNames.concat([["plans", "global plan"], ["allplans", "all plans"], ["executed", "executed path"],
      ["footprint", "footprint"], ["moving", "moving obstacles"], ["world", "unknown to the map"]]);
    else layerNames = layerNames.concat([["executed", "trajectory"], ["frontend", "front end"], ["footprint", "footprint"], ["via", "via points"]]);
    layerBoxes(mapPanel, layers, layerNames, function (name, on) { hook.setLayer(name, on); });
    var readout = el("div", { className: "kv-readout", id: "kv-readout" }, mapPanel);

    var step = isRun ? (data.period_s || 0.1) : 0.1;

    function activePlan(t) {
      if (!isRun || !data.plans.length) return -1;
      if (state.plan >= 0) return state.plan;
      var k = -1;
      for (var i = 0; i < data.plans.length; ++i) if (data.plans[i].t0 <= t + 1e-9) k = i;
      return k;
    }
    function movingAt(m, t) {
      var s = sampleAt({ t: m.t, x: m.x, y: m.y }, t, ["x", "y"]);
      return [s.x, s.y];
    }

    var focus = [Infinity, Infinity, -Infinity, -Infinity];
    function include(x, y) {
      if (x === null || y === null || x === undefined || !isFinite(x) || !isFinite(y)) return;
      focus = [Math.min(focus[0], x), Math.min(focus[1], y), Math.max(focus[2], x), Math.max(focus[3], y)];
    }
    if (hasTraj) for (var fi = 0; fi < traj.t.length; ++fi) include(traj.x[fi], traj.y[fi]);
    if (data.start) include(data.start[0], data.start[1]);
    (isRun ? data.goals.map(function (g) { return [g.x, g.y]; }) : [data.goal || []]).forEach(function (g) { include(g[0], g[1]); });
    if (isRun) data.plans.forEach(function (p) { for (var i = 0; i < p.x.length; ++i) include(p.x[i], p.y[i]); });
    var view = new MapView(canvas, data.map, {
      layers: layers,
      focus: focus,
      hoverText: function (x, y) {
        if (!hasTraj) return "";
        var best = -1, bd = Infinity, n = traj.t.length, stepN = Math.max(1, Math.floor(n / 4000));
        for (var i = 0; i < n; i += stepN) {
          var d = (traj.x[i] - x) * (traj.x[i] - x) + (traj.y[i] - y) * (traj.y[i] - y);
          if (d < bd) { bd = d; best = i; }
        }
        if (best < 0 || Math.sqrt(bd) > 0.5) return "";
        return "\npath at t " + fmt(traj.t[best]) + " s: speed " + fmt(traj.speed[best]) + " m/s";
      },
      draw: function (ctx, v) {
        var t = state.t;
        if (isRun && layers.world) {
          data.world.added.forEach(function (s) { v.shape(ctx, s, null, "rgba(231,76,60,0.55)", "#c0392b"); });
          data.world.removed.forEach(function (s) { v.shape(ctx, s, null, "rgba(46,204,113,0.35)", "#1e8449"); });
        }
        if (isRun && layers.allplans) data.plans.forEach(function (p) { v.polyline(ctx, p.x, p.y, "rgba(80,80,80,0.35)", 1); });
        var k = activePlan(t);
        if (isRun && layers.plans && k >= 0) v.polyline(ctx, data.plans[k].x, data.plans[k].y, "#e67e22", 2.2, [6, 4]);
        if (!isRun && layers.frontend && data.front_end) v.polyline(ctx, data.front_end.x, data.front_end.y, "#7f8c8d", 1.5, [5, 4]);
        if (hasTraj && layers.executed) v.speedPath(ctx, traj, vmax, 3);
        if (isRun) (data.collisions || []).forEach(function (c) { v.marker(ctx, c.x, c.y, null, "#c0392b", "contact " + fmt(c.t, 1) + " s"); });
        if (isRun && layers.moving) data.moving.forEach(function (m) {
          var p = movingAt(m, t);
          v.shape(ctx, m.body, p, "rgba(142,68,173,0.55)", "#6c3483");
        });
        if (!isRun && layers.via) (data.via || []).forEach(function (p, i) { v.marker(ctx, p[0], p[1], p.length > 2 ? p[2] : null, "#16a085", "via " + (i + 1)); });
        var start = data.start || [];
        v.marker(ctx, start[0], start[1], start.length > 2 ? start[2] : null, "#2980b9", "start");
        var goals = isRun ? data.goals.map(function (g) { return [g.x, g.y, g.yaw]; }) : [data.goal || []];
        goals.forEach(function (g, i) { v.marker(ctx, g[0], g[1], g.length > 2 ? g[2] : null, "#27ae60", goals.length > 1 ? "goal " + (i + 1) : "goal"); });
        if (hasTraj && layers.footprint) {
          var p = hook.robotPose();
          v.footprint(ctx, robot, p.x, p.y, p.yaw, "rgba(41,128,185,0.35)", "#1b4f72");
        }
      }
    });

    // Side: plots against the limits, compute against the period, events.
    var side = el("section", { className: "kv-side" }, app);
    var plots = [];
    function addPlot(opts) {
      var panel = el("div", { className: "kv-panel" }, side);
      opts.onPick = function (t) { hook.setTime(t); };
      opts.t0 = tStart; opts.t1 = tEnd > tStart ? tEnd : tStart + 1;
      var p = new TimePlot(panel, opts);
      plots.push(p);
      return p;
    }
    if (hasTraj) {
      addPlot({ title: "body-frame velocity [m/s]", unit: "m/s", series: [
        { name: "forward vx", t: traj.t, v: traj.bvx, color: "#2980b9" },
        { name: "lateral vy", t: traj.t, v: traj.bvy, color: "#27ae60" }],
        limits: [{ value: limits.max_vel_x, label: "max_vel_x" }, { value: -limits.max_vel_x_backwards, label: "−max_vel_x_backwards" },
                 { value: limits.max_vel_y, label: "max_vel_y" }, { value: -limits.max_vel_y, label: "−max_vel_y" }].filter(function (l) { return l.value !== 0; }) });
      addPlot({ title: "yaw rate [rad/s]", unit: "rad/s", series: [{ name: "wz", t: traj.t, v: traj.wz, color: "#8e44ad" }],
        limits: [{ value: limits.max_vel_theta, label: "max_vel_theta" }, { value: -limits.max_vel_theta, label: "−max_vel_theta" }] });
      addPlot({ title: "body-frame acceleration [m/s²]", unit: "m/s²", series: [
        { name: "forward ax", t: traj.t, v: traj.bax, color: "#2980b9" },
        { name: "lateral ay", t: traj.t, v: traj.bay, color: "#27ae60" }],
        limits: [{ value: limits.acc_lim_x, label: "acc_lim_x" }, { value: -limits.acc_lim_x, label: "−acc_lim_x" },
                 { value: limits.acc_lim_y, label: "acc_lim_y" }, { value: -limits.acc_lim_y, label: "−acc_lim_y" }].filter(function (l) { return l.value !== 0; }) });
    }
    if (isRun) {
      var c = data.cycles, ms = function (a) { return a.map(function (v) { return v === null ? null : 1000 * v; }); };
      addPlot({ title: "compute per local cycle [ms] against the period", unit: "ms", series: [
        { name: "global", t: c.t, v: ms(c.global_s), color: "#e67e22", step: true },
        { name: "local", t: c.t, v: ms(c.local_s), color: "#2980b9", step: true },
        { name: "costmap", t: c.t, v: ms(c.costmap_s), color: "#7f8c8d", step: true }],
        limits: [{ value: 1000 * data.period_s, label: "period" }], floor: 0 });
      addPlot({ title: "footprint clearance to the true world [m]", unit: "m", series: [
        { name: "clearance", t: c.t, v: c.clearance_m, color: "#16a085", step: true }], limits: [{ value: 0, label: "contact" }], floor: 0 });
      var evPanel = el("div", { className: "kv-panel" }, side);
      el("div", { className: "kv-plot-title", text: "events" }, evPanel);
      var evList = el("div", { className: "kv-events", id: "kv-events" }, evPanel);
      (data.events || []).forEach(function (e) {
        var row = el("div", { text: fmt(e.t, 2) + " s  " + e.kind + (e.detail ? ": " + e.detail : "") }, evList);
        row.addEventListener("click", function () { hook.setTime(e.t); });
      });
      if (!data.events || !data.events.length) el("div", { text: "none" }, evList);
    } else if (data.summary) {
      var sp = el("div", { className: "kv-panel" }, side);
      el("div", { className: "kv-plot-title", text: "plan" }, sp);
      var s = data.summary;
      el("div", { className: "kv-readout", text: "planner " + s.planner + " (" + s.model + ")\nplanning " + fmt(1000 * s.planning_time_s, 1) +
        " ms, " + s.expansions + " expansions\nduration " + fmt(s.duration_s) + " s, length " + fmt(s.length_m) + " m, effort " +
        fmt(s.effort, 3) + ", cost " + fmt(s.cost, 3) + "\nmin clearance " + fmt(s.min_clearance_m, 3) + " m" }, sp);
    }

    function updateReadout() {
      var lines = ["t " + fmt(state.t, 2) + " / " + fmt(tEnd, 2) + " s"];
      if (hasTraj) {
        var p = sampleAt(traj, state.t, ["x", "y", "yaw", "bvx", "bvy", "wz", "speed"]);
        lines.push("pose x " + fmt(p.x) + " y " + fmt(p.y) + " yaw " + fmt(p.yaw) + "   speed " + fmt(p.speed) + " m/s");
        lines.push("body vx " + fmt(p.bvx) + " vy " + fmt(p.bvy) + " m/s, wz " + fmt(p.wz) + " rad/s");
      }
      if (isRun) {
        var k = activePlan(state.t);
        lines.push("global plan " + (k >= 0 ? (k + 1) + " of " + data.plans.length : "none yet"));
        var rows = document.querySelectorAll("#kv-events div"), last = -1;
        (data.events || []).forEach(function (e, i) { if (e.t <= state.t + 1e-9) last = i; });
        rows.forEach(function (r, i) { r.className = i === last ? "now" : ""; });
      }
      readout.textContent = lines.join("\n");
      timeLabel.textContent = fmt(state.t, 2) + " s";
    }
    function renderAll() {
      view.render();
      plots.forEach(function (p) { p.cursor = state.t; p.render(); });
      updateReadout();
    }

    hook.setTime = function (t) {
      state.t = clamp(Number(t), tStart, tEnd);
      slider.value = state.t;
      renderAll();
      return state.t;
    };
    hook.time = function () { return state.t; };
    hook.robotPose = function () {
      if (!hasTraj) return null;
      var p = sampleAt(traj, state.t, ["x", "y", "yaw"]);
      return { t: state.t, x: p.x, y: p.y, yaw: p.yaw };
    };
    hook.setLayer = function (name, on) {
      if (!(name in layers)) throw new Error("no layer '" + name + "'");
      layers[name] = !!on;
      var box = document.querySelector('input[data-layer="' + name + '"]');
      if (box) box.checked = !!on;
      if (name === "lethal" || name === "inscribed" || name === "inflated") view.rebuild();
      renderAll();
    };
    hook.layers = function () { return Object.keys(layers); };
    hook.mapChecksum = function () { return checksum(canvas); };
    hook.play = function (on) { setPlaying(on); };

    slider.addEventListener("input", function () { hook.setTime(Number(slider.value)); });
    speedSel.addEventListener("change", function () { state.speed = Number(speedSel.value); });
    fwd.addEventListener("click", function () { setPlaying(false); hook.setTime(state.t + step); });
    back.addEventListener("click", function () { setPlaying(false); hook.setTime(state.t - step); });
    var last = null;
    function frame(now) {
      if (!state.playing) return;
      if (last !== null) {
        var t = state.t + state.speed * (now - last) / 1000;
        if (t >= tEnd) { t = tEnd; setPlaying(false); }
        hook.setTime(t);
      }
      last = now;
      if (state.playing) requestAnimationFrame(frame);
    }
    function setPlaying(on) {
      state.playing = !!on && hasTraj;
      play.textContent = state.playing ? "❚❚ pause" : "▶ play";
      last = null;
      if (state.playing) {
        if (state.t >= tEnd) hook.setTime(tStart);
        requestAnimationFrame(frame);
      }
    }
    play.addEventListener("click", function () { setPlaying(!state.playing); });
    window.addEventListener("resize", renderAll);
    renderAll();
  }

  // ---------------------------------------------------------------- benchmark view
  var PALETTE = ["#2980b9", "#e67e22", "#27ae60", "#8e44ad", "#c0392b", "#16a085", "#d35400", "#2c3e50", "#7f8c8d", "#f1c40f"];
  function quantile(sorted, q) {
    if (!sorted.length) return NaN;
    var pos = (sorted.length - 1) * q, lo = Math.floor(pos), hi = Math.ceil(pos);
    return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo);
  }
  function boxPlot(parent, title, planners, valuesOf, unit) {
    var panel = el("div", { className: "kv-panel" }, parent);
    el("div", { className: "kv-plot-title", text: title }, panel);
    var canvas = el("canvas", { className: "kv-plot" }, panel);
    canvas.style.height = "170px";
    var stats = planners.map(function (p) {
      var v = valuesOf(p).filter(function (x) { return x !== null && isFinite(x); }).sort(function (a, b) { return a - b; });
      return { planner: p, values: v, q1: quantile(v, 0.25), med: quantile(v, 0.5), q3: quantile(v, 0.75), lo: v[0], hi: v[v.length - 1] };
    });
    function render() {
      fitCanvas(canvas);
      var ctx = canvas.getContext("2d"), dpr = window.devicePixelRatio || 1, W = canvas.width, H = canvas.height;
      var left = 50 * dpr, bottom = H - 30 * dpr, top = 8 * dpr;
      ctx.clearRect(0, 0, W, H);
      var lo = Infinity, hi = -Infinity;
      stats.forEach(function (s) { if (s.values.length) { lo = Math.min(lo, s.lo); hi = Math.max(hi, s.hi); } });
      if (!isFinite(lo)) { lo = 0; hi = 1; }
      if (hi <= lo) { hi = lo + 1; lo = Math.max(0, lo - 1); }
      var pad = 0.05 * (hi - lo); lo -= pad; hi += pad;
      var Y = function (v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };
      ctx.font = (10 * dpr) + "px system-ui, sans-serif";
      ctx.strokeStyle = "#e3e5e8"; ctx.fillStyle = "#555";
      for (var k = 0; k <= 4; ++k) {
        var v = lo + k / 4 * (hi - lo);
        ctx.beginPath(); ctx.moveTo(left, Y(v)); ctx.lineTo(W, Y(v)); ctx.stroke();
        ctx.fillText(fmt(v, hi - lo < 1 ? 3 : 2), 2 * dpr, Y(v) + 3 * dpr);
      }
      var w = (W - left) / Math.max(1, stats.length);
      stats.forEach(function (s, i) {
        var x = left + (i + 0.5) * w, bw = Math.min(40 * dpr, 0.5 * w), color = PALETTE[i % PALETTE.length];
        ctx.fillStyle = "#333";
        var name = s.planner.length > 16 ? s.planner.slice(0, 15) + "…" : s.planner;
        ctx.fillText(name, x - ctx.measureText(name).width / 2, H - 16 * dpr);
        ctx.fillText("n=" + s.values.length, x - 10 * dpr, H - 4 * dpr);
        if (!s.values.length) {
          ctx.fillStyle = "#c0392b";
          ctx.fillText("never solved", x - ctx.measureText("never solved").width / 2, 0.5 * (top + bottom));
          return;
        }
        ctx.strokeStyle = color; ctx.lineWidth = 1.5 * dpr;
        ctx.beginPath(); ctx.moveTo(x, Y(s.lo)); ctx.lineTo(x, Y(s.q1)); ctx.moveTo(x, Y(s.q3)); ctx.lineTo(x, Y(s.hi)); ctx.stroke();
        ctx.fillStyle = color + "55";
        ctx.fillRect(x - bw / 2, Y(s.q3), bw, Math.max(1, Y(s.q1) - Y(s.q3)));
        ctx.strokeRect(x - bw / 2, Y(s.q3), bw, Math.max(1, Y(s.q1) - Y(s.q3)));
        ctx.beginPath(); ctx.moveTo(x - bw / 2, Y(s.med)); ctx.lineTo(x + bw / 2, Y(s.med)); ctx.lineWidth = 2.5 * dpr; ctx.stroke();
      });
    }
    canvas.addEventListener("mousemove", function (e) {
      var dpr = window.devicePixelRatio || 1, left = 50 * dpr, w = (canvas.width - left) / Math.max(1, stats.length);
      var i = Math.floor((e.offsetX * dpr - left) / w);
      if (i < 0 || i >= stats.length) { hideTooltip(); return; }
      var s = stats[i];
      showTooltip(s.planner + "\nn " + s.values.length + (s.values.length ? "\nmin " + fmt(s.lo, 3) + "\nq1 " + fmt(s.q1, 3) + "\nmedian " +
        fmt(s.med, 3) + "\nq3 " + fmt(s.q3, 3) + "\nmax " + fmt(s.hi, 3) + (unit ? " " + unit : "") : "\nnever solved"), e.clientX, e.clientY);
    });
    canvas.addEventListener("mouseleave", hideTooltip);
    window.addEventListener("resize", render);
    return render;
  }

  function benchmarkView(data, app) {
    var planners = data.planners || [];
    var problems = data.problems || [];
    var anySolved = problems.some(function (p) { return planners.some(function (n) { return (p.runs[n] || []).some(function (r) { return r.solved; }); }); });
    outcomeBadge(problems.length + " problems, " + planners.length + " planners", anySolved ? "ok" : "bad");
    var mapPanel = el("section", { className: "kv-panel kv-map-panel" }, app);
    if (!problems.length) el("div", { className: "kv-banner bad", text: "the database has no problems" }, mapPanel);
    else if (!anySolved) el("div", { className: "kv-banner bad", text: "no planner solved any problem" }, mapPanel);
    var controls = el("div", { className: "kv-controls" }, mapPanel);
    el("span", { text: "problem" }, controls);
    var sel = el("select", { id: "kv-problem" }, controls);
    el("option", { value: -1, text: "all problems" }, sel);
    problems.forEach(function (p, i) {
      el("option", { value: i, text: "#" + p.index + " " + p.map + " (" + fmt(p.start[0], 1) + ", " + fmt(p.start[1], 1) + ") → (" +
        fmt(p.goal[0], 1) + ", " + fmt(p.goal[1], 1) + ")" }, sel);
    });
    var canvas = el("canvas", { id: "kv-map" }, mapPanel);
    var layers = { lethal: true, inscribed: true, inflated: true, solutions: true };
    layerBoxes(mapPanel, layers, [["lethal", "lethal"], ["inscribed", "inscribed"], ["inflated", "inflated"], ["solutions", "solutions"]],
               function (n, on) { hook.setLayer(n, on); });
    var legend = el("div", { className: "kv-legend" }, mapPanel);
    planners.forEach(function (n, pi) {
      var span = el("span", null, legend), i = el("i", null, span);
      i.style.background = PALETTE[pi % PALETTE.length];
      span.appendChild(document.createTextNode(n));
    });
    el("div", { className: "kv-readout", text: "host " + (data.host || "?") + "  " + (data.version || "") + "  " + (data.date || "") }, mapPanel);
    var side = el("section", { className: "kv-side", id: "kv-bench-side" }, app);
    var views = [];
    var current = -1, view = null;

    function runsOf(planner) {
      var list = [];
      problems.forEach(function (p, i) { if (current < 0 || current === i) list = list.concat(p.runs[planner] || []); });
      return list;
    }
    function showMap() {
      var p = problems[current < 0 ? 0 : current];
      if (!p || p.map_index < 0 || !data.maps[p.map_index]) { view = null; return; }
      if (!views[p.map_index]) views[p.map_index] = new MapView(canvas, data.maps[p.map_index], { layers: layers, draw: function (ctx, v) {
        problems.forEach(function (q, i) {
          if (q.map_index !== p.map_index || (current >= 0 && i !== current)) return;
          if (layers.solutions) planners.forEach(function (n, pi) {
            ((q.solutions || {})[n] || []).forEach(function (path) {
              if (path) v.polyline(ctx, path.x, path.y, PALETTE[pi % PALETTE.length], 2);
            });
          });
          v.marker(ctx, q.start[0], q.start[1], null, "#2980b9", current >= 0 ? "start" : "#" + q.index);
          v.marker(ctx, q.goal[0], q.goal[1], null, "#27ae60", current >= 0 ? "goal" : null);
          v.polyline(ctx, [q.start[0], q.goal[0]], [q.start[1], q.goal[1]], "rgba(0,0,0,0.3)", 1, [3, 3]);
        });
      } });
      view = views[p.map_index];
      view.render();
    }
    function showStats() {
      side.innerHTML = "";
      var table = el("table", { className: "kv-table", id: "kv-bench-table" }, el("div", { className: "kv-panel" }, side));
      var head = el("tr", null, el("thead", null, table));
      ["planner", "runs", "solved", "valid", "time med [s]", "cost med", "duration med [s]"].forEach(function (h) { el("th", { text: h }, head); });
      var body = el("tbody", null, table);
      planners.forEach(function (n) {
        var rs = runsOf(n), solved = rs.filter(function (r) { return r.solved; });
        var med = function (key, list) { return quantile(list.map(function (r) { return r[key]; }).filter(function (v) { return v !== null; }).sort(function (a, b) { return a - b; }), 0.5); };
        var row = el("tr", null, body);
        el("td", { text: n }, row);
        el("td", { text: rs.length }, row);
        el("td", { text: rs.length ? fmt(100 * solved.length / rs.length, 0) + " %" : "–", className: solved.length ? "" : "kv-never" }, row);
        el("td", { text: rs.length ? fmt(100 * rs.filter(function (r) { return r.valid; }).length / rs.length, 0) + " %" : "–" }, row);
        el("td", { text: fmt(med("time", rs), 3) }, row);
        el("td", { text: solved.length ? fmt(med("kinodynamic_cost", solved), 3) : "never solved", className: solved.length ? "" : "kv-never" }, row);
        el("td", { text: fmt(med("duration", solved), 2) }, row);
      });
      var renders = [];
      renders.push(boxPlot(side, "planning time [s] (all runs)", planners, function (n) { return runsOf(n).map(function (r) { return r.time; }); }, "s"));
      [["kinodynamic_cost", "kinodynamic cost (solved runs)", ""], ["duration", "executed duration [s] (solved runs)", "s"],
       ["effort", "effort J (solved runs)", ""], ["path_length", "path length [m] (solved runs)", "m"],
       ["min_clearance", "min clearance [m] (solved runs)", "m"]].forEach(function (c) {
        renders.push(boxPlot(side, c[1], planners, function (n) { return runsOf(n).filter(function (r) { return r.solved; }).map(function (r) { return r[c[0]]; }); }, c[2]));
      });
      // Cost over time of the anytime planners (the progress table), one line per run.
      var series = [];
      planners.forEach(function (n, pi) {
        var first = true;
        problems.forEach(function (p, i) {
          if (current >= 0 && current !== i) return;
          ((p.progress || {})[n] || []).forEach(function (run) {
            if (!run.length) return;
            series.push({ name: first ? n : "", t: run.map(function (q) { return q[0]; }), v: run.map(function (q) { return q[1]; }),
                          color: PALETTE[pi % PALETTE.length] });
            first = false;
          });
        });
      });
      var pp = el("div", { className: "kv-panel" }, side);
      if (series.length) {
        var plot = new TimePlot(pp, { title: "best cost over time (progress)", series: series, limits: [] });
        renders.push(function () { plot.render(); });
      } else {
        el("div", { className: "kv-plot-title", text: "best cost over time (progress)" }, pp);
        el("div", { text: "the database has no progress for these runs" }, pp);
      }
      renders.forEach(function (r) { r(); });
    }
    hook.selectProblem = function (i) {
      current = Number(i);
      sel.value = current;
      showMap();
      showStats();
    };
    hook.setLayer = function (name, on) {
      if (!(name in layers)) throw new Error("no layer '" + name + "'");
      layers[name] = !!on;
      var box = document.querySelector('input[data-layer="' + name + '"]');
      if (box) box.checked = !!on;
      if (name !== "solutions") views.forEach(function (v) { if (v) v.rebuild(); });
      if (view) view.render();
    };
    // Solutions drawn for the selected problem (all problems of its map when none is selected).
    hook.solutionCount = function () {
      var n = 0;
      problems.forEach(function (q, i) {
        if (current >= 0 && i !== current) return;
        planners.forEach(function (p) { ((q.solutions || {})[p] || []).forEach(function (s) { if (s) ++n; }); });
      });
      return n;
    };
    hook.layers = function () { return Object.keys(layers); };
    hook.mapChecksum = function () { return checksum(canvas); };
    sel.addEventListener("change", function () { hook.selectProblem(sel.value); });
    window.addEventListener("resize", function () { if (view) view.render(); });
    hook.selectProblem(-1);
  }

  // ---------------------------------------------------------------- start
  function start() {
    var app = document.getElementById("kv-app");
    app.innerHTML = "";
    var data;
    try {
      data = JSON.parse(document.getElementById("kinonav-data").textContent);
    } catch (e) {
      outcomeBadge("unreadable data", "bad");
      el("div", { className: "kv-banner bad", text: "the page's data is not valid JSON: " + e.message }, app);
      throw e;
    }
    document.getElementById("kv-title").textContent = data.title || "kinonav";
    hook.kind = data.kind;
    try {
      if (data.kind === "plan" || data.kind === "run") timedView(data, app);
      else if (data.kind === "benchmark") benchmarkView(data, app);
      else throw new Error("unknown view kind '" + data.kind + "'");
    } catch (e) {
      outcomeBadge("cannot show this data", "bad");
      el("div", { className: "kv-banner bad", text: "cannot show this data: " + e.message }, app);
      throw e;
    }
    hook.ready = true;
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
