// The report's player: a run's recording drawn on a canvas, seen from above
// the table plane as the video's `table` camera sees it (docs/rendering.md):
// x right, y up the table, the same scale both ways. Colours and shapes are
// the video's: red puck with a yellow spin mark, translucent blue ghost, green
// right arm, purple left arm, an arm fading from white for 0.25 s after an
// impact on it, pivots and motors at the Wiper's pivots.
//
// Time runs over the recording's frames, shown as recorded (the frame at or
// before the time, never interpolated). Stopped at an impact ("next /
// previous impact"), the player shows that impact's own state from
// impacts.csv: the puck at the impact's x_m, y_m and the hit arm at its
// arm_position, so that impact k can be looked at where it happened.
//
// Data: the page's <script id="recording-data"> (src/html_report/recording_data.h).
// Plain JavaScript, no library: the page must work from file:// offline.
(function () {
  'use strict';

  var data = JSON.parse(document.getElementById('recording-data').textContent);
  var canvas = document.getElementById('player-canvas');
  var status = document.getElementById('player-status');
  var playButton = document.getElementById('player-play');
  var timeline = document.getElementById('player-timeline');
  var speedSelect = document.getElementById('player-speed');
  var context = canvas.getContext('2d');
  var geometry = data.geometry, frames = data.frames, impacts = data.impacts;

  var FLASH_S = 0.25;    // render/scene_builder.h: kFlashDuration_s
  var FLASH_MIX = 0.85;  // how white a just-hit arm turns
  var HOLE_PITCH_M = 0.025, HOLE_RADIUS_M = 0.0025;
  var COLOUR = {
    background: [28, 31, 36], table: [204, 204, 204], hole: [84, 84, 84],
    puck: [219, 33, 26], mark: [250, 214, 26], ghost: 'rgba(26, 115, 255, 0.5)',
    rightArm: [33, 148, 61], leftArm: [148, 51, 189], flash: [255, 255, 255],
    pivot: [20, 20, 20], motor: [66, 69, 77]
  };
  var ARM_NAMES = ['right', 'left'];

  var isBall = data.plant === 'ball', isWiper = data.plant === 'wiper';
  var armCount = isBall ? 1 : 2;
  var puckRadius = geometry.puck_radius_m > 0 ? geometry.puck_radius_m : 0.02 * geometry.table_length_m;
  var frameCount = frames.t.length;
  var t0 = frames.t[0], tEnd = frames.t[frameCount - 1];

  function finite(v) { return typeof v === 'number' && isFinite(v); }
  function rgb(c) { return 'rgb(' + c[0] + ',' + c[1] + ',' + c[2] + ')'; }
  function mix(a, b, f) {
    return [0, 1, 2].map(function (i) { return Math.round(a[i] + (b[i] - a[i]) * f); });
  }

  // Where an arm's inner face lies (render/scene_builder.cc, arm_placement):
  // from `base` along `direction` for the arm's length, `normal` into the
  // workspace, the arm's width behind the face.
  function armPlacement(arm, position) {
    var side = arm === 0 ? 1 : -1;
    if (isBall) return {base: [-geometry.arm_length_m / 2, position], direction: [1, 0], normal: [0, 1]};
    if (data.plant === 'square-wedge') {
      var th = geometry.theta_rad;
      var n = [-side * Math.cos(th), Math.sin(th)];
      return {base: [position * n[0], position * n[1]], direction: [side * Math.sin(th), Math.cos(th)], normal: n};
    }
    // The Wiper's arm makes theta - mu with the vertical (analytic/planar_model.h).
    var a = geometry.theta_rad - position;
    return {base: [side * geometry.pivot_separation_m / 2, 0], direction: [side * Math.sin(a), Math.cos(a)],
            normal: [-side * Math.cos(a), Math.sin(a)]};
  }

  function puckCentre(x, y) { return isBall ? [0, y + puckRadius] : [x, y]; }

  // The view: the table, every arm's reach and every recorded position of
  // the puck and the ghost, with a margin, so nothing leaves the picture.
  var view = (function () {
    var box = {x0: -geometry.table_width_m / 2, x1: geometry.table_width_m / 2,
               y0: geometry.table_origin_y_m, y1: geometry.table_origin_y_m + geometry.table_length_m};
    function include(x, y, r) {
      if (!finite(x) || !finite(y)) return;
      box.x0 = Math.min(box.x0, x - r); box.x1 = Math.max(box.x1, x + r);
      box.y0 = Math.min(box.y0, y - r); box.y1 = Math.max(box.y1, y + r);
    }
    for (var i = 0; i < frameCount; ++i) {
      var c = puckCentre(frames.x[i], frames.y[i]);
      include(c[0], c[1], puckRadius);
      var gc = puckCentre(frames.gx[i], frames.gy[i]);
      include(gc[0], gc[1], puckRadius);
      for (var arm = 0; arm < armCount; ++arm) {
        var position = arm === 0 ? frames.arm0[i] : frames.arm1[i];
        if (!finite(position)) continue;
        var p = armPlacement(arm, position);
        include(p.base[0] + geometry.arm_length_m * p.direction[0], p.base[1] + geometry.arm_length_m * p.direction[1],
                geometry.arm_width_m);
        include(p.base[0], p.base[1], 1.25 * geometry.arm_width_m);
      }
    }
    var margin = 0.04 * Math.max(box.x1 - box.x0, box.y1 - box.y0);
    box.x0 -= margin; box.x1 += margin; box.y0 -= margin; box.y1 += margin;
    // At most 960 x 760 CSS pixels, the box's shape (a tall view, the ball's
    // flights, gets a narrower canvas).
    var aspect = (box.y1 - box.y0) / (box.x1 - box.x0);
    var width = Math.round(Math.max(320, Math.min(canvas.width, 760 / aspect)));
    var height = Math.round(Math.min(760, Math.max(240, width * aspect)));
    var scale = Math.min(width / (box.x1 - box.x0), height / (box.y1 - box.y0));
    return {width: width, height: height, scale: scale,
            originX: width / 2 - scale * (box.x0 + box.x1) / 2, originY: height / 2 + scale * (box.y0 + box.y1) / 2};
  })();

  // The canvas's pixels per CSS pixel follow the screen's, so lines are sharp;
  // every drawing coordinate below is in CSS pixels.
  var pixelRatio = window.devicePixelRatio || 1;
  canvas.width = Math.round(view.width * pixelRatio);
  canvas.height = Math.round(view.height * pixelRatio);
  canvas.style.width = view.width + 'px';
  canvas.style.aspectRatio = view.width + ' / ' + view.height;
  // The mapping from the table plane to the canvas, for anyone measuring the
  // picture: CSS pixel = origin + scale * (x, -y).
  canvas.dataset.width = String(view.width);
  canvas.dataset.scalePxPerM = String(view.scale);
  canvas.dataset.originX = String(view.originX);
  canvas.dataset.originY = String(view.originY);

  function toCanvas(x, y) { return [view.originX + view.scale * x, view.originY - view.scale * y]; }

  // The table and its air holes do not move: drawn once.
  var tableImage = (function () {
    var image = document.createElement('canvas');
    image.width = canvas.width; image.height = canvas.height;
    var c = image.getContext('2d');
    c.setTransform(pixelRatio, 0, 0, pixelRatio, 0, 0);
    c.fillStyle = rgb(COLOUR.background);
    c.fillRect(0, 0, view.width, view.height);
    var corner = toCanvas(-geometry.table_width_m / 2, geometry.table_origin_y_m + geometry.table_length_m);
    c.fillStyle = rgb(COLOUR.table);
    c.fillRect(corner[0], corner[1], geometry.table_width_m * view.scale, geometry.table_length_m * view.scale);
    var pitch = HOLE_PITCH_M;
    while (Math.floor(geometry.table_width_m / pitch) * Math.floor(geometry.table_length_m / pitch) > 20000) pitch *= 2;
    var nx = Math.floor(geometry.table_width_m / pitch), ny = Math.floor(geometry.table_length_m / pitch);
    var radius = Math.max(0.6, Math.min(HOLE_RADIUS_M, 0.2 * pitch) * pitch / HOLE_PITCH_M * view.scale);
    c.fillStyle = rgb(COLOUR.hole);
    for (var j = 0; j < ny; ++j) {
      for (var i = 0; i < nx; ++i) {
        var p = toCanvas((i - (nx - 1) / 2) * pitch,
                         geometry.table_origin_y_m + geometry.table_length_m / 2 + (j - (ny - 1) / 2) * pitch);
        c.beginPath(); c.arc(p[0], p[1], radius, 0, 2 * Math.PI); c.fill();
      }
    }
    return image;
  })();

  // The last frame at or before time t.
  function frameAt(t) {
    var lo = 0, hi = frameCount - 1;
    if (t <= frames.t[0]) return 0;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (frames.t[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  // The index of the last true impact at or before t (-1: none yet).
  function impactAt(t) {
    var found = -1;
    for (var i = 0; i < impacts.t.length && impacts.t[i] <= t; ++i) found = i;
    return found;
  }

  // render/scene_builder.cc, flash_intensity: 1 at an impact on the arm,
  // fading to 0 over FLASH_S; a later impact on the other arm ends it.
  function flash(arm, t) {
    for (var i = impactAt(t); i >= 0; --i) {
      var age = t - impacts.t[i];
      if (age > FLASH_S) return 0;
      if (impacts.arm[i] === arm) return 1 - age / FLASH_S;
    }
    return 0;
  }

  function drawDisc(x, y, fill) {
    var p = toCanvas(x, y);
    context.beginPath();
    context.arc(p[0], p[1], puckRadius * view.scale, 0, 2 * Math.PI);
    context.fillStyle = fill;
    context.fill();
  }

  function drawArm(arm, position, t) {
    var p = armPlacement(arm, position), L = geometry.arm_length_m, w = geometry.arm_width_m;
    var corners = [[0, 0], [L, 0], [L, -w], [0, -w]].map(function (c) {
      return toCanvas(p.base[0] + c[0] * p.direction[0] + c[1] * p.normal[0],
                      p.base[1] + c[0] * p.direction[1] + c[1] * p.normal[1]);
    });
    context.beginPath();
    context.moveTo(corners[0][0], corners[0][1]);
    for (var i = 1; i < 4; ++i) context.lineTo(corners[i][0], corners[i][1]);
    context.closePath();
    context.fillStyle = rgb(mix(arm === 0 ? COLOUR.rightArm : COLOUR.leftArm, COLOUR.flash, FLASH_MIX * flash(arm, t)));
    context.fill();
    if (isWiper) {
      // Seen from above, the motor can stands on the pivot's shaft.
      var b = toCanvas(p.base[0], p.base[1]);
      context.beginPath(); context.arc(b[0], b[1], 1.25 * w * view.scale, 0, 2 * Math.PI);
      context.fillStyle = rgb(COLOUR.motor); context.fill();
      context.beginPath(); context.arc(b[0], b[1], 0.35 * 1.25 * w * view.scale, 0, 2 * Math.PI);
      context.fillStyle = rgb(COLOUR.pivot); context.fill();
    }
  }

  var state = {t: t0, impact: -1, playing: false, speed: 1, lastTick: 0};

  // What is drawn at the player's time: the frame, or, stopped at an impact,
  // the impact's own state where impacts.csv has it.
  function pose() {
    var f = frameAt(state.t);
    var p = {x: frames.x[f], y: frames.y[f], spin: frames.spin[f], arms: [frames.arm0[f], frames.arm1[f]],
             gx: frames.gx[f], gy: frames.gy[f]};
    if (state.impact >= 0) {
      var i = state.impact;
      if (finite(impacts.x[i]) && finite(impacts.y[i])) { p.x = impacts.x[i]; p.y = impacts.y[i]; }
      if (finite(impacts.arm_position[i])) p.arms[impacts.arm[i]] = impacts.arm_position[i];
    }
    return p;
  }

  function draw() {
    var p = pose();
    context.setTransform(pixelRatio, 0, 0, pixelRatio, 0, 0);
    context.drawImage(tableImage, 0, 0, view.width, view.height);
    for (var arm = 0; arm < armCount; ++arm) if (finite(p.arms[arm])) drawArm(arm, p.arms[arm], state.t);
    if (finite(p.gx) && finite(p.gy)) {
      var g = puckCentre(p.gx, p.gy);
      drawDisc(g[0], g[1], COLOUR.ghost);
    }
    if (finite(p.x) && finite(p.y)) {
      var c = puckCentre(p.x, p.y);
      drawDisc(c[0], c[1], rgb(COLOUR.puck));
      // The spin mark: a bar from the centre along the spin angle (models/puck_mark.obj).
      var spin = finite(p.spin) ? p.spin : 0, r = puckRadius;
      var along = [Math.cos(spin), Math.sin(spin)], across = [-Math.sin(spin), Math.cos(spin)];
      var bar = [[0, -0.14], [0.9, -0.14], [0.9, 0.14], [0, 0.14]].map(function (q) {
        return toCanvas(c[0] + r * (q[0] * along[0] + q[1] * across[0]), c[1] + r * (q[0] * along[1] + q[1] * across[1]));
      });
      context.beginPath();
      context.moveTo(bar[0][0], bar[0][1]);
      for (var i = 1; i < 4; ++i) context.lineTo(bar[i][0], bar[i][1]);
      context.closePath();
      context.fillStyle = rgb(COLOUR.mark);
      context.fill();
    }
    showStatus();
  }

  function referenceFlight(k) {
    for (var i = 0; i < data.reference.k.length; ++i) if (data.reference.k[i] === k) return data.reference.flight[i];
    return null;
  }

  // The video's overlay line, in lower case: t = 30.720 s   impact 10 (right)   last flight ...
  function showStatus() {
    var text = 't = ' + state.t.toFixed(3) + ' s';
    var i = state.impact >= 0 ? state.impact : impactAt(state.t);
    if (i >= 0) {
      text += '   impact ' + impacts.k[i] + ' (' + ARM_NAMES[impacts.arm[i]] + ')';
      if (i > 0) {
        text += '   last flight ' + (impacts.t[i] - impacts.t[i - 1]).toFixed(4) + ' s';
        var reference = referenceFlight(impacts.k[i]);
        if (finite(reference)) text += ' (reference ' + reference.toFixed(4) + ' s)';
      }
    }
    if (state.impact >= 0) text += '   [stopped at the impact: its own state from impacts.csv]';
    status.textContent = text;
    status.dataset.t = String(state.t);
    status.dataset.impactK = state.impact >= 0 ? String(impacts.k[state.impact]) : '';
    timeline.value = String(Math.round(1000 * (tEnd > t0 ? (state.t - t0) / (tEnd - t0) : 0)));
    playButton.textContent = state.playing ? 'pause' : 'play';
  }

  function tick(now) {
    if (!state.playing) return;
    state.t = Math.min(tEnd, state.t + (now - state.lastTick) / 1000 * state.speed);
    state.lastTick = now;
    if (state.t >= tEnd) state.playing = false;
    draw();
    if (state.playing) window.requestAnimationFrame(tick);
  }

  function play() {
    if (state.t >= tEnd) state.t = t0;
    state.impact = -1;
    state.playing = true;
    state.lastTick = performance.now();
    window.requestAnimationFrame(tick);
    draw();
  }

  function pause() { state.playing = false; draw(); }

  function seekTime(t) {
    state.t = Math.max(t0, Math.min(tEnd, t));
    state.impact = -1;
    draw();
  }

  // Stops at the impact of index i (0-based in impacts.csv's true rows).
  function stopAtImpact(i) {
    if (i < 0 || i >= impacts.t.length) return;
    state.playing = false;
    state.impact = i;
    state.t = impacts.t[i];
    draw();
  }

  function nextImpact() {
    var from = state.impact >= 0 ? state.impact : impactAt(state.t);
    // Between impacts, the next one is the first after the time.
    stopAtImpact(from + 1);
  }

  function previousImpact() {
    if (state.impact >= 0) { stopAtImpact(state.impact - 1); return; }
    var i = impactAt(state.t);
    if (i >= 0 && impacts.t[i] === state.t) i -= 1;
    stopAtImpact(i);
  }

  function seekImpactK(k) {
    for (var i = 0; i < impacts.k.length; ++i) if (impacts.k[i] === k) { stopAtImpact(i); return; }
  }

  playButton.addEventListener('click', function () { if (state.playing) pause(); else play(); });
  document.getElementById('player-next').addEventListener('click', nextImpact);
  document.getElementById('player-previous').addEventListener('click', previousImpact);
  timeline.addEventListener('input', function () { seekTime(t0 + Number(timeline.value) / 1000 * (tEnd - t0)); });
  speedSelect.addEventListener('change', function () { state.speed = Number(speedSelect.value); });
  document.addEventListener('keydown', function (event) {
    var tag = event.target && event.target.tagName;
    if (tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA') return;
    if (tag === 'BUTTON' && event.key === ' ') return;  // the button's own click
    if (event.key === ' ') { event.preventDefault(); if (state.playing) pause(); else play(); }
    else if (event.key === 'ArrowRight') { event.preventDefault(); nextImpact(); }
    else if (event.key === 'ArrowLeft') { event.preventDefault(); previousImpact(); }
  });

  // report.html#impact=10 opens the page stopped at impact 10.
  var match = /impact=(\d+)/.exec(window.location.hash);
  draw();
  if (match) seekImpactK(Number(match[1]));

  window.wiperPlayer = {toCanvas: toCanvas, seekImpact: seekImpactK, state: state};
})();
