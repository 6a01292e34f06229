/* The recipe page: analyze (parse + resolve), run (ExecuteRecipe over the web server), live progress via SSE. */
'use strict';

const $ = (id) => document.getElementById(id);
const state = {recipes: [], run: null, robotView: null, answering: new Set()};

function showError(msg) {
  const box = $('error');
  if (!msg) { box.hidden = true; clear(box); return; }
  box.hidden = false;
  box.textContent = msg;
}

function busy(on) { $('busy').hidden = !on; }

/* ---- recipes ---------------------------------------------------------------------------- */
async function loadRecipes() {
  const data = await api('GET', '/api/recipes');
  state.recipes = data.recipes || [];
  const sel = $('recipe-select');
  for (const r of state.recipes) sel.appendChild(el('option', {value: r.name, text: r.title + ' (' + r.name + ')'}));
  sel.addEventListener('change', () => {
    const r = state.recipes.find((x) => x.name === sel.value);
    if (r) $('recipe-text').value = r.text;
  });
}

/* ---- analysis --------------------------------------------------------------------------- */
function matchText(res) {
  if (!res) return '';
  if (res.ok === false && res.error) return 'error: ' + res.error;
  const kind = res.match_kind || 'none';
  return kind === 'none' ? 'none' : kind + ' (' + fmtNum(res.score || 0) + ')';
}

function renderAnalysis(data) {
  const list = clear($('sentences'));
  const tbody = clear(document.querySelector('#verbs-table tbody'));
  if (!data.ok) {
    showError('Parse error: ' + (data.error || 'unknown'));
    return;
  }
  const verbs = new Map((data.verbs || []).map((v) => [v.index, v]));
  for (const s of data.sentences || []) {
    const li = el('li', {'data-step': s.step_index});
    for (const seg of s.segments) {
      if (seg.verb === null || seg.verb === undefined) { li.appendChild(document.createTextNode(seg.text)); continue; }
      const v = verbs.get(seg.verb);
      const res = v && v.resolution;
      const none = !res || res.ok === false || (res.match_kind || 'none') === 'none';
      li.appendChild(el('mark', {class: none ? 'verb verb-none' : 'verb',
        title: res ? (res.action_core || 'no action core') + ' / ' + matchText(res) : ''}, seg.text));
    }
    list.appendChild(li);
  }
  const unresolved = new Map();  // error -> verbs
  for (const v of data.verbs || []) {
    const r = v.resolution || {};
    const none = r.ok === false || (r.match_kind || 'none') === 'none';
    if (none) {
      const why = r.error || 'no action core matched';
      if (!unresolved.has(why)) unresolved.set(why, []);
      unresolved.get(why).push(v.lemma);
    }
    tbody.appendChild(el('tr', {class: none ? 'unresolved' : ''},
      el('td', {}, String((v.step_index || 0) + 1)),
      el('td', {}, v.surface + (v.particle ? ' ' + v.particle : '')),
      el('td', {}, v.lemma),
      el('td', {}, v.object || ''),
      el('td', {class: 'core'}, r.action_core || '-'),
      el('td', {}, r.action_group || '-'),
      el('td', {class: 'match', title: r.explanation || ''}, matchText(r),
        r.context_refused ? el('div', {class: 'hint'}, 'without the sentence as context: ' + r.context_refused) : null),
      el('td', {}, paramList(r.parameters)),
      el('td', {}, (r.prior_tasks || []).join(', '))));
  }
  if (unresolved.size) {
    showError([...unresolved.entries()].map(([why, vs]) => 'Not resolved by the AKG: ' + vs.join(', ') +
      ' (' + why + ')').join('\n'));
  }
  if (!(data.verbs || []).length) showError('No instruction verbs found in the text.');
  const ingr = (data.recipe && data.recipe.ingredients) || [];
  $('ingredients').textContent = ingr.length ? 'Ingredients: ' + ingr.join('; ') : '';
  renderPlanned(data.plan);
}

function renderPlanned(plan) {
  const table = $('plan-planned');
  const tbody = clear(table.querySelector('tbody'));
  const note = $('plan-note');
  if (!plan || !plan.ok) {
    table.hidden = true;
    note.textContent = plan ? 'No plan: ' + (plan.error || 'unknown') : 'No plan.';
    note.className = plan && plan.error && !/not available/.test(plan.error) ? 'error' : 'hint';
    return;
  }
  note.textContent = '';
  note.className = 'hint';
  for (const s of plan.sentences || []) {
    const ul = el('ul', {class: 'plist'});
    for (const a of s.actions || []) {
      const args = (a.args || []).map(paramText).join(', ');
      ul.appendChild(el('li', {class: a.primitive === 'human' ? 'human' : ''},
        el('code', {}, a.primitive), '(' + args + ')' + (a.akg_core ? ' · ' + a.akg_core : '')));
    }
    if (!(s.actions || []).length) ul.appendChild(el('li', {class: 'hint'}, 'no action'));
    tbody.appendChild(el('tr', {}, el('td', {}, s.text), el('td', {}, ul)));
  }
  table.hidden = false;
}

async function analyze() {
  showError('');
  busy(true);
  const data = await api('POST', '/api/analyze', {text: $('recipe-text').value});
  busy(false);
  renderAnalysis(data);
  return data;
}

async function resolveOne() {
  const out = clear($('verb-result'));
  const res = await api('POST', '/api/resolve', {verb: $('verb-input').value, object: $('verb-object').value});
  if (res.ok === false && res.error) { out.appendChild(el('span', {class: 'bad'}, res.error)); return; }
  const kind = res.match_kind || 'none';
  out.appendChild(el('span', {class: kind === 'none' ? 'bad' : 'ok'},
    (res.verb || '') + ' -> ' + (res.action_core || 'no action core') + (res.action_group ? ' / ' + res.action_group : '') +
    ' · ' + matchText(res) + ((res.parameters || []).length ? ' · ' + res.parameters.map(paramText).join(', ') : '') +
    (res.error ? ' · ' + res.error : '')));
}

/* ---- runs ------------------------------------------------------------------------------- */
async function run() {
  showError('');
  busy(true);
  const text = $('recipe-text').value;
  $('outcome-summary').textContent = 'starting…';
  $('outcome-summary').className = 'hint';
  $('outcome-steps').hidden = true;
  analyze();  // the verb table fills in while the robot starts
  const res = await api('POST', '/api/run', {text});
  busy(false);
  if (!res.ok && !res.run_id) showError('Run refused: ' + (res.error || 'unknown'));
}

async function cancelRun() {
  const res = await api('POST', '/api/cancel', {});
  if (!res.ok) showError('Cancel: ' + (res.error || 'failed'));
}

async function answerHelp(requestId, answer, card) {
  state.answering.add(requestId);
  for (const b of card.querySelectorAll('button')) b.disabled = true;
  const res = await api('POST', '/api/help', {request_id: requestId, answer});
  state.answering.delete(requestId);
  if (!res.accepted) {
    showError('Help answer refused: ' + (res.message || res.error || 'unknown'));
    for (const b of card.querySelectorAll('button')) b.disabled = false;
  }
}

function renderProgress(snap) {
  const p = snap.progress;
  if (!p) {
    $('progress-step').textContent = snap.accepted ? 'starting…' : 'not started';
    return;
  }
  const total = p.step_total || 0;
  const shown = Math.min(p.step_index + 1, Math.max(total, p.step_index + 1));
  $('progress-step').textContent = total ? 'step ' + shown + ' of ' + total : (p.state || 'starting') + '…';
  $('progress-state').textContent = p.state || '-';
  $('progress-primitive').textContent = p.primitive || '-';
  $('progress-params').textContent = (p.parameters || []).map(paramText).join(', ');
  $('progress-sentence').textContent = p.sentence || '';
  $('progress-message').textContent = p.message || p.detail || '';
  let frac = total ? (p.step_index + (snap.result ? 1 : 0.5)) / total : 0;
  if (snap.result && snap.result.success) frac = 1;
  $('progress-bar').style.width = Math.round(Math.min(1, frac) * 100) + '%';
  $('progress').dataset.state = p.state || '';
}

function renderPlan(snap) {
  const box = clear($('plan'));
  if (!(snap.plan || []).length) box.appendChild(el('p', {class: 'hint'}, snap.accepted ? 'starting…' : 'not run yet'));
  for (const g of snap.plan || []) {
    const tbody = el('tbody');
    for (const s of g.steps) {
      tbody.appendChild(el('tr', {class: 'outcome-' + (s.outcome || s.state || '')},
        el('td', {}, String(s.step_index + 1)), el('td', {}, el('code', {}, s.primitive || '?')),
        el('td', {}, paramList(s.parameters)), el('td', {}, s.outcome || s.state || ''),
        el('td', {}, s.detail || '')));
    }
    box.appendChild(el('div', {class: 'plan-sentence'}, el('p', {class: 'sentence'}, g.sentence || '(no sentence)'),
      el('table', {class: 'grid'}, el('thead', {}, el('tr', {}, el('th', {}, 'step'), el('th', {}, 'primitive'),
        el('th', {}, 'parameters'), el('th', {}, 'state'), el('th', {}, 'detail'))), tbody)));
  }
}

function renderHelp(snap) {
  const box = clear($('help-list'));
  if (!(snap.help || []).length) { box.appendChild(el('p', {class: 'hint'}, 'none')); return; }
  for (const h of snap.help) {
    const card = el('div', {class: 'help-card' + (h.pending ? ' pending' : ''), 'data-request-id': h.request_id},
      el('p', {class: 'question'}, h.question || h.sentence),
      el('p', {class: 'hint'}, 'step ' + (h.step_index + 1) + ' · verb "' + h.verb + '" · ' + (h.reason || '')));
    if (h.pending) {
      const row = el('div', {class: 'buttons'});
      for (const a of ['done', 'skip', 'abort']) {
        const b = el('button', {type: 'button', class: 'help-' + a, 'data-answer': a, text: a});
        b.disabled = state.answering.has(h.request_id);
        b.addEventListener('click', () => answerHelp(h.request_id, a, card));
        row.appendChild(b);
      }
      card.appendChild(row);
    } else {
      card.appendChild(el('p', {class: 'answered'}, h.answer ? 'answered: ' + h.answer : 'closed'));
    }
    box.appendChild(card);
  }
}

function renderOutcome(snap) {
  const r = snap.result;
  const summary = $('outcome-summary');
  const table = $('outcome-steps');
  const tbody = clear(table.querySelector('tbody'));
  $('bag-path').textContent = snap.bag_path || '-';
  if (!r && snap.final) {
    summary.textContent = 'outcome (from /bakebot/status): ' + snap.final.state +
      (snap.final.message ? ' - ' + snap.final.message : '');
    summary.className = snap.final.state === 'done' ? 'ok' : 'bad';
    table.hidden = true;
    return;
  }
  if (!r) {
    summary.textContent = snap.active ? 'running…' : 'no result yet';
    summary.className = 'hint';
    table.hidden = true;
    return;
  }
  summary.textContent = 'outcome: ' + r.outcome + (r.message ? ' - ' + r.message : '');
  summary.className = r.success ? 'ok' : 'bad';
  summary.dataset.outcome = r.outcome;
  for (const s of r.steps || []) {
    tbody.appendChild(el('tr', {class: 'outcome-' + s.outcome},
      el('td', {}, String(s.step_index + 1)), el('td', {}, s.sentence), el('td', {}, el('code', {}, s.primitive)),
      el('td', {class: 'outcome'}, s.outcome), el('td', {}, s.detail), el('td', {}, String(s.attempts))));
  }
  table.hidden = !(r.steps || []).length;
}

function renderRun(snap) {
  state.run = snap;
  const obs = $('observed');
  obs.hidden = !snap.observed;
  obs.textContent = snap.observed ? 'Watching recipe ' + snap.recipe_id + ', started outside this page ' +
    '(/recipe/text or another client): progress from /bakebot/status, help requests answerable here.' : '';
  $('btn-cancel').disabled = !snap.active;
  $('btn-run').disabled = !!snap.active;
  renderProgress(snap);
  renderPlan(snap);
  renderHelp(snap);
  renderOutcome(snap);
  const log = clear($('status-log'));
  for (const s of snap.statuses || []) {
    log.appendChild(el('li', {class: 'state-' + s.state},
      s.state + (s.primitive ? ' [' + s.primitive + ']' : '') + (s.message ? ': ' + s.message : '')));
  }
  const errs = (snap.errors || []).map((e) => e.state + ': ' + e.message);
  const box = $('run-errors');
  box.hidden = !errs.length;
  box.textContent = errs.join('\n');
  const ge = $('graph-errors');
  const other = (snap.graph_errors || []).map((e) => '/bakebot/status ' + e.state + ' (' + (e.recipe_id || '?') +
    '): ' + e.message);
  ge.hidden = !other.length;
  ge.textContent = other.length ? 'Other errors in the graph:\n' + other.join('\n') : '';
}

function renderGraph(g) {
  const box = clear($('graph-status'));
  for (const [name, up] of Object.entries(g.servers || {})) {
    box.appendChild(el('span', {class: up ? 'up' : 'down', title: up ? 'answers' : 'not available'}, name));
  }
  box.appendChild(el('span', {class: g.robot_description ? 'up' : 'down'}, '/robot_description'));
  const fresh = g.joint_states_age_s !== null && g.joint_states_age_s < 2;
  box.appendChild(el('span', {class: fresh ? 'up' : 'down'}, '/joint_states'));
  if (g.camera && !state.cameraOn) startCamera();
}

function startCamera() {
  /* the next frame is asked for once the previous one has loaded (at most 2 per second) */
  const cam = $('camera');
  state.cameraOn = true;
  cam.hidden = false;
  const next = () => setTimeout(() => { cam.src = '/api/camera.png?t=' + Date.now(); }, 500);
  cam.addEventListener('load', next);
  cam.addEventListener('error', () => setTimeout(next, 2000));
  cam.src = '/api/camera.png?t=' + Date.now();
}

/* ---- the robot, drawn from the link origins (FK of /robot_description at /joint_states) ----- */
function drawRobot(frame) {
  if (window.bakebotRobot3d) window.bakebotRobot3d.update(frame);   // the meshes (robot3d.js)
  if (!frame.segments.length) { if (frame.world) drawKitchen(frame.world); return; }
  const cv = $('robot-canvas');
  const ctx = cv.getContext('2d');
  ctx.clearRect(0, 0, cv.width, cv.height);
  const half = cv.width / 2;
  const az = -0.6;
  const el3 = 0.35;
  const views = [
    {x0: 0, title: 'perspective', proj: (p) => {
      const x = p[0] * Math.cos(az) - p[1] * Math.sin(az);
      const y = p[0] * Math.sin(az) + p[1] * Math.cos(az);
      return [y, p[2] * Math.cos(el3) - x * Math.sin(el3)];
    }},
    {x0: half, title: 'top (x forward, y left)', proj: (p) => [-p[1], p[0]]},
  ];
  for (const v of views) {
    const pts = frame.segments.flatMap((s) => [v.proj(s.a), v.proj(s.b)]);
    if (!pts.length) continue;
    const xs = pts.map((p) => p[0]);
    const ys = pts.map((p) => p[1]);
    const [minx, maxx, miny, maxy] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    const scale = Math.min((half - 30) / Math.max(maxx - minx, 0.3), (cv.height - 40) / Math.max(maxy - miny, 0.3));
    const cx = v.x0 + half / 2 - scale * (minx + maxx) / 2;
    const cy = cv.height / 2 + 10 + scale * (miny + maxy) / 2;
    const to = (p) => [cx + scale * p[0], cy - scale * p[1]];
    ctx.fillStyle = '#555';
    ctx.font = '12px sans-serif';
    ctx.fillText(v.title, v.x0 + 8, 16);
    ctx.lineWidth = 2;
    for (const s of frame.segments) {
      const side = s.child.startsWith('r_') ? '#c0392b' : s.child.startsWith('l_') ? '#2c6fbb' : '#444';
      ctx.strokeStyle = side;
      const a = to(v.proj(s.a));
      const b = to(v.proj(s.b));
      ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
    }
    for (const name of ['r_gripper_tool_frame', 'l_gripper_tool_frame']) {
      const p = frame.links[name];
      if (!p) continue;
      const q = to(v.proj(p));
      ctx.fillStyle = name[0] === 'r' ? '#c0392b' : '#2c6fbb';
      ctx.beginPath(); ctx.arc(q[0], q[1], 4, 0, 2 * Math.PI); ctx.fill();
    }
  }
  ctx.strokeStyle = '#ddd';
  ctx.beginPath(); ctx.moveTo(half, 0); ctx.lineTo(half, cv.height); ctx.stroke();
  const tool = frame.links.r_gripper_tool_frame;
  $('robot-info').textContent = (frame.robot || 'robot') + ': ' + frame.segments.length + ' links drawn from ' +
    frame.joint_count + ' joint positions' + (frame.stale ? ' (joint states stale)' : '') +
    (tool ? ' · right tool at (' + tool.map((x) => x.toFixed(3)).join(', ') + ') m' : '');
  cv.dataset.segments = String(frame.segments.length);
  if (frame.world) drawKitchen(frame.world);
}

function drawKitchen(w) {
  const objs = (w.objects || []).filter((o) => o.pose && o.pose.position);
  const cv = $('kitchen-canvas');
  const ctx = cv.getContext('2d');
  ctx.clearRect(0, 0, cv.width, cv.height);
  if (objs.length) {
    const xs = objs.map((o) => o.pose.position.x);
    const ys = objs.map((o) => o.pose.position.y);
    const [minx, maxx, miny, maxy] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    const scale = Math.min((cv.width - 80) / Math.max(maxy - miny, 0.5), (cv.height - 50) / Math.max(maxx - minx, 0.5));
    const to = (p) => [cv.width / 2 - scale * (p.y - (miny + maxy) / 2), cv.height / 2 - scale * (p.x - (minx + maxx) / 2)];
    ctx.font = '11px sans-serif';
    const order = objs.slice().sort((a, b) => to(a.pose.position)[0] - to(b.pose.position)[0]);
    order.forEach((o, i) => { o._label = i % 3; });
    for (const o of objs) {
      const [u, v] = to(o.pose.position);
      const r = o.kind === 'oven' ? 14 : o.kind === 'cookie_sheet' ? 10 : 7;
      ctx.fillStyle = o.kind === 'oven' ? '#8e2a2a' : o.kind === 'mixing_bowl' ? '#1f6feb' :
        o.kind === 'ingredient_bowl' ? (o.particle_count ? '#e6a100' : '#ccc') : '#777';
      ctx.beginPath(); ctx.arc(u, v, r, 0, 2 * Math.PI); ctx.fill();
      ctx.fillStyle = '#222';
      ctx.fillText(o.name, u - 10, v + [-r - 4, r + 12, r + 24][o._label]);  // staggered: neighbours do not overlap
    }
  }
  ctx.fillStyle = '#555';
  ctx.fillText('top view, world frame (x up, y left)', 6, 14);
  $('kitchen-info').textContent = 'sim time ' + fmtNum(w.sim_time_s || 0) + ' s · base at ' + (w.base_location || '?') +
    ' · oven ' + fmtNum(w.oven_temperature_c || 0) + ' degC (set ' + fmtNum(w.oven_setpoint_c || 0) + ' degC), door ' +
    fmtNum(w.oven_door_angle_rad || 0) + ' rad' + ((w.oven_contents || []).length ? ', holds ' + w.oven_contents.join(', ') : '') +
    (w.ok === false ? ' · error: ' + w.error : '');
  const table = $('kitchen-objects');
  const tbody = clear(table.querySelector('tbody'));
  for (const o of w.objects || []) {
    tbody.appendChild(el('tr', {}, el('td', {}, o.name), el('td', {}, o.kind), el('td', {}, o.holder),
      el('td', {}, (o.contents || []).join(', ')), el('td', {}, String(o.particle_count))));
  }
  table.hidden = !(w.objects || []).length;
}

/* ---- live events ------------------------------------------------------------------------ */
function connect() {
  const es = new EventSource('/api/events');
  es.addEventListener('run', (e) => renderRun(JSON.parse(e.data)));
  es.addEventListener('robot', (e) => drawRobot(JSON.parse(e.data)));
  es.addEventListener('graph', (e) => renderGraph(JSON.parse(e.data)));
  es.onerror = () => {
    const box = $('graph-status');
    box.dataset.connection = 'lost';
  };
  es.onopen = () => { $('graph-status').dataset.connection = 'open'; };
}

document.addEventListener('DOMContentLoaded', () => {
  $('btn-analyze').addEventListener('click', analyze);
  $('btn-run').addEventListener('click', run);
  $('btn-cancel').addEventListener('click', cancelRun);
  $('btn-resolve').addEventListener('click', resolveOne);
  loadRecipes();
  connect();
});
