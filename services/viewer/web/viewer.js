// SPDX-License-Identifier: Apache-2.0
// The igmpc viewer page: draws each snapshot igmpc-viewer sends (docs/viewer.md) as an SVG top
// view, an objective plot and two tables. No library, no network beyond the viewer itself.
"use strict";

const SVG = "http://www.w3.org/2000/svg";
const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];

function element(name, attributes, parent) {
  const node = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  if (parent) parent.appendChild(node);
  return node;
}

// The box to draw: the working area, or the data's extent if the area is unbounded.
function bounds(snapshot) {
  const area = snapshot.mission.area;
  if (Math.abs(area.min_x) < 1e12 && Math.abs(area.max_x) < 1e12) {
    return { minX: area.min_x, minY: area.min_y, maxX: area.max_x, maxY: area.max_y };
  }
  const xs = [], ys = [];
  for (const uav of snapshot.uavs) for (const [x, y] of uav.path) { xs.push(x); ys.push(y); }
  for (const target of snapshot.targets) { xs.push(target.x); ys.push(target.y); }
  if (xs.length === 0) return { minX: -100, minY: -100, maxX: 100, maxY: 100 };
  const pad = 50;
  return { minX: Math.min(...xs) - pad, minY: Math.min(...ys) - pad,
           maxX: Math.max(...xs) + pad, maxY: Math.max(...ys) + pad };
}

function drawTopView(snapshot) {
  const svg = document.getElementById("top-view");
  svg.replaceChildren();
  const size = 640, margin = 10;
  const box = bounds(snapshot);
  const scale = (size - 2 * margin) / Math.max(box.maxX - box.minX, box.maxY - box.minY);
  const px = (x) => margin + (x - box.minX) * scale;
  const py = (y) => size - margin - (y - box.minY) * scale;
  element("rect", { x: px(box.minX), y: py(box.maxY), width: (box.maxX - box.minX) * scale,
                    height: (box.maxY - box.minY) * scale, fill: "none", stroke: "#999" }, svg);
  for (const zone of snapshot.zones) {
    element("circle", { class: "zone", cx: px(zone.x), cy: py(zone.y),
                        r: Math.max(zone.radius * scale, 1), fill: "rgba(214,39,40,0.12)",
                        stroke: "#d62728", "stroke-width": 1 }, svg);
  }
  for (const target of snapshot.targets) {
    const g = element("g", { class: "target", id: "target-" + target.target,
                             "data-x": target.x, "data-y": target.y }, svg);
    if (target.ellipse) {
      const e = target.ellipse;
      element("ellipse", { cx: px(target.x), cy: py(target.y),
                           rx: Math.max(e.semi_major * scale, 2), ry: Math.max(e.semi_minor * scale, 2),
                           transform: `rotate(${-e.orientation * 180 / Math.PI} ${px(target.x)} ${py(target.y)})`,
                           fill: "none", stroke: "#000", "stroke-width": 1.2 }, g);
    }
    const x = px(target.x), y = py(target.y);
    element("path", { d: `M${x - 4},${y - 4}L${x + 4},${y + 4}M${x - 4},${y + 4}L${x + 4},${y - 4}`,
                      stroke: "#000", "stroke-width": 1.5 }, g);
    element("text", { x: x + 6, y: y - 6, "font-size": 11 }, g).textContent = "T" + target.target;
  }
  snapshot.uavs.forEach((uav, index) => {
    const colour = COLOURS[index % COLOURS.length];
    const points = uav.path.map(([x, y]) => `${px(x).toFixed(1)},${py(y).toFixed(1)}`).join(" ");
    element("polyline", { class: "path", points, fill: "none", stroke: colour, "stroke-width": 1.5 }, svg);
    if (uav.plan && uav.plan.path.length > 1) {
      const plan = uav.plan.path.map(([x, y]) => `${px(x).toFixed(1)},${py(y).toFixed(1)}`).join(" ");
      element("polyline", { class: "plan", points: plan, fill: "none", stroke: colour,
                            "stroke-width": 1.5, "stroke-dasharray": "5,4" }, svg);
    }
    if (uav.pose) {
      const x = px(uav.pose.x), y = py(uav.pose.y);
      const g = element("g", { class: "uav", id: "uav-" + uav.robot, "data-x": uav.pose.x,
                               "data-y": uav.pose.y, "data-step": uav.pose.step,
                               transform: `translate(${x} ${y}) rotate(${-uav.pose.heading * 180 / Math.PI})` }, svg);
      element("path", { d: "M9,0L-6,5L-6,-5Z", fill: colour }, g);
    }
  });
}

function drawObjective(snapshot) {
  const svg = document.getElementById("objective-plot");
  svg.replaceChildren();
  const width = 420, height = 260, left = 60, right = 10, top = 20, bottom = 40;
  const series = snapshot.objective;
  const name = series.length ? series[series.length - 1].name : "objective";
  element("text", { x: left, y: 14, "font-size": 12 }, svg).textContent = name + " over steps";
  element("text", { x: width / 2, y: height - 6, "font-size": 12, "text-anchor": "middle" }, svg)
      .textContent = "step";
  const steps = Math.max(snapshot.mission.steps, 1);
  const values = series.map((point) => point.value).filter((v) => v !== null);
  const maxValue = values.length ? Math.max(...values) : 1;
  const minValue = values.length ? Math.min(0, ...values) : 0;
  const span = maxValue - minValue || 1;
  const px = (step) => left + (step / steps) * (width - left - right);
  const py = (v) => height - bottom - ((v - minValue) / span) * (height - top - bottom);
  element("rect", { x: left, y: top, width: width - left - right, height: height - top - bottom,
                    fill: "none", stroke: "#999" }, svg);
  element("text", { x: left - 4, y: py(maxValue) + 4, "font-size": 10, "text-anchor": "end" }, svg)
      .textContent = maxValue.toPrecision(3);
  element("text", { x: left - 4, y: py(minValue), "font-size": 10, "text-anchor": "end" }, svg)
      .textContent = minValue.toPrecision(3);
  element("text", { x: px(steps), y: height - bottom + 14, "font-size": 10, "text-anchor": "end" }, svg)
      .textContent = String(steps);
  const points = series.filter((p) => p.value !== null)
      .map((p) => `${px(p.step).toFixed(1)},${py(p.value).toFixed(1)}`).join(" ");
  element("polyline", { id: "objective-line", points, fill: "none", stroke: "#1f77b4",
                        "stroke-width": 1.5 }, svg);
}

// `rows`: arrays of cells, or { cells, id, data } to give a row an id and data-* attributes.
function fillTable(id, rows) {
  const body = document.querySelector(`#${id} tbody`);
  body.replaceChildren();
  for (const entry of rows) {
    const row = document.createElement("tr");
    const cells = Array.isArray(entry) ? entry : entry.cells;
    if (!Array.isArray(entry)) {
      row.id = entry.id;
      for (const [key, value] of Object.entries(entry.data)) row.dataset[key] = value;
    }
    for (const cell of cells) {
      const td = document.createElement("td");
      td.textContent = cell;
      row.appendChild(td);
    }
    body.appendChild(row);
  }
}

function draw(snapshot) {
  if (snapshot.type !== "snapshot") return;
  document.getElementById("title").textContent = "igmpc viewer: " + snapshot.mission.scenario;
  const step = document.getElementById("step");
  step.textContent = `step ${snapshot.step} of ${snapshot.mission.steps}`;
  step.dataset.step = snapshot.step;
  const last = snapshot.objective[snapshot.objective.length - 1];
  document.getElementById("objective-now").textContent =
      last ? `${last.name} = ${Number(last.value).toPrecision(4)}` : "";
  drawTopView(snapshot);
  drawObjective(snapshot);
  fillTable("health", snapshot.health.processes.map((p) => [
    p.robot === null ? p.role : `${p.role} ${p.robot}`, p.state, p.step, p.connected ? "yes" : "no",
    `${p.age_seconds.toFixed(1)} s ago`]));
  fillTable("uavs", snapshot.uavs.map((u) => ({
    id: "uav-row-" + u.robot,
    data: { fallbackSteps: u.fallback_steps, latePlans: u.late_plans, offPlanSteps: u.off_plan_steps },
    cells: [u.robot, u.pose ? u.pose.x.toFixed(1) : "-", u.pose ? u.pose.y.toFixed(1) : "-",
            u.commands, u.fallback_steps, u.plans, u.late_plans, u.off_plan_steps],
  })));
  drawViewerDrops(snapshot.health.viewer_drops);
}

// The viewer's own drops: none in a replay (no transport), else totals and each non-zero count.
function drawViewerDrops(drops) {
  const line = document.getElementById("viewer-drops");
  if (drops === null) {
    line.textContent = "samples dropped: - (a replay)";
    return;
  }
  line.dataset.total = drops.total;
  line.dataset.invalid = drops.invalid;
  line.dataset.foreignMission = drops.foreign_mission;
  const details = drops.counts.map((c) => `${c.topic} ${c.reason} ${c.count}`).join(", ");
  line.textContent = `samples dropped: ${drops.total} (of another mission ${drops.foreign_mission}, ` +
      `invalid ${drops.invalid})` + (details ? `: ${details}` : "");
}

function connect() {
  const status = document.getElementById("status");
  const socket = new WebSocket(`ws://${location.host}/ws`);
  socket.onopen = () => { status.textContent = "live"; };
  socket.onmessage = (event) => draw(JSON.parse(event.data));
  socket.onclose = () => {
    status.textContent = "disconnected; retrying";
    setTimeout(connect, 1000);
  };
}

fetch("/snapshot.json").then((response) => response.json()).then(draw).catch(() => {});
connect();
