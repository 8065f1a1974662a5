// The operator's console page: draws each status /events sends (docs/console.md) and posts the
// operator's Stop and E-stop with the run's token, which it reads from its own URL (?token=).
'use strict';

const AXES = ['x', 'y', 'z', 'roll', 'pitch', 'yaw'];
const LINEAR_AXES = new Set(['x', 'y', 'z']);
const HISTORY_S = 30;  // the strip charts' span, run seconds
const CLASS_COLOURS = {f: '--flat', b: '--beneath', a: '--above', g: '--ground', n: '--none'};
const token = new URLSearchParams(location.search).get('token') || '';
const poseHistory = [];  // {t, commanded, encoder}, oldest first, the last HISTORY_S only

const $ = (id) => document.getElementById(id);
// The stylesheet's colours, read once: a scan draws hundreds of points 20 times a second.
const colours = {};
const colour = (name) => (colours[name] ??=
    getComputedStyle(document.documentElement).getPropertyValue(name).trim());
const fixed = (value, digits) => (value === null || value === undefined ? '-' : value.toFixed(digits));

// Axis values as people read them: metres to the millimetre, angles in degrees.
function axisText(axis, value) {
  return LINEAR_AXES.has(axis) ? value.toFixed(3) + ' m' : (value * 180 / Math.PI).toFixed(2) + ' deg';
}

function buildPoseRows() {
  const rows = $('pose-rows');
  for (const axis of AXES) {
    const row = document.createElement('tr');
    row.innerHTML = `<th>${axis}</th><td id="pose-commanded-${axis}">-</td>` +
        `<td id="pose-encoder-${axis}">-</td>` +
        `<td class="chart"><canvas id="strip-${axis}" width="520" height="56"></canvas></td>`;
    rows.appendChild(row);
  }
}

function formatDuration(seconds) {
  if (seconds === null || seconds === undefined) return '-';
  const s = Math.round(seconds);
  return s >= 60 ? `${Math.floor(s / 60)} min ${s % 60} s` : `${s} s`;
}

function renderRun(status) {
  $('run-name').textContent = status.run;
  $('run-state').textContent = status.state;
  $('run-time').textContent = 't = ' + (status.t === null ? '-' : status.t.toFixed(3) + ' s');
  $('run-progress').value = status.progress === null ? 0 : status.progress;
  $('run-progress-text').textContent =
      status.progress === null ? '-' : (100 * status.progress).toFixed(1) + ' %';
  $('run-eta').textContent = 'ETA ' + formatDuration(status.eta_s);
  // A campaign can be stopped between its runs too, until its last one ends.
  const over = status.campaign ? status.campaign.ended
                               : status.state !== 'running' && status.state !== 'starting';
  $('stop-button').disabled = over || !token;
  $('estop-button').disabled = over || !token;
}

function renderPose(status) {
  if (!status.pose) return;
  for (const axis of AXES) {
    $('pose-commanded-' + axis).textContent = axisText(axis, status.pose.commanded[axis]);
    $('pose-encoder-' + axis).textContent = axisText(axis, status.pose.encoder[axis]);
  }
  const last = poseHistory[poseHistory.length - 1];
  if (last && status.t < last.t) poseHistory.length = 0;  // a new run on the same console
  if (!last || status.t > last.t)
    poseHistory.push({t: status.t, commanded: status.pose.commanded, encoder: status.pose.encoder});
  while (poseHistory.length && poseHistory[0].t < status.t - HISTORY_S) poseHistory.shift();
  for (const axis of AXES) drawStrip($('strip-' + axis), axis, status.t);
}

function drawStrip(canvas, axis, now) {
  const g = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height;
  g.clearRect(0, 0, w, h);
  if (poseHistory.length < 2) return;
  let lo = Infinity, hi = -Infinity;
  for (const p of poseHistory) {
    lo = Math.min(lo, p.commanded[axis], p.encoder[axis]);
    hi = Math.max(hi, p.commanded[axis], p.encoder[axis]);
  }
  const pad = Math.max((hi - lo) * 0.1, LINEAR_AXES.has(axis) ? 0.005 : 0.002);
  lo -= pad, hi += pad;
  const x = (t) => w * (1 - (now - t) / HISTORY_S);
  const y = (v) => h - ((v - lo) / (hi - lo)) * h;
  for (const [key, name] of [['commanded', '--commanded'], ['encoder', '--encoder']]) {
    g.strokeStyle = colour(name);
    g.lineWidth = key === 'commanded' ? 2 : 1.2;
    g.beginPath();
    poseHistory.forEach((p, i) => (i ? g.lineTo : g.moveTo).call(g, x(p.t), y(p[key][axis])));
    g.stroke();
  }
  g.fillStyle = '#666';
  g.font = '10px sans-serif';
  g.fillText(axisText(axis, hi), 2, 10);
  g.fillText(axisText(axis, lo), 2, h - 2);
}

function scanCounts(scan) {
  const counts = {f: 0, b: 0, a: 0, g: 0, n: 0};
  for (const c of scan.classes) counts[c] += 1;
  return counts;
}

function renderScan(scan) {
  if (!scan) return;
  const counts = scanCounts(scan);
  const beams = scan.classes.length;
  $('scan-summary').textContent =
      `scan at t = ${scan.t.toFixed(3)} s: ${beams} beams, ${beams - counts.n} returns, ` +
      `${counts.n} no return, ${counts.a} above the ground line; beneath the aircraft: ` +
      (scan.flat ? 'flat (safe to land)' : 'not flat (' + scan.why + ')');
  $('scan-summary').className = scan.flat ? 'flat' : 'not-flat';
  drawPolar($('scan-polar'), scan);
  drawRigFrame($('scan-rig'), scan);
}

function drawPolar(canvas, scan) {
  const g = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height;
  g.clearRect(0, 0, w, h);
  let rim = 1;
  for (const r of scan.ranges_m) if (r) rim = Math.max(rim, r);
  rim = Math.ceil(rim);
  const cx = w / 2, cy = h - 10, scale = Math.min(w / 2 - 10, h - 20) / rim;
  g.strokeStyle = '#e4e4e4';
  for (let r = 1; r <= rim; ++r) {
    g.beginPath();
    g.arc(cx, cy, r * scale, Math.PI, 2 * Math.PI);
    g.stroke();
  }
  scan.ranges_m.forEach((r, i) => {
    const a = (scan.start_deg + i * scan.res_deg) * Math.PI / 180;
    const c = scan.classes[i];
    g.fillStyle = colour(CLASS_COLOURS[c]);
    if (c === 'n') {
      const px = cx + rim * scale * Math.cos(a), py = cy - rim * scale * Math.sin(a);
      g.fillRect(px - 1.5, py - 1.5, 3, 3);
    } else {
      g.fillRect(cx + r * scale * Math.cos(a) - 1.5, cy - r * scale * Math.sin(a) - 1.5, 3, 3);
    }
  });
  g.fillStyle = '#333';
  g.fillText(`${rim} m`, cx + rim * scale - 24, cy);
}

function drawRigFrame(canvas, scan) {
  const g = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height;
  g.clearRect(0, 0, w, h);
  let span = 2 * scan.half_width_m, lo = 0, hi = scan.sensor_height_m;
  scan.across_m.forEach((s, i) => {
    if (s === null) return;
    span = Math.max(span, Math.abs(s));
    lo = Math.min(lo, scan.height_m[i]);
    hi = Math.max(hi, scan.height_m[i]);
  });
  span = Math.min(span, 8);
  const scale = Math.min(w / (2 * span + 0.4), h / (hi - lo + 0.6));
  const x = (s) => w / 2 + s * scale;
  const y = (z) => h - 10 - (z - lo + 0.1) * scale;
  g.fillStyle = 'rgba(31, 157, 58, 0.08)';
  g.fillRect(x(-scan.half_width_m), 0, 2 * scan.half_width_m * scale, h);
  scan.across_m.forEach((s, i) => {
    if (s === null || Math.abs(s) > span) return;
    g.fillStyle = colour(CLASS_COLOURS[scan.classes[i]]);
    g.fillRect(x(s) - 1.5, y(scan.height_m[i]) - 1.5, 3, 3);
  });
  g.fillStyle = '#20262e';
  g.beginPath();
  g.moveTo(x(0), y(scan.sensor_height_m) + 6);
  g.lineTo(x(0) - 6, y(scan.sensor_height_m) - 4);
  g.lineTo(x(0) + 6, y(scan.sensor_height_m) - 4);
  g.fill();
  g.fillText(`sensor ${scan.sensor_height_m.toFixed(2)} m`, x(0) + 10, y(scan.sensor_height_m));
}

function renderPanels(status) {
  $('obscurant').textContent = status.obscurant
      ? `${status.obscurant.text} (since t = ${status.obscurant.since_t.toFixed(1)} s)`
      : 'none planned';
  const link = status.link;
  $('link-scans').textContent = link ? link.scans : '-';
  $('link-crc').textContent = link ? link.crc_failures : '-';
  $('link-dropped').textContent = link ? link.dropped_scans : '-';
  $('link-garbage').textContent = link ? link.garbage_bytes : '-';
  $('frames-dropped').textContent = status.frames_dropped;
  const list = $('events');
  list.replaceChildren(...status.events.map((e) => {
    const item = document.createElement('li');
    const t = document.createElement('span');
    t.className = 't';
    t.textContent = fixed(e.t, 2) + ' s';
    item.append(t, e.text);
    return item;
  }));
}

function link(href, text) {
  const a = document.createElement('a');
  a.href = href;
  a.textContent = text;
  return a;
}

let campaignShown = '';  // the campaign as last drawn: its table is rebuilt only when it changes

function renderCampaign(campaign) {
  $('campaign').hidden = !campaign;
  if (!campaign) return;
  const key = JSON.stringify(campaign);
  if (key === campaignShown) return;
  campaignShown = key;
  $('campaign-name').textContent = campaign.name;
  const done = campaign.runs.filter((r) => r.status !== 'pending' && r.status !== 'running');
  $('campaign-state').textContent = (campaign.ended ? 'ended, ' : '') +
      `${done.length} of ${campaign.runs.length} runs done`;
  $('campaign-page').replaceChildren(
      ...(campaign.page ? [link(campaign.page, 'the campaign\'s page')] : []));
  $('campaign-rows').replaceChildren(...campaign.runs.map((run) => {
    const row = document.createElement('tr');
    row.className = 'run-' + run.status;
    const cells = [run.name,
                   Object.entries(run.swept).map(([k, v]) => `${k}=${v}`).join(', '),
                   run.seed === null ? '-' : String(run.seed), run.status];
    for (const text of cells) {
      const cell = document.createElement('td');
      cell.textContent = text;
      row.appendChild(cell);
    }
    const report = document.createElement('td');
    if (run.report) report.appendChild(link(run.report, 'report'));
    row.appendChild(report);
    return row;
  }));
}

async function control(path, question) {
  if (!window.confirm(question)) return;
  const message = $('control-message');
  try {
    const res = await fetch(path, {method: 'POST', headers: {'X-Sistr-Token': token}});
    const body = await res.json().catch(() => ({}));
    message.textContent = res.status === 202 ? `${body.accepted}: accepted`
                                             : `${path} answered ${res.status}: ${body.error || ''}`;
  } catch (error) {
    message.textContent = `${path} failed: ${error}`;
  }
}

function connect() {
  const source = new EventSource('/events');
  source.onopen = () => {
    $('connection').textContent = 'live';
    $('connection').className = 'connection live';
  };
  source.onmessage = (event) => {
    const status = JSON.parse(event.data);
    renderRun(status);
    renderPose(status);
    renderScan(status.scan);
    renderPanels(status);
    renderCampaign(status.campaign);
  };
  source.onerror = () => {
    $('connection').textContent = 'not connected (the run may have ended)';
    $('connection').className = 'connection';
  };
}

buildPoseRows();
$('stop-button').addEventListener('click', () => control('/stop',
    'Stop the run? The rig is brought to a controlled stop and the data kept.'));
$('estop-button').addEventListener('click', () => control('/estop',
    'EMERGENCY STOP the drives? They halt at once; the e-stop must be released at the rig.'));
if (!token) $('control-message').textContent =
    'no ?token= in this page\'s address: open the console line sistr printed to use the controls';
connect();
