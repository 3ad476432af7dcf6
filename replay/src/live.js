// The live teach pendant: the robot of the replay page (scene.js), driven over the runner's
// WebSocket (protocol: docs/live.md). Hold-to-run: while a jog button or key is held the page
// sends the jog every 40 ms (the runner stops a jog 100 ms after the last one); a release sends
// stop; a move or an experiment runs while the page sends its heartbeat every 40 ms.
//
// Programs: "Save program" asks the runner for the recorded positions as a .LS text
// (save_program; the reply fills the text box and offers it as a download, and the runner saves
// it into its programs folder when asked); "Play" sends the box's text (play_program), which the
// runner reads, plans and plays after a move to its start; the line running is shown.
//
// window.live exposes the state to tests: last (the last state message), role, errors, acks,
// program (the last save_program reply), played (the last play_program ack), linesShown (the
// program lines shown since), and marks: {keyDown, sent, firstTorque, firstMotion} in performance.now() ms for the
// key-to-screen latency (sent: the jog handed to the WebSocket).

import uPlot from "uplot";
import uPlotCss from "uplot/dist/uPlot.min.css";
import { AXES, COLORS, buildRobot, makeScene, parseUrdf, poseRobot } from "./scene.js";

const JOG_PERIOD = 40; // ms: within the runner's 100 ms heartbeat timeout
const HISTORY = 10; // s of plots
const CARTESIAN = ["X", "Y", "Z", "W", "P", "R"];

const $ = (id) => document.getElementById(id);

class Pendant {
  constructor(urdfText) {
    this.robot = buildRobot(parseUrdf(urdfText));
    const view = $("view");
    try {
      this.view = makeScene(view, this.robot);
    } catch (e) {
      // No WebGL here (a browser or machine without it): the pendant works without its 3D
      // view, and says so instead of leaving a blank pane.
      this.view = null;
      view.textContent = `No 3D view: this browser could not start WebGL (${e.message}). ` +
        "Jogging, readouts and plots work without it.";
      view.style.padding = "1em";
    }
    window.addEventListener("resize", () => this.view && this.view.resize());
    if (this.view) this.view.resize();
    this.role = null;
    this.last = null;
    this.errors = [];
    this.acks = 0;
    this.states = 0;
    this.held = null;
    this.marks = [];
    this.peakHold = [0, 0, 0, 0, 0, 0];
    this.history = { t: [], drive: [], load: [], current: [], speed: [] };
    this.buildControls();
    this.buildPlots();
    this.connect();
    // A frame only when the pose or the view changed: a slow (software) renderer must not
    // starve the heartbeat, which shares this thread (a starved page loses its jog: safe).
    this.dirty = true;
    if (this.view) this.view.controls.addEventListener("change", () => (this.dirty = true));
    const tick = () => {
      if (this.dirty && this.view) {
        this.dirty = false;
        this.view.renderer.render(this.view.scene, this.view.camera);
      }
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
    setInterval(() => this.pulse(), JOG_PERIOD);
    setInterval(() => this.redrawPlots(), 100);
  }

  connect() {
    this.ws = new WebSocket(`ws://${location.host}/ws`);
    this.ws.onmessage = (e) => this.receive(JSON.parse(e.data));
    this.ws.onclose = () => {
      $("role").textContent = "disconnected from the runner: reload the page when it runs again";
      $("role").className = "viewer";
    };
  }

  send(message) {
    if (this.ws.readyState === WebSocket.OPEN) this.ws.send(JSON.stringify(message));
  }

  receive(m) {
    if (m.type === "hello") {
      this.role = m.role;
      this.hello = m;
      $("role").textContent = m.message;
      $("role").className = m.role;
    } else if (m.type === "ack") {
      this.acks++;
      if (m.of === "play_program") this.playedProgram(m.program);
    } else if (m.type === "program") {
      this.savedProgram(m);
    } else if (m.type === "error") {
      this.errors.push(m);
      $("status").textContent = "refused: " + m.message;
      if (m.of === "play_program" || m.of === "save_program") $("programInfo").textContent = "refused: " + m.message;
      if (m.of === "save_program" && / exists: /.test(m.message) && this.lastSave &&
          window.confirm(`${m.message}\n\nReplace it?`)) {
        this.send({ ...this.lastSave, overwrite: true });
      }
    } else if (m.type === "state") {
      this.states++;
      this.state(m);
      this.pulse();
    }
  }

  state(m) {
    const prev = this.last;
    this.last = m;
    if (!prev || m.joints.some((d, i) => d !== prev.joints[i])) {
      poseRobot(
        this.robot,
        m.joints.map((d) => (d * Math.PI) / 180),
      );
      this.dirty = true;
    }
    // Key-to-screen: the first state after a key press whose joints moved.
    for (const mark of this.marks) {
      if (mark.firstMotion === undefined && prev && m.joints.some((d, i) => d !== prev.joints[i])) {
        mark.firstMotion = performance.now();
      }
      if (mark.firstTorque === undefined && prev && m.driveTorque.some((d, i) => d !== prev.driveTorque[i])) {
        mark.firstTorque = performance.now();
      }
    }
    this.showProgramLine(m);
    const s = $("status");
    s.textContent = m.status;
    s.className = m.stopped && m.stopped !== "done" && m.stopped !== "released" ? "stopped" : "";
    $("jointRow").innerHTML = m.joints.map((d, i) => `<td>J${i + 1} ${d.toFixed(3)}&deg;</td>`).join("");
    const t = m.tcp;
    $("tcpRow").innerHTML =
      ["x", "y", "z"].map((k) => `<td>${k.toUpperCase()} ${t[k].toFixed(2)} mm</td>`).join("") +
      ["w", "p", "r"].map((k) => `<td>${k.toUpperCase()} ${t[k].toFixed(3)}&deg;</td>`).join("");
    m.driveTorque.forEach((v, i) => (this.peakHold[i] = Math.max(this.peakHold[i], Math.abs(v))));
    $("bars").innerHTML = m.driveTorque
      .map(
        (v, i) =>
          `<span style="color:${COLORS[i]}">J${i + 1} ${((100 * Math.abs(v)) / m.peakTorque[i]).toFixed(1)} % ` +
          `(hold ${((100 * this.peakHold[i]) / m.peakTorque[i]).toFixed(1)} %)</span>`,
      )
      .join("");
    const h = this.history;
    h.t.push(m.t);
    h.drive.push(m.driveTorque);
    h.load.push(m.loadTorque);
    h.current.push(m.current);
    h.speed.push(m.motorSpeed);
    while (h.t.length && h.t[0] < m.t - HISTORY) for (const k of Object.keys(h)) h[k].shift();
    const r = m.runner;
    $("figures").textContent =
      `real-time factor ${r.rtf.toFixed(4)}   speed ${m.speed}x   ${r.fifo ? "SCHED_FIFO" : "normal priority"}` +
      `${m.recording ? "   recording (--record)" : ""}\n` +
      `compute   p50 ${r.computeP50} us  p99 ${r.computeP99} us  max ${r.computeMax.toFixed(0)} us\n` +
      `lateness  p50 ${r.lateP50} us  p99 ${r.lateP99} us  max ${r.lateMax.toFixed(0)} us\n` +
      `overruns ${r.overruns}   resyncs ${r.resyncs}   steps ${r.steps}   loop CPU ${(100 * r.cpuShare).toFixed(1)} %\n` +
      `command to drive torque  p50 ${r.commandP50} us  p95 ${r.commandP95} us  max ${r.commandMax.toFixed(0)} us` +
      `  (${r.commands} commands)`;
  }

  frame() {
    return document.querySelector("input[name=frame]:checked").value;
  }

  // The save_program reply: the text in the box, a download link.
  savedProgram(m) {
    this.program = m;
    $("programText").value = m.text;
    const a = $("download");
    if (a.href) URL.revokeObjectURL(a.href);
    a.href = URL.createObjectURL(new Blob([m.text], { type: "text/plain" }));
    a.download = `${m.name}.ls`;
    a.textContent = `download ${m.name}.ls`;
    a.style.display = "";
    $("programInfo").textContent = m.file ? `saved to ${m.file}` : "not saved to a file (the box has the text)";
  }

  // The play_program ack: what the runner read, planned and plays.
  playedProgram(p) {
    this.played = p;
    this.linesShown = [];
    this.programLines = {};
    for (const line of $("programText").value.split("\n")) {
      const n = /^\s*(\d+):(.*)$/.exec(line);
      if (n) this.programLines[n[1]] = n[2].trim();
    }
    const warnings = p.warnings.length ? "\n" + p.warnings.join("\n") : "";
    this.programHead = `${p.name}: ${p.duration.toFixed(2)} s from its start${warnings}`;
    $("programInfo").textContent = this.programHead;
  }

  // The line running (programLine of the state), under the program's summary.
  showProgramLine(m) {
    if (!this.played) return;
    const info = $("programInfo");
    if (m.programLine === this.shownLine) return;
    this.shownLine = m.programLine;
    info.textContent = this.programHead;
    if (m.programLine !== null) {
      const span = document.createElement("div");
      span.id = "programLine";
      span.textContent = `line ${m.programLine}: ${this.programLines[m.programLine] || ""}`;
      info.appendChild(span);
      this.linesShown.push(span.textContent);
    }
  }

  // Every 40 ms: the held jog again, or the heartbeat of a move. Called by a timer and on
  // every state message: a browser may throttle the timers of a page it deems hidden.
  pulse() {
    if (this.role !== "operator") return;
    const now = performance.now();
    if (now - (this.lastPulse || 0) < JOG_PERIOD - 5) return;
    this.lastPulse = now;
    if (this.held) this.send({ type: "jog", frame: this.held.frame, axis: this.held.axis, dir: this.held.dir });
    else if (this.last && this.last.moving) this.send({ type: "heartbeat" });
  }

  press(axis, dir) {
    if (this.held && this.held.axis === axis && this.held.dir === dir) return;
    this.held = { frame: this.frame(), axis, dir };
    this.lastPulse = performance.now();
    const mark = { keyDown: performance.now(), axis, dir };
    this.marks.push(mark);
    this.send({ type: "jog", frame: this.held.frame, axis, dir });
    mark.sent = performance.now();
    this.highlight();
  }

  release() {
    if (!this.held) return;
    this.held = null;
    this.send({ type: "stop" });
    this.highlight();
  }

  highlight() {
    for (const b of document.querySelectorAll("button.jog")) {
      const held = this.held && Number(b.dataset.axis) === this.held.axis && Number(b.dataset.dir) === this.held.dir;
      b.classList.toggle("held", !!held);
    }
  }

  buildControls() {
    const jogs = $("jogs");
    const label = (axis) => (this.frame() === "joint" ? `J${axis}` : CARTESIAN[axis - 1]);
    const draw = () => {
      jogs.innerHTML = "";
      for (const axis of AXES) {
        const row = document.createElement("div");
        for (const dir of [-1, 1]) {
          const b = document.createElement("button");
          b.className = "jog";
          b.id = `jog${axis}${dir > 0 ? "p" : "m"}`;
          b.dataset.axis = axis;
          b.dataset.dir = dir;
          b.textContent = `${label(axis)}${dir > 0 ? "+" : "-"}`;
          b.addEventListener("pointerdown", (e) => {
            b.setPointerCapture(e.pointerId);
            this.press(axis, dir);
          });
          for (const ev of ["pointerup", "pointercancel", "lostpointercapture"]) b.addEventListener(ev, () => this.release());
          row.appendChild(b);
        }
        jogs.appendChild(row);
      }
    };
    draw();
    for (const r of document.querySelectorAll("input[name=frame]")) r.addEventListener("change", draw);
    window.addEventListener("keydown", (e) => {
      const axis = Number(e.code.replace("Digit", ""));
      if (e.code.startsWith("Digit") && axis >= 1 && axis <= 6) {
        e.preventDefault();
        this.press(axis, e.shiftKey ? -1 : 1);
      }
    });
    window.addEventListener("keyup", (e) => {
      if (e.code.startsWith("Digit")) this.release();
    });
    window.addEventListener("blur", () => this.release());
    const override = $("override");
    override.addEventListener("input", () => {
      $("overrideText").textContent = `${override.value} %`;
      this.send({ type: "override", percent: Number(override.value) });
    });
    const options = (select, from, to, prefix) => {
      for (let k = from; k <= to; k++) {
        const o = document.createElement("option");
        o.value = String(k);
        o.textContent = prefix + k;
        select.appendChild(o);
      }
    };
    options($("pIndex"), 1, 10, "");
    options($("experiment"), 1, 11, "");
    options($("plotAxis"), 1, 6, "J");
    $("plotAxis").addEventListener("change", () => this.redrawPlots());
    $("record").addEventListener("click", () => this.send({ type: "record", index: Number($("pIndex").value) }));
    $("moveTo").addEventListener("click", () => this.send({ type: "move_to", index: Number($("pIndex").value) }));
    $("run").addEventListener("click", () => this.send({ type: "experiment", number: Number($("experiment").value) }));
    $("stop").addEventListener("click", () => this.send({ type: "stop" }));
    const unit = () => ($("progUnit").textContent = $("progMotion").value === "L" ? "mm/sec" : "%");
    $("progMotion").addEventListener("change", unit);
    $("saveProgram").addEventListener("click", () => {
      const t = $("progTermination").value;
      this.lastSave = {
        type: "save_program",
        name: $("progName").value,
        motion: $("progMotion").value,
        speed: Number($("progSpeed").value),
        termination: t === "FINE" ? t : `CNT${Number($("progCnt").value)}`,
        file: $("progFile").checked,
      };
      this.send(this.lastSave);
    });
    const load = (file) => file && file.text().then((text) => ($("programText").value = text));
    $("programOpen").addEventListener("change", (e) => load(e.target.files[0]));
    const box = $("programText");
    box.addEventListener("dragover", (e) => e.preventDefault());
    box.addEventListener("drop", (e) => {
      e.preventDefault();
      load(e.dataTransfer.files[0]);
    });
    $("playProgram").addEventListener("click", () => this.send({ type: "play_program", text: box.value }));
    $("payload").addEventListener("click", () =>
      this.send({
        type: "payload",
        mass: Number($("mass").value),
        com: ["comx", "comy", "comz"].map((id) => Number($(id).value) / 1000),
      }),
    );
  }

  buildPlots() {
    const style = document.createElement("style");
    style.textContent = uPlotCss;
    document.head.appendChild(style);
    const width = Math.max(300, $("side").clientWidth - 40);
    const make = (id, title, unit, series) =>
      new uPlot(
        {
          title,
          width,
          height: 150,
          scales: { x: { time: false } },
          axes: [{ label: "t (s)" }, { label: unit }],
          series: [{}, ...series],
        },
        [[], ...series.map(() => [])],
        $(id),
      );
    this.plots = {
      torque: make("plotTorque", "motor shaft torque", "N.m", [
        { label: "drive", stroke: "#1f77b4" },
        { label: "loading", stroke: "#ff7f0e" },
        { label: "+peak", stroke: "#d62728", dash: [4, 4] },
        { label: "-peak", stroke: "#d62728", dash: [4, 4] },
        { label: "peak hold", stroke: "#9467bd" },
      ]),
      current: make("plotCurrent", "motor current", "A", [{ label: "current", stroke: "#2ca02c" }]),
      speed: make("plotSpeed", "motor speed", "rad/s", [{ label: "speed", stroke: "#8c564b" }]),
    };
  }

  redrawPlots() {
    if (!this.last) return;
    const i = Number($("plotAxis").value) - 1;
    const h = this.history;
    const peak = this.last.peakTorque[i];
    this.plots.torque.setData([
      h.t,
      h.drive.map((v) => v[i]),
      h.load.map((v) => v[i]),
      h.t.map(() => peak),
      h.t.map(() => -peak),
      h.t.map(() => this.peakHold[i]),
    ]);
    this.plots.current.setData([h.t, h.current.map((v) => v[i])]);
    this.plots.speed.setData([h.t, h.speed.map((v) => v[i])]);
  }
}

async function start() {
  const urdf = await (await fetch("robot.urdf")).text();
  window.live = new Pendant(urdf);
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();
