// SPDX-License-Identifier: Apache-2.0
// report.html's script, inlined into the page at build time (report/CMakeLists.txt).
// Per case, one viewer flips between the images in place (buttons or keys), zooms them with
// nearest-neighbour scaling and reads the linear values under the pointer; above the cases,
// filters by status, family and change. No network and no framework: the values come from a
// per-case pixels.js, loaded by a <script> element because file:// pages may run scripts
// from their folder but may not read pixels of their own images (their origin is opaque, so
// a canvas drawn from them is tainted).
"use strict";
(function () {
  const pixels = {};  // case name -> {w, h, images: {name: Float32Array}}
  const waiting = {};  // case name -> callbacks to run once its pixels.js has arrived

  function bytesOf(b64) {
    const bin = atob(b64);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }

  // One image of a pixels.js (report/viewer_data.h) as its little-endian 32-bit words:
  // a bare base64 string of them, {same: name}, or {codec: "shuffle4-deflate", xor?: name,
  // data}: four byte planes in a zlib stream, each word XORed with the named image's.
  async function wordsOf(value, count, done) {
    if (typeof value === "string") {
      const b = bytesOf(value), words = new Uint32Array(b.length / 4);
      for (let i = 0; i < words.length; i++)
        words[i] = b[4 * i] | b[4 * i + 1] << 8 | b[4 * i + 2] << 16 | b[4 * i + 3] << 24;
      return words;
    }
    if (value.same) return done[value.same];
    if (value.codec !== "shuffle4-deflate") throw new Error("unknown codec " + value.codec);
    const stream = new Blob([bytesOf(value.data)]).stream()
      .pipeThrough(new DecompressionStream("deflate"));
    const planes = new Uint8Array(await new Response(stream).arrayBuffer());
    if (planes.length !== 4 * count) throw new Error("pixel data of the wrong size");
    const base = value.xor ? done[value.xor] : null;
    const words = new Uint32Array(count);
    for (let i = 0; i < count; i++) {
      words[i] = (planes[i] | planes[count + i] << 8 | planes[2 * count + i] << 16 |
                  planes[3 * count + i] << 24) ^ (base ? base[i] : 0);
    }
    return words;
  }

  // The words as float32, whatever the host's byte order.
  function floatsOf(words) {
    const view = new DataView(new ArrayBuffer(4 * words.length));
    for (let i = 0; i < words.length; i++) view.setUint32(4 * i, words[i], true);
    const out = new Float32Array(words.length);
    for (let i = 0; i < out.length; i++) out[i] = view.getFloat32(4 * i, true);
    return out;
  }

  // Called by each pixels.js: float32 RGB, row 0 at the top.
  window.speculaPixels = async function (key, w, h, images) {
    const done = {}, decoded = {};
    try {
      for (const name in images) {
        done[name] = await wordsOf(images[name], 3 * w * h, done);
        decoded[name] = floatsOf(done[name]);
      }
    } catch (e) {
      for (const v of document.querySelectorAll(".viewer"))
        if (v.dataset.key === key)
          v.querySelector(".probe-note").textContent = "Could not read the pixel values: " + e;
      return;
    }
    pixels[key] = { w: w, h: h, images: decoded };
    for (const f of waiting[key] || []) f();
    delete waiting[key];
  };

  function withPixels(viewer, f) {
    const key = viewer.dataset.key;
    if (pixels[key]) return f(pixels[key]);
    if (!viewer.dataset.pixels) return;
    if (!waiting[key]) {
      waiting[key] = [];
      const s = document.createElement("script");
      s.src = viewer.dataset.pixels;
      s.onerror = function () {
        viewer.querySelector(".probe-note").textContent =
          "Could not load " + viewer.dataset.pixels + ".";
      };
      document.head.appendChild(s);
    }
    waiting[key].push(function () { f(pixels[key]); });
  }

  function fmt(v) {
    if (!isFinite(v)) return String(v);
    return v === 0 ? "0" : Math.abs(v) >= 1e-3 && Math.abs(v) < 1e4 ? v.toFixed(5)
                                                                       : v.toExponential(3);
  }

  function setUpViewer(viewer) {
    const imgs = Array.from(viewer.querySelectorAll(".stage img"));
    const viewButtons = Array.from(viewer.querySelectorAll("button[data-view]"));
    const zoomButtons = Array.from(viewer.querySelectorAll("button[data-zoom]"));
    const legends = Array.from(viewer.querySelectorAll(".legend"));
    const stage = viewer.querySelector(".stage");
    let current = Math.max(0, imgs.findIndex(function (i) { return i.classList.contains("shown"); }));
    let previous = current;
    let zoom = 2;

    function show(i) {
      if (i < 0 || i >= imgs.length) return;
      if (i !== current) { previous = current; current = i; }
      imgs.forEach(function (img, k) { img.classList.toggle("shown", k === current); });
      viewButtons.forEach(function (b, k) { b.classList.toggle("on", k === current); });
      legends.forEach(function (l) { l.hidden = l.dataset.view !== String(current); });
    }
    function setZoom(z) {
      zoom = Math.min(8, Math.max(1, z));
      for (const img of imgs)
        if (img.naturalWidth) img.style.width = img.naturalWidth * zoom + "px";
      zoomButtons.forEach(function (b) { b.classList.toggle("on", Number(b.dataset.zoom) === zoom); });
    }
    for (const img of imgs) img.addEventListener("load", function () { setZoom(zoom); });
    setZoom(zoom);
    viewButtons.forEach(function (b, k) { b.addEventListener("click", function () { show(k); }); });
    zoomButtons.forEach(function (b) {
      b.addEventListener("click", function () { setZoom(Number(b.dataset.zoom)); });
    });
    viewer.addEventListener("keydown", function (e) {
      if (e.key >= "1" && e.key <= "9") show(Number(e.key) - 1);
      else if (e.key === "f" || e.key === " ") show(previous);
      else if (e.key === "ArrowRight") show((current + 1) % imgs.length);
      else if (e.key === "ArrowLeft") show((current + imgs.length - 1) % imgs.length);
      else if (e.key === "+" || e.key === "=") setZoom(zoom * 2);
      else if (e.key === "-") setZoom(zoom / 2);
      else return;
      e.preventDefault();
    });
    // Keys act on the viewer under the pointer, without a click first.
    stage.addEventListener("mouseenter", function () { viewer.focus({ preventScroll: true }); });

    const rows = {};
    for (const tr of viewer.querySelectorAll("table.probe tr[data-row]")) rows[tr.dataset.row] = tr;
    const at = viewer.querySelector("table.probe th.at");
    function probe(e) {
      const img = imgs[current];
      const r = img.getBoundingClientRect();
      if (!img.naturalWidth || !r.width) return;
      const x = Math.floor((e.clientX - r.left) * img.naturalWidth / r.width);
      const y = Math.floor((e.clientY - r.top) * img.naturalHeight / r.height);
      if (x < 0 || y < 0 || x >= img.naturalWidth || y >= img.naturalHeight) return;
      at.textContent = "pixel (" + x + ", " + y + ")";
      withPixels(viewer, function (p) {
        if (x >= p.w || y >= p.h) return;
        const i = 3 * (y * p.w + x);
        const value = function (name, c) {
          const a = p.images[name];
          return a ? a[i + c] : NaN;
        };
        // Each row needs its images; a missing one shows "-", a NaN pixel "NaN".
        const set = function (row, names, f) {
          const cells = rows[row].querySelectorAll("td");
          const have = names.every(function (n) { return p.images[n]; });
          for (let c = 0; c < 3; c++) {
            const v = have ? f(c) : NaN;
            cells[c + 1].textContent = have ? fmt(v) : "-";
            // The float itself, to nine significant digits (enough to name every float32).
            cells[c + 1].title = have ? (isFinite(v) ? v.toPrecision(9) : String(v)) : "";
          }
        };
        set("native", ["native"], function (c) { return value("native", c); });
        set("povray", ["povray"], function (c) { return value("povray", c); });
        set("reference", ["reference"], function (c) { return value("reference", c); });
        set("native - povray", ["native", "povray"], function (c) {
          return value("native", c) - value("povray", c);
        });
        set("native - reference", ["native", "reference"], function (c) {
          return value("native", c) - value("reference", c);
        });
      });
    }
    stage.addEventListener("mousemove", probe);
  }

  function setUpFilters() {
    const form = document.getElementById("filters");
    if (!form) return;
    const family = document.getElementById("family");
    const changed = document.getElementById("changed");
    const count = document.getElementById("shown-count");
    function apply() {
      const statuses = new Set();
      for (const box of form.querySelectorAll("input[data-status]"))
        if (box.checked) statuses.add(box.dataset.status);
      let shown = 0, total = 0;
      for (const el of document.querySelectorAll("section[data-case], tr[data-case]")) {
        const ok = statuses.has(el.dataset.status) &&
                   (!family.value || el.dataset.family === family.value) &&
                   (!changed || !changed.checked ||
                    el.dataset.change === "regressed" || el.dataset.change === "improved" ||
                    el.dataset.change === "new");
        el.hidden = !ok;
        if (el.tagName === "SECTION") { total++; if (ok) shown++; }
      }
      count.textContent = shown + " of " + total + " cases shown";
    }
    form.addEventListener("change", apply);
    form.addEventListener("submit", function (e) { e.preventDefault(); });
    apply();
  }

  for (const v of document.querySelectorAll(".viewer")) setUpViewer(v);
  setUpFilters();
})();
