#include "serve/serve_page.h"

namespace sp {

const char* servePageHtml() {
  return R"PAGE(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>shadowplay serve</title>
<style>
body { font: 14px system-ui, sans-serif; margin: 1em; background: #1b1712; color: #eee3cc; }
h1 { font-size: 1.2em; margin: 0 0 .5em; } a { color: #f0c070; }
#status.ok { color: #9fd49f; } #status.failed { color: #ff9c8c; }
#error { background: #3a1712; color: #ffd7cc; padding: .6em; white-space: pre; overflow-x: auto; }
#error:empty { display: none; }
.row { display: flex; gap: 1em; flex-wrap: wrap; align-items: flex-start; }
video, #frameBox { width: 640px; max-width: 100%; background: #000; }
#frameBox { position: relative; } #frameBox img, #frameBox canvas { width: 100%; display: block; }
#frameBox canvas { position: absolute; left: 0; top: 0; height: 100%; }
#timeline { width: 100%; height: 54px; background: #2a241c; cursor: pointer; display: block; margin: .5em 0; }
#scrub { width: 100%; }
table { border-collapse: collapse; } td, th { padding: 1px 8px; text-align: right; border-bottom: 1px solid #3a3228; }
th { color: #c8b690; font-weight: normal; } td.l, th.l { text-align: left; }
button { background: #5a4630; color: #eee3cc; border: 1px solid #8a6a40; padding: 2px 8px; cursor: pointer; }
</style></head>
<body data-builds="0">
<h1>shadowplay serve · <span id="scene"></span></h1>
<div id="status">waiting for the first build…</div>
<pre id="error"></pre>
<div class="row">
  <video id="preview" controls muted preload="metadata"></video>
  <div id="frameBox"><img id="frame" alt="frame"><canvas id="paths"></canvas></div>
</div>
<canvas id="timeline" title="key frames (ticks) and captions (bars); click to go to a frame"></canvas>
<input id="scrub" type="range" min="0" max="0" value="0">
<div>frame <span id="frameNo">–</span>, t = <span id="frameT">–</span> s</div>
<div class="row">
  <div><h2>Configuration at this frame</h2><div id="config"></div></div>
  <div><h2>Last build</h2><table id="stages"></table><div id="reran"></div></div>
</div>
<script>
"use strict";
const $ = (id) => document.getElementById(id);
let data = null, shown = -1, frameIndex = 0;
const deg = (r) => r * 180 / Math.PI;
const round = (v, n) => Number(v.toFixed(n));

async function getJson(path, builds) {
  const r = await fetch(path + "?b=" + builds);
  if (!r.ok) return null;
  return r.json();
}

function actorsOf(motion) { return motion ? (motion.actors || [motion]) : []; }

async function loadBuild(status) {
  const [scene, frames, motion] = await Promise.all([
    getJson("/files/scene.json", status.builds), getJson("/files/frames.json", status.builds),
    getJson("/files/motion.json", status.builds)]);
  if (!scene || !frames) return;
  data = { scene, frames, actors: actorsOf(motion) };
  $("scene").textContent = scene.name;
  $("preview").src = "/files/preview.mp4?b=" + status.builds;
  $("scrub").max = Math.max(0, frames.files.length - 1);
  frameIndex = Math.min(frameIndex, frames.files.length - 1);
  showFrame(frameIndex);
}

function showStatus(status) {
  const el = $("status");
  el.className = status.ok ? "ok" : "failed";
  el.textContent = "build " + status.builds + (status.ok ? ": ok" : ": failed; the film shown is the last good one") +
                   (status.building ? " · building…" : "");
  $("error").textContent = status.ok ? "" : status.error;
  const rows = ["<tr><th class=l>stage</th><th class=l></th><th>s</th><th class=l>why it ran</th></tr>"];
  const order = ["parse", "primary", "secondary", "legs", "render", "mix", "encode", "report"];
  const rank = (n) => (order.indexOf(n) + 1) || 99;
  const entries = Object.entries(status.stages || {}).sort((a, b) => rank(a[0]) - rank(b[0]));
  for (const [name, s] of entries)
    rows.push("<tr><td class=l>" + name + "</td><td class=l>" + (s.ran ? "ran" : "cached") + "</td><td>" +
              s.seconds.toFixed(2) + "</td><td class=l>" + (s.reason || "").replace(/</g, "&lt;") + "</td></tr>");
  $("stages").innerHTML = rows.join("");
  $("reran").textContent = (status.reran || []).length ? "ran: " + status.reran.join(", ") : "nothing ran; all cached";
}

function worldToPixel(x, y, w, h) {
  const size = data.scene.screen.size;
  return [x / size[0] * w, h - y / size[1] * h];
}

function drawPaths() {
  const c = $("paths"), img = $("frame");
  const w = c.width = img.naturalWidth || 640, h = c.height = img.naturalHeight || 360;
  const g = c.getContext("2d");
  g.clearRect(0, 0, w, h);
  const colours = ["#ffd070", "#70d0ff", "#ff80c0", "#a0ff90"];
  data.actors.forEach((a, k) => {
    g.strokeStyle = colours[k % colours.length];
    g.lineWidth = 2;
    g.beginPath();
    a.frames.forEach((f, i) => {
      const [px, py] = worldToPixel(f.q[0], f.q[1], w, h);
      if (i === 0) g.moveTo(px, py); else g.lineTo(px, py);
    });
    g.stroke();
    const f = a.frames[Math.min(frameIndex, a.frames.length - 1)];
    const [px, py] = worldToPixel(f.q[0], f.q[1], w, h);
    g.fillStyle = g.strokeStyle;
    g.beginPath(); g.arc(px, py, 5, 0, 2 * Math.PI); g.fill();
  });
}

function keyFrameYaml(t, q) {
  const parts = ["t: " + round(t, 3), "x: " + round(q[0], 4), "y: " + round(q[1], 4), "theta: " + round(deg(q[2]), 2)];
  for (let j = 2; j <= 10; ++j) parts.push("j" + j + ": " + round(deg(q[j + 1]), 2));
  return "- {" + parts.join(", ") + "}";
}

function showConfig() {
  const box = $("config");
  box.innerHTML = "";
  data.actors.forEach((a) => {
    const f = a.frames[Math.min(frameIndex, a.frames.length - 1)];
    const head = ["actor", "x m", "y m", "θ°"].concat([2, 3, 4, 5, 6, 7, 8, 9, 10].map((j) => "j" + j + "°"));
    const cells = [a.actor, f.q[0].toFixed(3), f.q[1].toFixed(3)].concat(f.q.slice(2).map((r) => deg(r).toFixed(1)));
    const table = document.createElement("table");
    table.innerHTML = "<tr>" + head.map((h) => "<th>" + h + "</th>").join("") + "</tr><tr>" +
                      cells.map((c) => "<td>" + c + "</td>").join("") + "</tr>";
    const button = document.createElement("button");
    button.textContent = "copy as key frame";
    button.className = "copy";
    button.dataset.yaml = keyFrameYaml(f.t, f.q);
    button.onclick = async () => {
      try { await navigator.clipboard.writeText(button.dataset.yaml); button.textContent = "copied"; }
      catch (e) { window.prompt("Copy the key frame:", button.dataset.yaml); }
    };
    box.append(table, button);
  });
}

function drawTimeline() {
  const c = $("timeline");
  const w = c.width = c.clientWidth, h = c.height = c.clientHeight;
  const g = c.getContext("2d");
  g.clearRect(0, 0, w, h);
  const count = data.frames.files.length, fps = data.scene.screen.fps;
  const length = Math.max(count / fps, 1e-6);
  const xOf = (t) => t / length * w;
  g.fillStyle = "#6a5a3a";
  for (const cap of data.scene.captions || []) g.fillRect(xOf(cap.t), 34, Math.max(2, xOf(cap.until) - xOf(cap.t)), 12);
  g.fillStyle = "#f0c070";
  for (const a of data.scene.actors || [])
    for (const k of a.keyframes) g.fillRect(xOf(k.t) - 1, 6, 3, 22);
  g.fillStyle = "#ffffff";
  g.fillRect(xOf(frameIndex / fps), 0, 2, h);
}

function showFrame(i) {
  if (!data) return;
  frameIndex = Math.max(0, Math.min(i, data.frames.files.length - 1));
  $("scrub").value = frameIndex;
  $("frameNo").textContent = frameIndex + 1;
  $("frameT").textContent = (frameIndex / data.scene.screen.fps).toFixed(2);
  const img = $("frame");
  img.onload = drawPaths;
  img.src = "/files/" + data.frames.files[frameIndex] + "?b=" + document.body.dataset.builds;
  showConfig();
  drawTimeline();
}

$("scrub").addEventListener("input", (e) => showFrame(Number(e.target.value)));
$("timeline").addEventListener("click", (e) => {
  if (!data) return;
  const r = e.target.getBoundingClientRect();
  showFrame(Math.round((e.clientX - r.left) / r.width * data.frames.files.length));
});
document.addEventListener("keydown", (e) => {
  if (e.key === "ArrowRight") showFrame(frameIndex + 1);
  if (e.key === "ArrowLeft") showFrame(frameIndex - 1);
});

function onStatus(status) {
  showStatus(status);
  const builds = String(status.builds);
  if (document.body.dataset.builds !== builds) {
    document.body.dataset.builds = builds;
    if (status.ok || !data) loadBuild(status);
  }
}

fetch("/status.json").then((r) => r.json()).then(onStatus);
const events = new EventSource("/events");
events.onmessage = (e) => onStatus(JSON.parse(e.data));
</script>
</body></html>
)PAGE";
}

}  // namespace sp
