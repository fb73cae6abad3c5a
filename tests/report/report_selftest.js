// SPDX-License-Identifier: Apache-2.0
// Injected by report_browser_test.cpp into a copy of report.html (never shipped): exercises
// the page as a reader would in headless Chromium and writes what it saw as JSON into
// <pre id="selftest-result">, which the test reads from --dump-dom. It only observes and
// clicks; every verdict is made by the C++ test. The URL fragment "#probe=X,Y" names the pixel
// to point at.
"use strict";
window.addEventListener("load", function () {
  const out = {};
  const finish = function () {
    const pre = document.createElement("pre");
    pre.id = "selftest-result";
    pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  };
  const shownOf = function (viewer) { return viewer.querySelector(".stage img.shown"); };
  const images = Array.from(document.images);
  out.images = images.length;
  out.broken_images = images.filter(function (i) { return !i.complete || i.naturalWidth === 0; })
                            .map(function (i) { return i.getAttribute("src"); });
  const links = Array.from(document.querySelectorAll("a[href^='#']"));
  out.fragment_links = links.length;
  out.dangling_links = links.filter(function (a) {
    return !document.getElementById(a.getAttribute("href").slice(1));
  }).map(function (a) { return a.getAttribute("href"); });
  out.index_rows = document.querySelectorAll("table.index tr[data-case]").length;
  out.sections = document.querySelectorAll("section[data-case]").length;

  const first = document.querySelector("section[data-case]");
  out.first_case = first.querySelector("h2").firstChild.textContent.trim();
  out.first_index_case = document.querySelector("table.index tr[data-case] a").textContent;
  out.first_index_margin = document.querySelector("table.index tr[data-case] td.margin").textContent;
  const viewer = first.querySelector(".viewer");
  const opened = shownOf(viewer);
  out.first_shown = { src: opened.getAttribute("src"), kind: opened.dataset.kind,
                      loaded: opened.complete && opened.naturalWidth > 0,
                      width: opened.getBoundingClientRect().width };
  const legend = viewer.querySelector(".legend:not([hidden])");
  out.first_legend = legend ? legend.textContent : "";

  // Flip with the first button, then back with the "f" key; zoom to 4x.
  viewer.querySelector("button[data-view='0']").click();
  const afterClick = shownOf(viewer);
  out.flip_button = { src: afterClick.getAttribute("src"),
                      width: afterClick.getBoundingClientRect().width,
                      shown_count: viewer.querySelectorAll(".stage img.shown").length };
  viewer.dispatchEvent(new KeyboardEvent("keydown", { key: "f", bubbles: true }));
  out.flip_key = shownOf(viewer).getAttribute("src");
  viewer.querySelector("button[data-zoom='4']").click();
  out.zoom4 = { width: shownOf(viewer).getBoundingClientRect().width,
                natural: shownOf(viewer).naturalWidth };

  // Filters: one family, then no failures.
  const visible = function () {
    return Array.from(document.querySelectorAll("section[data-case]"))
      .filter(function (s) { return !s.hidden; })
      .map(function (s) { return s.querySelector("h2").firstChild.textContent.trim(); });
  };
  const family = document.getElementById("family");
  family.value = "demo";
  family.dispatchEvent(new Event("change", { bubbles: true }));
  out.filter_family_demo = visible();
  family.value = "";
  family.dispatchEvent(new Event("change", { bubbles: true }));
  const failBox = document.querySelector("#filters input[data-status='fail']");
  failBox.checked = false;
  failBox.dispatchEvent(new Event("change", { bubbles: true }));
  out.filter_no_fail = visible();
  failBox.checked = true;
  failBox.dispatchEvent(new Event("change", { bubbles: true }));
  out.filter_all = visible();

  // Point at one pixel: its linear values arrive from pixels.js.
  const m = /probe=(\d+),(\d+)/.exec(location.hash);
  const px = m ? Number(m[1]) : 0, py = m ? Number(m[2]) : 0;
  const img = shownOf(viewer);
  img.scrollIntoView();
  const r = img.getBoundingClientRect();
  const scale = r.width / img.naturalWidth;
  viewer.querySelector(".stage").dispatchEvent(new MouseEvent("mousemove", {
    bubbles: true, clientX: r.left + (px + 0.5) * scale, clientY: r.top + (py + 0.5) * scale }));
  let tries = 0;
  const row = function (name) {
    return Array.from(viewer.querySelectorAll("tr[data-row='" + name + "'] td"))
      .slice(1).map(function (td) { return td.textContent; });
  };
  const exact = function (name) {
    return Array.from(viewer.querySelectorAll("tr[data-row='" + name + "'] td"))
      .slice(1).map(function (td) { return td.title; });
  };
  (function wait() {
    if (row("native")[0] === "" && tries++ < 100) return setTimeout(wait, 50);
    out.probe = { at: viewer.querySelector("th.at").textContent, native: row("native"),
                  povray: row("povray"), reference: row("reference"),
                  native_minus_reference: row("native - reference"),
                  exact: { native: exact("native"), povray: exact("povray"),
                           reference: exact("reference") } };
    finish();
  })();
});
