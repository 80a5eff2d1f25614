/* The OmniWheels animation player (harness/outputs/animate.py embeds it in every page).
 *
 * It reads the scene (the JSON in <script id="scene">: frame times, series as base64 Float32, the
 * roller in contact per frame as base64 Int8, the geometry) and draws one frame at a time: a platform
 * seen from above, or a wheel of a rig from the side and from above (after the paper's Figure 8a).
 * What it drew last is kept in window.omniAnimation (pixels of the canvas, y down) for the tests.
 */
(function () {
  "use strict";

  var scene = JSON.parse(document.getElementById("scene").textContent);
  var G = scene.geometry;
  var N = scene.frames;
  var T0 = scene.t0;
  var DT = scene.dt;

  function bytes(text) {
    var raw = atob(text);
    var out = new Uint8Array(raw.length);
    for (var i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
    return out;
  }
  var S = {};
  Object.keys(scene.series).forEach(function (key) { S[key] = new Float32Array(bytes(scene.series[key]).buffer); });
  var CONTACT = scene.contact.map(function (text) { return new Int8Array(bytes(text).buffer); });

  var api = {
    kind: scene.kind, frames: N, t0: T0, dt: DT, frame: 0, t: T0, playing: false, speed: 1, draws: 0,
    scale: null, origin: null, chassis: null, contacts: [], wheel: null, follow: false
  };
  window.omniAnimation = api;

  // --- drawing helpers ---------------------------------------------------------------------------------

  var INK = "#222", PATH = "#1f5fbf", REF = "#888", VEL = "#1a9a3a", HOT = "rgb(220,0,0)", FORCE = "#c05000";

  function niceStep(span, target) {
    var raw = span / target, p = Math.pow(10, Math.floor(Math.log10(raw))), m = raw / p;
    return p * (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10);
  }
  function niceCeil(value) {
    var step = niceStep(value, 4);
    return Math.ceil(value / step) * step;
  }
  function canvas(parent, id, width, height, caption) {
    var fig = document.createElement("figure");
    fig.style.width = width + "px";
    var c = document.createElement("canvas");
    c.id = id; c.width = width; c.height = height;
    fig.appendChild(c);
    if (caption) {
      var cap = document.createElement("figcaption");
      cap.textContent = caption;
      fig.appendChild(cap);
    }
    parent.appendChild(fig);
    return c;
  }
  function arrow(ctx, x0, y0, x1, y1, colour, width) {
    var dx = x1 - x0, dy = y1 - y0, len = Math.hypot(dx, dy);
    ctx.strokeStyle = colour; ctx.fillStyle = colour; ctx.lineWidth = width || 2;
    ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1, y1); ctx.stroke();
    if (len < 1) return;
    var head = Math.min(10, 0.4 * len), ux = dx / len, uy = dy / len;
    ctx.beginPath();
    ctx.moveTo(x1, y1);
    ctx.lineTo(x1 - head * ux - 0.5 * head * uy, y1 - head * uy + 0.5 * head * ux);
    ctx.lineTo(x1 - head * ux + 0.5 * head * uy, y1 - head * uy - 0.5 * head * ux);
    ctx.closePath(); ctx.fill();
  }
  // A perceptual blue-green-yellow scale (viridis stops) for the wheel loads.
  var STOPS = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  function colourOf(f) {
    f = Math.max(0, Math.min(1, f)) * (STOPS.length - 1);
    var i = Math.min(STOPS.length - 2, Math.floor(f)), r = f - i, a = STOPS[i], b = STOPS[i + 1];
    return "rgb(" + [0, 1, 2].map(function (k) { return Math.round(a[k] + r * (b[k] - a[k])); }).join(",") + ")";
  }
  function label(ctx, text, x, y, align, colour) {
    ctx.fillStyle = colour || INK; ctx.textAlign = align || "left"; ctx.fillText(text, x, y);
  }

  // --- a platform from above ---------------------------------------------------------------------------

  function convexHull(points) {
    var p = points.slice().sort(function (a, b) { return a[0] - b[0] || a[1] - b[1]; });
    function cross(o, a, b) { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); }
    var lower = [], upper = [];
    p.forEach(function (q) {
      while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop();
      lower.push(q);
    });
    p.slice().reverse().forEach(function (q) {
      while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop();
      upper.push(q);
    });
    return lower.slice(0, -1).concat(upper.slice(0, -1));
  }

  function platformView(root) {
    var W = 760, H = 540, ML = 58, MR = 14, MT = 14, MB = 42;
    var top = canvas(root, "top", W, H, "Top view, world axes in m: simulated path (blue), kinematic reference " +
      "(dashed grey, its pose as a dashed outline), velocity (green arrow: 1 s of travel), roller axes at the contact" +
      (G.nRollers ? "; rollers (lower half dark, the one in contact red)" : "") + ". Red dot: platform centre.");
    var loads = canvas(root, "loads", 250, H, "Wheel loads Fz in N (bar and colour scale).");
    var ctx = top.getContext("2d"), lctx = loads.getContext("2d");
    var v = G.view, n = G.positions.length, R = G.R, width = 0.6 * R;
    // The whole run fits the canvas; "follow" centres the platform, zoomed to a few platform sizes.
    var fitScale = Math.min((W - ML - MR) / (v[1] - v[0]), (H - MT - MB) / (v[3] - v[2]));
    var fitX = ML + (W - ML - MR) / 2 - fitScale * (v[0] + v[1]) / 2;
    var fitY = MT + (H - MT - MB) / 2 + fitScale * (v[2] + v[3]) / 2;
    var reach = Math.max.apply(null, G.positions.map(function (p) { return Math.hypot(p[0], p[1]); })) + R;
    var followScale = Math.max(fitScale, Math.min(W - ML - MR, H - MT - MB) / (2.5 * reach));
    var scale = fitScale, ox = fitX, oy = fitY;
    function X(x) { return ox + scale * x; }
    function Y(y) { return oy - scale * y; }
    function setView(f) {
      if (api.follow) {
        scale = followScale;
        ox = ML + (W - ML - MR) / 2 - scale * S.x[f];
        oy = MT + (H - MT - MB) / 2 + scale * S.y[f];
      } else {
        scale = fitScale; ox = fitX; oy = fitY;
      }
      api.scale = scale; api.origin = { x: ox, y: oy };
    }
    var loadTop = niceCeil(G.loadMax);
    var corners = [];
    G.positions.forEach(function (p, i) {
      var c = Math.cos(G.yaws[i]), s = Math.sin(G.yaws[i]);
      [[-R, -width / 2], [R, -width / 2], [R, width / 2], [-R, width / 2]].forEach(function (q) {
        corners.push([p[0] + c * q[0] - s * q[1], p[1] + s * q[0] + c * q[1]]);
      });
    });
    var outline = convexHull(corners);
    var nose = Math.max.apply(null, outline.map(function (q) { return q[0]; }));

    function polyline(c, xs, ys, last) {
      c.beginPath();
      for (var k = 0; k <= last; k++) { if (k) c.lineTo(X(xs[k]), Y(ys[k])); else c.moveTo(X(xs[k]), Y(ys[k])); }
      c.stroke();
    }
    // What does not move in the current view: grid, axes, the whole reference and the whole simulated path.
    function background(c) {
      c.font = "12px system-ui, sans-serif";
      var xmin = (ML - ox) / scale, xmax = (W - MR - ox) / scale, ymin = (oy - (H - MB)) / scale, ymax = (oy - MT) / scale;
      var step = niceStep(Math.max(xmax - xmin, ymax - ymin), 8);
      c.strokeStyle = "#eee"; c.lineWidth = 1;
      for (var gx = Math.ceil(xmin / step) * step; gx <= xmax; gx += step) {
        c.beginPath(); c.moveTo(X(gx), MT); c.lineTo(X(gx), H - MB); c.stroke();
        label(c, +gx.toFixed(6) + "", X(gx), H - MB + 15, "center");
      }
      for (var gy = Math.ceil(ymin / step) * step; gy <= ymax; gy += step) {
        c.beginPath(); c.moveTo(ML, Y(gy)); c.lineTo(W - MR, Y(gy)); c.stroke();
        label(c, +gy.toFixed(6) + "", ML - 5, Y(gy) + 4, "right");
      }
      c.strokeStyle = "#999"; c.strokeRect(ML, MT, W - ML - MR, H - MT - MB);
      label(c, "x [m]", (ML + W - MR) / 2, H - 8, "center");
      c.save(); c.translate(14, (MT + H - MB) / 2); c.rotate(-Math.PI / 2);
      label(c, "y [m]", 0, 0, "center"); c.restore();
      c.save(); c.beginPath(); c.rect(ML, MT, W - ML - MR, H - MT - MB); c.clip();
      c.setLineDash([6, 4]); c.strokeStyle = REF; c.lineWidth = 1.5;
      polyline(c, S.refx, S.refy, N - 1);
      c.setLineDash([]); c.strokeStyle = "rgba(31,95,191,0.25)"; c.lineWidth = 1.5;
      polyline(c, S.x, S.y, N - 1);
      c.restore();
    }
    var still = document.createElement("canvas");
    still.width = W; still.height = H;
    background(still.getContext("2d"));

    function body(c, x, y, psi) { // platform axes in metres on the canvas
      c.translate(X(x), Y(y)); c.rotate(-psi); c.scale(scale, -scale);
    }
    function outlinePath(c) {
      c.beginPath();
      outline.forEach(function (q, k) { if (k) c.lineTo(q[0], q[1]); else c.moveTo(q[0], q[1]); });
      c.closePath();
    }
    function wheel(c, i, f) {
      var p = G.positions[i], delta = G.rollerAngles[i], lw = 1 / scale;
      c.save();
      c.translate(p[0], p[1]); c.rotate(G.yaws[i]);
      c.fillStyle = colourOf(S["Fz" + (i + 1)][f] / loadTop);
      c.fillRect(-R, -width / 2, 2 * R, width);
      c.strokeStyle = INK; c.lineWidth = lw; c.strokeRect(-R, -width / 2, 2 * R, width);
      c.beginPath(); c.rect(-R, -width / 2, 2 * R, width); c.clip();
      var cd = Math.cos(delta), sd = Math.sin(delta);
      if (!G.nRollers) {
        c.strokeStyle = "#fff"; c.lineWidth = 2 * lw;
        [-0.6, 0, 0.6].forEach(function (s) {
          c.beginPath(); c.moveTo(s * R - cd * R, -sd * R); c.lineTo(s * R + cd * R, sd * R); c.stroke();
        });
      } else {
        var nr = G.nRollers, hl = R * Math.sin(Math.PI / nr) / Math.max(cd, 0.3), phi = S["phi" + (i + 1)][f];
        var inContact = CONTACT[i][f];
        for (var pass = 0; pass < 2; pass++) {
          for (var j = 1; j <= nr; j++) {
            var a = phi + 2 * Math.PI * j / nr, lower = Math.cos(a) < 0;
            if (lower !== (pass === 1)) continue;
            var cx = G.R0[i] * Math.sin(a), ax = -cd * Math.cos(a) * hl, ay = sd * hl;
            c.strokeStyle = j === inContact ? HOT : lower ? "#fff" : "rgba(255,255,255,0.35)";
            c.lineWidth = (j === inContact ? 4 : 2.5) * lw;
            c.beginPath(); c.moveTo(cx - ax, -ay); c.lineTo(cx + ax, ay); c.stroke();
          }
        }
      }
      c.restore();
    }

    function draw(f) {
      var x = S.x[f], y = S.y[f], psi = S.psi[f];
      ctx.clearRect(0, 0, W, H);
      setView(f);
      if (api.follow) background(ctx); else ctx.drawImage(still, 0, 0);
      ctx.save();
      ctx.beginPath(); ctx.rect(ML, MT, W - ML - MR, H - MT - MB); ctx.clip();
      ctx.strokeStyle = PATH; ctx.lineWidth = 2;
      polyline(ctx, S.x, S.y, f);
      // the reference pose
      ctx.save(); body(ctx, S.refx[f], S.refy[f], S.refpsi[f]);
      ctx.setLineDash([6 / scale, 4 / scale]); ctx.strokeStyle = REF; ctx.lineWidth = 1.5 / scale;
      outlinePath(ctx); ctx.stroke(); ctx.restore();
      // the platform
      ctx.save(); body(ctx, x, y, psi);
      ctx.fillStyle = "rgba(200,200,210,0.55)"; ctx.strokeStyle = INK; ctx.lineWidth = 1.5 / scale;
      outlinePath(ctx); ctx.fill(); ctx.stroke();
      for (var i = 0; i < n; i++) wheel(ctx, i, f);
      ctx.restore();
      var hx = X(x) + scale * nose * Math.cos(psi), hy = Y(y) - scale * nose * Math.sin(psi);
      arrow(ctx, X(x), Y(y), hx, hy, INK, 1.5);
      var vwx = Math.cos(psi) * S.vx[f] - Math.sin(psi) * S.vy[f], vwy = Math.sin(psi) * S.vx[f] + Math.cos(psi) * S.vy[f];
      arrow(ctx, X(x), Y(y), X(x + vwx), Y(y + vwy), VEL, 2.5);
      ctx.fillStyle = HOT; ctx.beginPath(); ctx.arc(X(x), Y(y), 3.5, 0, 2 * Math.PI); ctx.fill();
      ctx.restore();
      ctx.font = "13px system-ui, sans-serif";
      label(ctx, "t = " + (T0 + f * DT).toFixed(2) + " s    |v| = " + Math.hypot(S.vx[f], S.vy[f]).toFixed(3) +
        " m/s    \u03a9 = " + S.Omega[f].toFixed(3) + " rad/s", ML + 8, MT + 18);
      api.chassis = { cx: X(x), cy: Y(y), heading: Math.atan2(hy - Y(y), hx - X(x)) };
      api.contacts = CONTACT.map(function (c) { return c[f]; });
      drawLoads(f);
    }

    function drawLoads(f) {
      var LW = loads.width, LH = loads.height, bl = 56, bb = H - MB, bt = MT + 30, bw = (LW - bl - 84) / n;
      lctx.clearRect(0, 0, LW, LH);
      lctx.font = "12px system-ui, sans-serif";
      label(lctx, "wheel load Fz [N]", bl, MT + 12);
      var tick = niceStep(loadTop, 5);
      lctx.strokeStyle = "#eee"; lctx.lineWidth = 1;
      for (var q = 0; q <= loadTop + 1e-9; q += tick) {
        var yq = bb - (bb - bt) * q / loadTop;
        lctx.beginPath(); lctx.moveTo(bl, yq); lctx.lineTo(bl + n * bw, yq); lctx.stroke();
        label(lctx, +q.toFixed(3) + "", bl - 5, yq + 4, "right");
      }
      for (var i = 0; i < n; i++) {
        var fz = S["Fz" + (i + 1)][f], h = (bb - bt) * Math.max(0, fz) / loadTop;
        lctx.fillStyle = colourOf(fz / loadTop);
        lctx.fillRect(bl + i * bw + 4, bb - h, bw - 8, h);
        label(lctx, String(i + 1), bl + (i + 0.5) * bw, bb + 15, "center");
        label(lctx, fz.toFixed(0), bl + (i + 0.5) * bw, bb - h - 4, "center");
      }
      label(lctx, "wheel", bl + n * bw / 2, bb + 30, "center");
      var gx = LW - 64, grad = lctx.createLinearGradient(0, bb, 0, bt);
      STOPS.forEach(function (s, k) { grad.addColorStop(k / (STOPS.length - 1), "rgb(" + s.join(",") + ")"); });
      lctx.fillStyle = grad; lctx.fillRect(gx, bt, 14, bb - bt);
      lctx.strokeStyle = "#999"; lctx.strokeRect(gx, bt, 14, bb - bt);
      label(lctx, "0 N", gx + 18, bb + 4);
      label(lctx, loadTop + " N", gx + 18, bt + 4);
    }
    return draw;
  }

  // --- one wheel of a rig, from the side and from above (Figure 8a) -------------------------------------

  function rigView(root) {
    var SZ = 430, R = G.R, nr = G.nRollers, sc = SZ / (3.6 * R);
    var side = canvas(root, "side", SZ, SZ, "Side view (wheel plane, forward to the right): rollers on their spokes, " +
      "the one in contact red, the contact point and the ground force (arrow).");
    var topw = canvas(root, "topw", SZ, SZ, "Top view (forward to the right, the wheel axis up): rollers " +
      "(lower half dark), the contact point, the friction force (arrow) and the carrier velocity (green: 0.1 s).");
    var sctx = side.getContext("2d"), tctx = topw.getContext("2d");
    var cx = SZ / 2, cy = SZ / 2 - 0.2 * R * sc;
    var forceTop = niceCeil(G.forceMax), fs = 1.3 * R * sc / forceTop;   // pixels per newton
    var delta = G.rollerAngle === null ? 0 : G.rollerAngle;  // null: a regular wheel, without rollers
    var e = R - G.profileRadius, rho = G.profileRadius, cd = Math.cos(delta), sd = Math.sin(delta);
    var hl = nr ? R * Math.sin(Math.PI / nr) / Math.max(cd, 0.3) : 0;
    api.scale = sc; api.origin = { x: cx, y: cy };

    // The profile arc of a roller on spoke angle a and its mirror image about the roller axis, in the wheel
    // plane (x, z); drawn over ROLLER_SPAN of the roller's sector, so that neighbours do not overlap.
    var ROLLER_SPAN = 0.85;
    function rollerOutline(a) {
      var ux = Math.sin(a), uz = Math.cos(a), pts = [], k, b;
      for (k = 0; k <= 12; k++) {
        b = ROLLER_SPAN * Math.PI / nr * (k / 6 - 1);
        pts.push([e * ux + rho * Math.sin(a + b), e * uz + rho * Math.cos(a + b)]);
      }
      var inner = pts.map(function (p) {
        var d = (p[0] - G.R0 * ux) * ux + (p[1] - G.R0 * uz) * uz;
        return [p[0] - 2 * d * ux, p[1] - 2 * d * uz];
      }).reverse();
      return pts.concat(inner);
    }

    function draw(f) {
      var phi = S.phi[f], h = S.h[f], yaw = S.yaw[f], ex = [Math.cos(yaw), Math.sin(yaw)], ey = [-ex[1], ex[0]];
      var F = [S.fx[f], S.fy[f], S.fz[f]], inContact = nr ? CONTACT[0][f] : 0;
      var travelled = S.px[f] * ex[0] + S.py[f] * ex[1];
      var q = nr ? [S.qx[f], S.qy[f], S.qz[f]] : [0, 0, -h];
      var qf = q[0] * ex[0] + q[1] * ex[1], ql = q[0] * ey[0] + q[1] * ey[1];
      var spokes = [];

      // side view
      sctx.clearRect(0, 0, SZ, SZ);
      sctx.font = "12px system-ui, sans-serif";
      var gy = cy + h * sc, spacing = 0.5 * R, shift = ((travelled % spacing) + spacing) % spacing;
      sctx.fillStyle = "#f1ece2"; sctx.fillRect(0, gy, SZ, SZ - gy);
      sctx.strokeStyle = "#8a7a5a"; sctx.lineWidth = 2;
      sctx.beginPath(); sctx.moveTo(0, gy); sctx.lineTo(SZ, gy); sctx.stroke();
      sctx.lineWidth = 1;
      for (var gx = -2 * R - shift; gx < 2 * R; gx += spacing) {
        sctx.beginPath(); sctx.moveTo(cx + gx * sc, gy); sctx.lineTo(cx + gx * sc - 8, gy + 10); sctx.stroke();
      }
      sctx.setLineDash([4, 4]); sctx.strokeStyle = "#bbb";
      sctx.beginPath(); sctx.arc(cx, cy, R * sc, 0, 2 * Math.PI); sctx.stroke(); sctx.setLineDash([]);
      if (nr) {
        for (var j = 1; j <= nr; j++) {
          var a = phi + 2 * Math.PI * j / nr;
          spokes.push(Math.atan2(-Math.cos(a), Math.sin(a)));
          sctx.strokeStyle = "#666"; sctx.lineWidth = 3;
          sctx.beginPath(); sctx.moveTo(cx, cy);
          sctx.lineTo(cx + G.R0 * Math.sin(a) * sc, cy - G.R0 * Math.cos(a) * sc); sctx.stroke();
          sctx.beginPath();
          rollerOutline(a).forEach(function (p, k) {
            if (k) sctx.lineTo(cx + p[0] * sc, cy - p[1] * sc); else sctx.moveTo(cx + p[0] * sc, cy - p[1] * sc);
          });
          sctx.closePath();
          sctx.fillStyle = j === inContact ? "rgba(220,0,0,0.75)" : "#d9d9d9"; sctx.fill();
          sctx.strokeStyle = INK; sctx.lineWidth = 1; sctx.stroke();
          label(sctx, String(j), cx + 0.45 * R * Math.sin(a) * sc, cy - 0.45 * R * Math.cos(a) * sc + 4, "center", "#444");
        }
        sctx.fillStyle = "#888"; sctx.beginPath(); sctx.arc(cx, cy, 0.18 * R * sc, 0, 2 * Math.PI); sctx.fill();
      } else {
        sctx.fillStyle = "#d9d9d9"; sctx.strokeStyle = INK;
        sctx.beginPath(); sctx.arc(cx, cy, R * sc, 0, 2 * Math.PI); sctx.fill(); sctx.stroke();
        for (var k = 0; k < 6; k++) {
          var b = phi + Math.PI * k / 3;
          spokes.push(Math.atan2(-Math.cos(b), Math.sin(b)));
          sctx.strokeStyle = "#666"; sctx.lineWidth = 3;
          sctx.beginPath(); sctx.moveTo(cx, cy); sctx.lineTo(cx + 0.8 * R * Math.sin(b) * sc, cy - 0.8 * R * Math.cos(b) * sc);
          sctx.stroke();
        }
      }
      var px = cx + qf * sc, py = cy - q[2] * sc;
      var ff = F[0] * ex[0] + F[1] * ex[1];
      arrow(sctx, px, py, px + ff * fs, py - F[2] * fs, FORCE, 3);
      sctx.fillStyle = HOT; sctx.beginPath(); sctx.arc(px, py, 4, 0, 2 * Math.PI); sctx.fill();
      label(sctx, "t = " + (T0 + f * DT).toFixed(3) + " s", 8, 18);
      label(sctx, "Fz = " + F[2].toFixed(0) + " N,  F forward = " + ff.toFixed(0) + " N", 8, 34);
      label(sctx, "roller in contact: " + (nr ? (inContact || "none") : "(continuous contact)"), 8, 50);
      arrow(sctx, SZ - 20 - forceTop / 2 * fs, SZ - 14, SZ - 20, SZ - 14, FORCE, 3);
      label(sctx, forceTop / 2 + " N", SZ - 24 - forceTop / 2 * fs, SZ - 10, "right");

      // top view
      tctx.clearRect(0, 0, SZ, SZ);
      tctx.font = "12px system-ui, sans-serif";
      var tcy = SZ / 2;
      tctx.save(); tctx.translate(cx, tcy); tctx.scale(sc, -sc); tctx.rotate(-yaw);
      tctx.translate(-S.px[f], -S.py[f]);
      tctx.strokeStyle = "#e6e0d4"; tctx.lineWidth = 1 / sc;
      var reach = 2.6 * R;
      for (var wx = Math.floor((S.px[f] - reach) / spacing) * spacing; wx < S.px[f] + reach; wx += spacing) {
        tctx.beginPath(); tctx.moveTo(wx, S.py[f] - reach); tctx.lineTo(wx, S.py[f] + reach); tctx.stroke();
      }
      for (var wy = Math.floor((S.py[f] - reach) / spacing) * spacing; wy < S.py[f] + reach; wy += spacing) {
        tctx.beginPath(); tctx.moveTo(S.px[f] - reach, wy); tctx.lineTo(S.px[f] + reach, wy); tctx.stroke();
      }
      tctx.restore();
      var half = nr ? Math.max(hl * Math.abs(sd) + 0.1 * R, 0.3 * R) : 0.3 * R;
      tctx.strokeStyle = INK; tctx.lineWidth = 1; tctx.fillStyle = "rgba(200,200,210,0.5)";
      tctx.fillRect(cx - R * sc, tcy - half * sc, 2 * R * sc, 2 * half * sc);
      tctx.strokeRect(cx - R * sc, tcy - half * sc, 2 * R * sc, 2 * half * sc);
      if (nr) {
        for (var pass = 0; pass < 2; pass++) {
          for (var jj = 1; jj <= nr; jj++) {
            var aa = phi + 2 * Math.PI * jj / nr, lower = Math.cos(aa) < 0;
            if (lower !== (pass === 1)) continue;
            var rx = G.R0 * Math.sin(aa), ax = -cd * Math.cos(aa) * hl, ay = sd * hl;
            tctx.strokeStyle = jj === inContact ? HOT : lower ? "#555" : "#ccc";
            tctx.lineWidth = Math.max(3, G.rRoller * sc * (lower ? 0.8 : 0.5));
            tctx.lineCap = "round";
            tctx.beginPath(); tctx.moveTo(cx + (rx - ax) * sc, tcy + ay * sc); tctx.lineTo(cx + (rx + ax) * sc, tcy - ay * sc);
            tctx.stroke();
          }
        }
        tctx.lineCap = "butt";
      } else if (G.rollerAngle !== null) {
        tctx.strokeStyle = "#555"; tctx.lineWidth = 2;
        [-0.6, 0, 0.6].forEach(function (s) {
          tctx.beginPath(); tctx.moveTo(cx + (s * R - cd * 0.3 * R) * sc, tcy + sd * 0.3 * R * sc);
          tctx.lineTo(cx + (s * R + cd * 0.3 * R) * sc, tcy - sd * 0.3 * R * sc); tctx.stroke();
        });
      }
      var tx = cx + qf * sc, ty = tcy - ql * sc, fl = F[0] * ey[0] + F[1] * ey[1];
      arrow(tctx, tx, ty, tx + ff * fs, ty - fl * fs, FORCE, 3);
      tctx.fillStyle = HOT; tctx.beginPath(); tctx.arc(tx, ty, 4, 0, 2 * Math.PI); tctx.fill();
      var g = Math.min(Math.max(f, 1), N - 1);
      var vx = (S.px[g] - S.px[g - 1]) / DT, vy = (S.py[g] - S.py[g - 1]) / DT;
      arrow(tctx, cx, tcy, cx + 0.1 * (vx * ex[0] + vy * ex[1]) * sc, tcy - 0.1 * (vx * ey[0] + vy * ey[1]) * sc, VEL, 2.5);
      label(tctx, "friction force: forward " + ff.toFixed(0) + " N, lateral " + fl.toFixed(0) + " N", 8, 18);

      api.wheel = { contact: inContact, spokeAngles: spokes, contactPoint: [px, py], forceTip: [px + ff * fs, py - F[2] * fs] };
    }
    return draw;
  }

  // --- playback ------------------------------------------------------------------------------------------

  var draw = (scene.kind === "platform" ? platformView : rigView)(document.getElementById("views"));
  var controls = document.getElementById("controls");
  controls.innerHTML = '<button id="play" type="button">Pause</button>' +
    '<input id="slider" type="range" min="0" max="' + (N - 1) + '" step="1" value="0" aria-label="time">' +
    '<span id="time"></span><label>speed <select id="speed">' +
    [0.1, 0.25, 0.5, 1, 2, 4].map(function (s) { return '<option value="' + s + '"' + (s === 1 ? " selected" : "") + ">" + s + "\u00d7</option>"; }).join("") +
    "</select></label>" +
    (scene.kind === "platform" ? '<label><input id="follow" type="checkbox"> follow the platform (zoom)</label>' : "");
  var button = document.getElementById("play"), slider = document.getElementById("slider");
  var clock = document.getElementById("time"), speed = document.getElementById("speed");
  var simTime = T0, last = null, tEnd = T0 + (N - 1) * DT;

  function show(f) {
    f = Math.max(0, Math.min(N - 1, f));
    api.frame = f; api.t = T0 + f * DT;
    slider.value = String(f);
    clock.textContent = "t = " + api.t.toFixed(2) + " s";
    draw(f);
    api.draws += 1;
  }
  api.seek = function (t) { api.pause(); simTime = t; show(Math.round((t - T0) / DT)); return api.t; };
  api.play = function () { api.playing = true; button.textContent = "Pause"; last = null; };
  api.pause = function () { api.playing = false; button.textContent = "Play"; };
  api.setSpeed = function (s) { api.speed = +s; speed.value = String(s); };
  button.addEventListener("click", function () { if (api.playing) api.pause(); else api.play(); });
  slider.addEventListener("input", function () {
    api.pause(); show(parseInt(slider.value, 10)); simTime = api.t;
  });
  speed.addEventListener("change", function () { api.speed = +speed.value; });
  var follow = document.getElementById("follow");
  api.setFollow = function (on) { api.follow = !!on; if (follow) follow.checked = api.follow; show(api.frame); };
  if (follow) follow.addEventListener("change", function () { api.setFollow(follow.checked); });

  function tick(now) {
    if (api.playing) {
      if (last !== null) {
        simTime += (now - last) / 1000 * api.speed;
        if (simTime > tEnd) simTime = T0;
      }
      last = now;
      var f = Math.round((simTime - T0) / DT);
      if (f !== api.frame || api.draws === 0) show(f);
    }
    window.requestAnimationFrame(tick);
  }
  show(0);
  api.play();
  window.requestAnimationFrame(tick);
}());
