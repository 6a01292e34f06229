/* The coverage page: Table 1 and the plots of an akg-coverage output directory. */
'use strict';

function fmtCell(v) {
  if (v === null || v === undefined) return '';
  if (typeof v === 'number') return fmtNum(v);
  return String(v);
}

function renderTable(t) {
  const head = el('tr', {}, ...t.columns.map((c) => el('th', {}, c)));
  const body = el('tbody', {}, ...t.rows.map((r) => el('tr', {}, ...r.map((v) => el('td', {}, fmtCell(v))))));
  const box = el('div', {class: 'table'}, el('table', {class: 'grid'}, el('thead', {}, head), body));
  if (t.truncated) box.appendChild(el('p', {class: 'hint'}, 'truncated'));
  return box;
}

async function loadCoverage() {
  const data = await api('GET', '/api/coverage');
  document.getElementById('cov-dir').textContent = data.dir || '(none)';
  const err = document.getElementById('cov-error');
  if (!data.ok) { err.hidden = false; err.textContent = data.error || 'no results'; }
  document.getElementById('cov-warnings').textContent = (data.warnings || []).join('; ');
  const t1 = document.getElementById('table1');
  if (data.table1) {
    clear(t1).appendChild(renderTable(data.table1));
    t1.appendChild(el('p', {class: 'hint'}, 'from ' + data.table1.source));
  }
  const plots = document.getElementById('plots');
  for (const name of data.plots || []) {
    plots.appendChild(el('figure', {}, el('img', {src: '/coverage/plots/' + encodeURIComponent(name), alt: name}),
      el('figcaption', {class: 'hint'}, name)));
  }
  const tables = document.getElementById('tables');
  for (const t of data.tables || []) {
    const box = el('details', {open: t.rows.length <= 20}, el('summary', {}, t.title + ' (' + t.rows.length + ' rows)'));
    box.appendChild(renderTable(t));
    tables.appendChild(box);
  }
}

document.addEventListener('DOMContentLoaded', loadCoverage);
