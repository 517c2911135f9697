// hoplab viewer: draws a run, or a map whose cells open runs, from the JSON in #hoplab-data.
// Self-contained: no network, no library. The page API (window.hoplab) lets tests and users
// drive it: seek(t), play(), pause(), state(), nextHop(), prevHop(), setSpeed(s), and for a map
// grid(), cell(ix, iy), hover(ix, iy), select(ix, iy).
(function () {
  'use strict';
  var errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message)); });

  function num(v) { return v === null || v === undefined ? NaN : v; }
  function el(tag, attrs, parent) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) {
      if (k === 'text') e.textContent = attrs[k]; else e.setAttribute(k, attrs[k]);
    });
    if (parent) parent.appendChild(e);
    return e;
  }
  function fmt(v, d) { return isFinite(v) ? v.toFixed(d) : '-'; }
  function hidpi(canvas, w, h) {
    var r = window.devicePixelRatio || 1;
    canvas.width = Math.round(w * r); canvas.height = Math.round(h * r);
    canvas.style.width = w + 'px'; canvas.style.height = h + 'px';
    var ctx = canvas.getContext('2d');
    ctx.setTransform(r, 0, 0, r, 0, 0);
    return ctx;
  }
  // Largest i with a[i] <= v (0 when v is before the start).
  function floorIndex(a, v) {
    var lo = 0, hi = a.length - 1;
    if (v >= a[hi]) return hi;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (a[mid] <= v) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function niceTicks(lo, hi, count) {
    if (!(hi > lo)) { hi = lo + 1; lo = lo - 1; }
    var raw = (hi - lo) / count, p = Math.pow(10, Math.floor(Math.log10(raw)));
    var step = [1, 2, 5, 10].map(function (m) { return m * p; }).find(function (s) { return s >= raw; });
    var ticks = [];
    for (var v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) ticks.push(v);
    return { ticks: ticks, step: step };
  }
  var palette = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b'];

  // ---- the scene of one run -------------------------------------------------------------
  function Scene(run, width, height) {
    var b = run.bounds, margin = 10;
    this.run = run; this.width = width; this.height = height; this.margin = margin;
    this.scale = (height - 2 * margin) / (b[3] - b[2]);
    this.x0 = b[0]; this.yTop = b[3];
    this.content = (b[1] - b[0]) * this.scale + 2 * margin;
    if (this.content < width) { this.x0 -= (width - this.content) / 2 / this.scale; this.content = width; }
  }
  Scene.prototype.px = function (x) { return this.margin + (x - this.x0) * this.scale; };
  Scene.prototype.py = function (y) { return this.margin + (this.yTop - y) * this.scale; };
  Scene.prototype.left = function (cogX) {
    var l = this.px(cogX) - 0.4 * this.width;
    return Math.min(Math.max(l, 0), Math.max(0, this.content - this.width));
  };
  Scene.prototype.point = function (name, i) {
    var a = this.run[name];
    return a ? { x: num(a[2 * i]), y: num(a[2 * i + 1]) } : null;
  };

  function drawSpring(ctx, a, b, coils, amplitude) {
    var dx = b.x - a.x, dy = b.y - a.y, len = Math.hypot(dx, dy);
    if (!(len > 1)) return;
    var ux = dx / len, uy = dy / len, nx = -uy, ny = ux, end = 0.18 * len;
    ctx.beginPath(); ctx.moveTo(a.x, a.y); ctx.lineTo(a.x + ux * end, a.y + uy * end);
    var n = coils * 2;
    for (var k = 1; k < n; k++) {
      var s = end + (len - 2 * end) * k / n, side = k % 2 ? amplitude : -amplitude;
      ctx.lineTo(a.x + ux * s + nx * side, a.y + uy * s + ny * side);
    }
    ctx.lineTo(b.x - ux * end, b.y - uy * end); ctx.lineTo(b.x, b.y); ctx.stroke();
  }

  Scene.prototype.draw = function (ctx, i) {
    var run = this.run, st = run.style, self = this;
    var cog = this.point('cog', i), left = this.left(cog.x);
    var P = function (p) { return { x: self.px(p.x) - left, y: self.py(p.y) }; };
    ctx.fillStyle = st.sky; ctx.fillRect(0, 0, this.width, this.height);
    // ground
    var tr = run.terrain;
    ctx.beginPath(); ctx.moveTo(this.px(tr[0]) - left, this.height + 5);
    for (var k = 0; k < tr.length; k += 2) ctx.lineTo(this.px(tr[k]) - left, this.py(tr[k + 1]));
    ctx.lineTo(this.px(tr[tr.length - 2]) - left, this.height + 5); ctx.closePath();
    ctx.fillStyle = st.ground_fill; ctx.fill();
    ctx.strokeStyle = st.ground_line; ctx.lineWidth = 2; ctx.stroke();
    // CoG path so far
    ctx.beginPath();
    for (k = 0; k <= i; k++) { var c = P(this.point('cog', k)); if (k) ctx.lineTo(c.x, c.y); else ctx.moveTo(c.x, c.y); }
    ctx.strokeStyle = st.path; ctx.lineWidth = 1.5; ctx.stroke();
    this.drawLabels(ctx, i, left);
    var ref = this.point('ref', i);
    if (ref && isFinite(ref.x)) {
      var g = P(ref); ctx.globalAlpha = 0.45; ctx.fillStyle = st.ghost;
      ctx.beginPath(); ctx.arc(g.x, g.y, run.sizes.cog + 1, 0, 2 * Math.PI); ctx.fill(); ctx.globalAlpha = 1;
    }
    var foot = P(this.point('foot', i)), C = P(cog);
    if (run.body === 'leg') this.drawLeg(ctx, i, P, C, foot);
    else {
      ctx.strokeStyle = st.leg; ctx.lineWidth = 2.5; drawSpring(ctx, C, foot, 7, 6);
      this.disc(ctx, foot, run.sizes.joint, st.body);
      this.disc(ctx, C, run.sizes.mass, st.cog);
    }
    if (!run.ok && i === run.t.length - 1) this.drawFailure(ctx, C);
    return left;
  };
  Scene.prototype.disc = function (ctx, p, r, fill, stroke) {
    ctx.beginPath(); ctx.arc(p.x, p.y, r, 0, 2 * Math.PI); ctx.fillStyle = fill; ctx.fill();
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = 1.5; ctx.stroke(); }
  };
  Scene.prototype.drawLeg = function (ctx, i, P, C, foot) {
    var run = this.run, st = run.style, sz = run.sizes;
    var hipW = this.point('hip', i), hip = P(hipW), knee = P(this.point('knee', i));
    ctx.strokeStyle = st.spring; ctx.lineWidth = 1.5; drawSpring(ctx, C, foot, 8, 4);
    var bw = 2 * sz.body_half_width * this.scale, bh = 2 * sz.body_half_height * this.scale;
    ctx.fillStyle = st.body; ctx.fillRect(hip.x - bw / 2, hip.y - bh / 2, bw, bh);
    ctx.strokeStyle = st.leg; ctx.lineWidth = sz.leg; ctx.lineCap = 'round';
    ctx.beginPath(); ctx.moveTo(hip.x, hip.y); ctx.lineTo(knee.x, knee.y); ctx.lineTo(foot.x, foot.y); ctx.stroke();
    this.disc(ctx, hip, sz.joint, st.joint, st.body);
    this.disc(ctx, knee, sz.joint, st.joint, st.body);
    this.disc(ctx, foot, sz.joint, st.body);
    this.disc(ctx, C, sz.cog, st.cog, st.joint);
  };
  Scene.prototype.drawLabels = function (ctx, i, left) {
    var run = this.run, t = run.t[i];
    ctx.font = '12px sans-serif'; ctx.textAlign = 'center';
    for (var h = 0; h < run.hops.length; h++) {
      var hop = run.hops[h];
      if (hop.t > t) break;
      var x = this.px(isFinite(num(hop.fx)) ? hop.fx : this.point('cog', run.t.length - 1).x) - left;
      ctx.fillStyle = hop.ok ? run.style.label : run.style.failure;
      ctx.fillText(hop.title, x, this.margin + 14); ctx.fillText(hop.detail, x, this.margin + 29);
    }
  };
  Scene.prototype.drawFailure = function (ctx, C) {
    var r = 10, st = this.run.style;
    ctx.strokeStyle = st.failure; ctx.lineWidth = 3;
    ctx.beginPath(); ctx.moveTo(C.x - r, C.y - r); ctx.lineTo(C.x + r, C.y + r);
    ctx.moveTo(C.x - r, C.y + r); ctx.lineTo(C.x + r, C.y - r); ctx.stroke();
    ctx.fillStyle = st.failure; ctx.textAlign = 'center';
    ctx.fillText(this.run.failure_text, C.x, C.y - 2 * r);
  };

  // ---- a plot linked to the animation ---------------------------------------------------
  function Plot(spec, canvas, width, height) {
    this.spec = spec; this.ctx = hidpi(canvas, width, height); this.width = width; this.height = height;
    var lo = Infinity, hi = -Infinity, ylo = Infinity, yhi = -Infinity;
    spec.x.forEach(function (v) { v = num(v); if (isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); } });
    spec.curves.forEach(function (c) {
      c.y.forEach(function (v) { v = num(v); if (isFinite(v)) { ylo = Math.min(ylo, v); yhi = Math.max(yhi, v); } });
    });
    var pad = (yhi - ylo) * 0.05 || 1;
    this.xr = isFinite(lo) ? [lo, hi > lo ? hi : lo + 1] : [0, 1];
    this.yr = isFinite(ylo) ? [ylo - pad, yhi + pad] : [0, 1];
    // A legend gets its own band between the title and the plot, off the curves.
    this.box = { l: 56, r: width - 10, t: spec.curves.length > 1 ? 38 : 22, b: height - 34 };
  }
  Plot.prototype.X = function (v) { return this.box.l + (v - this.xr[0]) / (this.xr[1] - this.xr[0]) * (this.box.r - this.box.l); };
  Plot.prototype.Y = function (v) { return this.box.b - (v - this.yr[0]) / (this.yr[1] - this.yr[0]) * (this.box.b - this.box.t); };
  Plot.prototype.axes = function (ctx) {
    var self = this, b = this.box;
    ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, this.width, this.height);
    ctx.strokeStyle = '#999'; ctx.lineWidth = 1; ctx.strokeRect(b.l, b.t, b.r - b.l, b.b - b.t);
    ctx.fillStyle = '#333'; ctx.font = '11px sans-serif';
    var xt = niceTicks(this.xr[0], this.xr[1], 6), yt = niceTicks(this.yr[0], this.yr[1], 5);
    var dx = Math.max(0, -Math.floor(Math.log10(xt.step))), dy = Math.max(0, -Math.floor(Math.log10(yt.step)));
    ctx.textAlign = 'center';
    xt.ticks.forEach(function (v) { ctx.fillText(v.toFixed(dx), self.X(v), b.b + 14); });
    ctx.textAlign = 'right';
    yt.ticks.forEach(function (v) { ctx.fillText(v.toFixed(dy), b.l - 4, self.Y(v) + 4); });
    ctx.textAlign = 'center'; ctx.fillText(this.spec.xlabel, (b.l + b.r) / 2, this.height - 4);
    ctx.font = 'bold 12px sans-serif'; ctx.fillText(this.spec.title, (b.l + b.r) / 2, 14);
    ctx.save(); ctx.translate(12, (b.t + b.b) / 2); ctx.rotate(-Math.PI / 2);
    ctx.font = '11px sans-serif'; ctx.fillText(this.spec.ylabel, 0, 0); ctx.restore();
  };
  Plot.prototype.draw = function (frame, t) {
    var ctx = this.ctx, self = this, spec = this.spec, b = this.box;
    this.axes(ctx);
    ctx.save(); ctx.beginPath(); ctx.rect(b.l, b.t, b.r - b.l, b.b - b.t); ctx.clip();
    spec.curves.forEach(function (c, k) {
      ctx.strokeStyle = palette[k % palette.length]; ctx.lineWidth = 1.5; ctx.beginPath();
      var pen = false;
      for (var i = 0; i < spec.x.length; i++) {
        var x = num(spec.x[i]), y = num(c.y[i]);
        if (!isFinite(x) || !isFinite(y)) { pen = false; continue; }
        if (pen) ctx.lineTo(self.X(x), self.Y(y)); else ctx.moveTo(self.X(x), self.Y(y));
        pen = true;
      }
      ctx.stroke();
    });
    ctx.strokeStyle = '#000000'; ctx.fillStyle = '#000000'; ctx.lineWidth = 1;
    if (spec.time) {
      ctx.beginPath(); ctx.moveTo(this.X(t), b.t); ctx.lineTo(this.X(t), b.b); ctx.stroke();
    } else {
      var cx = num(spec.cx[frame]), cy = num(spec.cy[frame]);
      if (isFinite(cx) && isFinite(cy)) { ctx.beginPath(); ctx.arc(this.X(cx), this.Y(cy), 4, 0, 2 * Math.PI); ctx.fill(); }
    }
    ctx.restore();
    if (spec.curves.length > 1) {  // above the frame, each name as wide as it is
      ctx.font = '11px sans-serif'; ctx.textAlign = 'left';
      var at = b.l;
      spec.curves.forEach(function (c, k) {
        var w = ctx.measureText(c.name).width;
        if (at + w > b.r) return;  // no room left: the colours say the rest
        ctx.fillStyle = palette[k % palette.length]; ctx.fillText(c.name, at, b.t - 5);
        at += w + 12;
      });
    }
  };

  // ---- the viewer of one run: animation, controls and plots -----------------------------
  function RunView(container, run) {
    var self = this;
    this.run = run; this.frame = 0; this.t = run.t[0]; this.speed = run.speed; this.playing = false;
    this.root = el('div', { 'class': 'hoplab-run' }, container);
    if (run.title) el('h2', { text: run.title }, this.root);
    var bar = el('div', { 'class': 'hoplab-controls' }, this.root);
    this.playButton = el('button', { id: 'play', text: 'play' }, bar);
    var prev = el('button', { id: 'prev-hop', text: '\u25c0 hop' }, bar);
    var next = el('button', { id: 'next-hop', text: 'hop \u25b6' }, bar);
    this.slider = el('input', { id: 'time', type: 'range', min: run.t[0], max: run.t[run.t.length - 1], step: 'any', value: run.t[0] }, bar);
    var speeds = el('select', { id: 'speed' }, bar);
    [0.1, 0.25, 0.5, 1, 2].concat([run.speed]).filter(function (v, k, a) { return a.indexOf(v) === k; })
      .sort(function (a, b) { return a - b; }).forEach(function (v) {
        var o = el('option', { value: v, text: v + '\u00d7' }, speeds); if (v === run.speed) o.selected = true;
      });
    this.readout = el('span', { 'class': 'hoplab-readout' }, bar);
    var canvas = el('canvas', { id: 'scene' }, this.root);
    this.scene = new Scene(run, run.width, run.height);
    this.ctx = hidpi(canvas, run.width, run.height);
    this.canvas = canvas;
    var plotRow = el('div', { 'class': 'hoplab-plots' }, this.root);
    var plotWidth = run.plots.length > 1 ? Math.floor((run.width - 10) / 2) : run.width;
    this.plots = run.plots.map(function (spec, k) {
      return new Plot(spec, el('canvas', { id: 'plot-' + k }, plotRow), plotWidth, 240);
    });
    this.playButton.addEventListener('click', function () { if (self.playing) self.pause(); else self.play(); });
    prev.addEventListener('click', function () { self.prevHop(); });
    next.addEventListener('click', function () { self.nextHop(); });
    this.slider.addEventListener('input', function () { self.pause(); self.seek(parseFloat(self.slider.value)); });
    speeds.addEventListener('change', function () { self.setSpeed(parseFloat(speeds.value)); });
    this.seek(this.t);
  }
  RunView.prototype.seek = function (t) {
    var run = this.run, t0 = run.t[0], t1 = run.t[run.t.length - 1];
    t = Math.min(Math.max(num(t), t0), t1);
    if (!isFinite(t)) t = t0;
    this.t = t; this.frame = floorIndex(run.t, t);
    this.left = this.scene.draw(this.ctx, this.frame);
    var self = this;
    this.plots.forEach(function (p) { p.draw(self.frame, t); });
    this.slider.value = t;
    this.readout.textContent = 't = ' + t.toFixed(3) + ' s   hop ' + run.hop[this.frame] +
      (run.stance[this.frame] ? '   stance' : '   flight');
    return this.state();
  };
  RunView.prototype.play = function () {
    var self = this, run = this.run;
    if (this.playing) return;
    if (this.t >= run.t[run.t.length - 1]) this.seek(run.t[0]);
    this.playing = true; this.playButton.textContent = 'pause';
    var last = null;
    function step(now) {
      if (!self.playing) return;
      if (last !== null) self.seek(self.t + (now - last) / 1000 * self.speed);
      last = now;
      if (self.t >= run.t[run.t.length - 1]) { self.pause(); return; }
      window.requestAnimationFrame(step);
    }
    window.requestAnimationFrame(step);
  };
  RunView.prototype.pause = function () { this.playing = false; this.playButton.textContent = 'play'; };
  RunView.prototype.hopStarts = function () { return this.run.hops.map(function (h) { return h.t; }); };
  RunView.prototype.nextHop = function () {
    var starts = this.hopStarts(), t = this.t;
    var next = starts.find(function (s) { return s > t + 1e-9; });
    this.pause();
    return this.seek(next === undefined ? this.run.t[this.run.t.length - 1] : next);
  };
  RunView.prototype.prevHop = function () {
    var starts = this.hopStarts(), t = this.t, target = this.run.t[0];
    starts.forEach(function (s) { if (s < t - 1e-9) target = s; });
    this.pause();
    return this.seek(target);
  };
  RunView.prototype.setSpeed = function (s) { if (s > 0) this.speed = s; return this.speed; };
  RunView.prototype.state = function () {
    var run = this.run, i = this.frame, self = this, rect = this.canvas.getBoundingClientRect();
    function pixel(name) {
      var p = self.scene.point(name, i);
      if (!p || !isFinite(p.x)) return null;
      return { x: p.x, y: p.y, px: self.scene.px(p.x) - self.left, py: self.scene.py(p.y) };
    }
    return {
      t: this.t, frame: i, frame_t: run.t[i], frames: run.t.length, hop: run.hop[i],
      stance: !!run.stance[i], playing: this.playing, speed: this.speed, body: run.body,
      scale: this.scene.scale, camera_left: this.left,
      canvas: { left: rect.left, top: rect.top, width: rect.width, height: rect.height },
      cog: pixel('cog'), foot: pixel('foot'), hip: pixel('hip'), knee: pixel('knee'), ref: pixel('ref'),
      colors: run.style
    };
  };

  // ---- a map: a grid of cells coloured by a value, each cell may open a run --------------
  function viridis(s) {
    var stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
    s = Math.min(Math.max(s, 0), 1) * (stops.length - 1);
    var k = Math.min(Math.floor(s), stops.length - 2), f = s - k, a = stops[k], b = stops[k + 1];
    return 'rgb(' + [0, 1, 2].map(function (j) { return Math.round(a[j] + f * (b[j] - a[j])); }).join(',') + ')';
  }
  function MapView(container, map, runs) {
    var self = this;
    this.map = map; this.runs = runs; this.view = null;
    this.root = el('div', { 'class': 'hoplab-map' }, container);
    if (map.title) el('h2', { text: map.title }, this.root);
    var wrap = el('div', { 'class': 'hoplab-map-wrap' }, this.root);
    var canvas = el('canvas', { id: 'map' }, wrap);
    this.tip = el('div', { id: 'tooltip', 'class': 'hoplab-tip' }, wrap);
    this.box = { l: 70, t: 20, r: map.width - 90, b: map.height - 50 };
    this.ctx = hidpi(canvas, map.width, map.height);
    this.canvas = canvas;
    this.runBox = el('div', { id: 'cell-run' }, this.root);
    this.draw();
    canvas.addEventListener('mousemove', function (e) {
      var c = self.cellAt(e.offsetX, e.offsetY);
      if (c) { self.hover(c[0], c[1]); self.tip.style.left = (e.offsetX + 14) + 'px'; self.tip.style.top = (e.offsetY + 8) + 'px'; }
      else self.tip.style.display = 'none';
    });
    canvas.addEventListener('mouseleave', function () { self.tip.style.display = 'none'; });
    canvas.addEventListener('click', function (e) { var c = self.cellAt(e.offsetX, e.offsetY); if (c) self.select(c[0], c[1]); });
  }
  // Cell edges halfway between neighbouring grid values, mapped onto [lo, hi] pixels; at(v) maps
  // a value the same way (for the ticks).
  function axis(values, lo, hi) {
    var n = values.length, e;
    if (n === 1) e = [values[0] - 0.5, values[0] + 0.5];
    else {
      e = [values[0] - (values[1] - values[0]) / 2];
      for (var k = 1; k < n; k++) e.push((values[k - 1] + values[k]) / 2);
      e.push(values[n - 1] + (values[n - 1] - values[n - 2]) / 2);
    }
    var a = e[0], z = e[e.length - 1], at = function (v) { return lo + (v - a) / (z - a) * (hi - lo); };
    return { edges: e.map(at), at: at };
  }
  MapView.prototype.draw = function () {
    var m = this.map, ctx = this.ctx, b = this.box, nx = m.x.length;
    var ax = axis(m.x, b.l, b.r), ay = axis(m.y, b.b, b.t);
    this.ex = ax.edges; this.ey = ay.edges;
    ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, m.width, m.height);
    var lo = m.range[0], hi = m.range[1];
    for (var iy = 0; iy < m.y.length; iy++) for (var ix = 0; ix < nx; ix++) {
      var c = iy * nx + ix, v = num(m.value[c]);
      ctx.fillStyle = isFinite(v) ? viridis(hi > lo ? (v - lo) / (hi - lo) : 0.5) : '#d0d0d0';
      ctx.fillRect(this.ex[ix], this.ey[iy + 1], this.ex[ix + 1] - this.ex[ix] + 0.5, this.ey[iy] - this.ey[iy + 1] + 0.5);
      if (m.run_index[c] >= 0) {
        ctx.fillStyle = 'rgba(255,255,255,0.8)';
        ctx.fillRect((this.ex[ix] + this.ex[ix + 1]) / 2 - 1, (this.ey[iy] + this.ey[iy + 1]) / 2 - 1, 2, 2);
      }
    }
    ctx.strokeStyle = '#666'; ctx.strokeRect(b.l, b.t, b.r - b.l, b.b - b.t);
    ctx.fillStyle = '#333'; ctx.font = '11px sans-serif'; ctx.textAlign = 'center';
    var digits = function (step) { return Math.max(0, -Math.floor(Math.log10(step))); };
    var xt = niceTicks(m.x[0], m.x[nx - 1], 6), yt = niceTicks(m.y[0], m.y[m.y.length - 1], 6);
    xt.ticks.forEach(function (v) { ctx.fillText(v.toFixed(digits(xt.step)), ax.at(v), b.b + 14); });
    ctx.textAlign = 'right';
    yt.ticks.forEach(function (v) { ctx.fillText(v.toFixed(digits(yt.step)), b.l - 4, ay.at(v) + 4); });
    ctx.textAlign = 'center'; ctx.fillText(m.xlabel, (b.l + b.r) / 2, m.height - 18);
    ctx.save(); ctx.translate(14, (b.t + b.b) / 2); ctx.rotate(-Math.PI / 2); ctx.fillText(m.ylabel, 0, 0); ctx.restore();
    for (var k = 0; k <= 40; k++) {
      ctx.fillStyle = viridis(k / 40);
      ctx.fillRect(b.r + 20, b.b - (b.b - b.t) * (k + 1) / 41, 14, (b.b - b.t) / 41 + 1);
    }
    ctx.textAlign = 'left'; ctx.fillStyle = '#333';
    ctx.fillText(fmt(hi, 3), b.r + 38, b.t + 8); ctx.fillText(fmt(lo, 3), b.r + 38, b.b);
    ctx.save(); ctx.translate(m.width - 6, (b.t + b.b) / 2); ctx.rotate(-Math.PI / 2); ctx.textAlign = 'center';
    ctx.fillText(m.colorlabel, 0, 0); ctx.restore();
  };
  MapView.prototype.cellAt = function (x, y) {
    var ix = -1, iy = -1;
    for (var k = 0; k + 1 < this.ex.length; k++) if (x >= this.ex[k] && x < this.ex[k + 1]) ix = k;
    for (k = 0; k + 1 < this.ey.length; k++) if (y <= this.ey[k] && y > this.ey[k + 1]) iy = k;
    return ix >= 0 && iy >= 0 ? [ix, iy] : null;
  };
  MapView.prototype.cell = function (ix, iy) {
    var m = this.map, c = iy * m.x.length + ix;
    if (!(ix >= 0 && ix < m.x.length && iy >= 0 && iy < m.y.length)) return null;
    var rect = this.canvas.getBoundingClientRect();
    return {
      ix: ix, iy: iy, x: m.x[ix], y: m.y[iy], value: num(m.value[c]), rows: m.rows[c], has_run: m.run_index[c] >= 0,
      center: { x: rect.left + (this.ex[ix] + this.ex[ix + 1]) / 2, y: rect.top + (this.ey[iy] + this.ey[iy + 1]) / 2 }
    };
  };
  MapView.prototype.hover = function (ix, iy) {
    var c = this.cell(ix, iy), m = this.map;
    if (!c) return '';
    var lines = c.rows.length ? c.rows.map(function (r) {
      return m.columns.map(function (name, k) {
        var v = r[k] === null ? NaN : r[k], u = m.units[k];
        return name + ' = ' + (isFinite(v) ? v : 'nan') + (u ? ' ' + u : '') +
          (u === 'rad' && isFinite(v) ? ' (' + (v * 180 / Math.PI).toFixed(3) + ' deg)' : '');
      }).join('\n');
    }) : ['(no rows)'];
    var text = lines.join('\n\n') + (c.has_run ? '\n\nclick to animate this cell\'s run' : '');
    var rect = this.canvas.getBoundingClientRect();
    this.tip.textContent = text; this.tip.style.display = 'block';
    this.tip.style.left = (c.center.x - rect.left + 14) + 'px'; this.tip.style.top = (c.center.y - rect.top + 8) + 'px';
    return text;
  };
  MapView.prototype.select = function (ix, iy) {
    var c = this.cell(ix, iy);
    if (!c || !c.has_run) return false;
    this.runBox.textContent = '';
    el('p', { text: 'cell ' + this.map.xname + ' = ' + c.x + ', ' + this.map.yname + ' = ' + c.y }, this.runBox);
    this.view = new RunView(this.runBox, this.runs[this.map.run_index[iy * this.map.x.length + ix]]);
    this.view.play();
    return true;
  };

  // ---- the page ----------------------------------------------------------------------------
  var page = JSON.parse(document.getElementById('hoplab-data').textContent);
  var root = document.getElementById('hoplab');
  var run = null, map = null;
  if (page.kind === 'map') map = new MapView(root, page.map, page.runs);
  else run = new RunView(root, page.run);
  function current() { return map ? map.view : run; }
  function call(name) {
    return function (v) { var view = current(); return view ? view[name](v) : null; };
  }
  window.hoplab = {
    ready: true, errors: errors, kind: page.kind,
    seek: call('seek'), play: call('play'), pause: call('pause'), state: call('state'),
    nextHop: call('nextHop'), prevHop: call('prevHop'), setSpeed: call('setSpeed'),
    grid: function () { return map ? { nx: map.map.x.length, ny: map.map.y.length, x: map.map.x, y: map.map.y } : null; },
    cell: function (ix, iy) { return map ? map.cell(ix, iy) : null; },
    hover: function (ix, iy) { return map ? map.hover(ix, iy) : ''; },
    select: function (ix, iy) { return map ? map.select(ix, iy) : false; }
  };
  document.addEventListener('keydown', function (e) {
    var view = current();
    if (!view || e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { e.preventDefault(); if (view.playing) view.pause(); else view.play(); }
    if (e.key === 'ArrowRight') view.nextHop();
    if (e.key === 'ArrowLeft') view.prevHop();
  });
})();
