/* Helpers shared by the pages: DOM building with textContent only (no HTML from data), JSON requests. */
'use strict';

function el(tag, attrs, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === null || v === undefined || v === false) continue;
    if (k === 'class') node.className = v;
    else if (k === 'text') node.textContent = v;
    else if (k.startsWith('data-')) node.setAttribute(k, v);
    else node[k] = v;
  }
  for (const c of children) {
    if (c === null || c === undefined) continue;
    node.appendChild(typeof c === 'string' || typeof c === 'number' ? document.createTextNode(String(c)) : c);
  }
  return node;
}

function clear(node) { while (node.firstChild) node.removeChild(node.firstChild); return node; }

async function api(method, path, body) {
  const opts = {method, headers: {}};
  if (body !== undefined) {
    opts.headers['Content-Type'] = 'application/json';
    opts.body = JSON.stringify(body);
  }
  let resp;
  try {
    resp = await fetch(path, opts);
  } catch (e) {
    return {ok: false, error: 'the web server does not answer (' + e.message + ')'};
  }
  let data;
  try { data = await resp.json(); } catch (e) { data = {ok: false, error: 'HTTP ' + resp.status}; }
  if (!resp.ok && data && data.ok === undefined) data.ok = false;
  return data;
}

function fmtNum(v) {
  if (typeof v !== 'number') return String(v);
  return Math.abs(v) >= 1000 || Number.isInteger(v) ? String(v) : v.toPrecision(4).replace(/\.?0+$/, '');
}

function paramText(p) {
  const value = p.has_numeric ? fmtNum(p.numeric_value) : p.value;
  const unit = p.unit && p.unit !== '1' ? ' ' + p.unit : '';
  return p.name + ' = ' + value + unit;
}

function paramList(params) {
  const ul = el('ul', {class: 'plist'});
  for (const p of params || []) {
    ul.appendChild(el('li', {title: p.source ? 'source: ' + p.source : ''}, paramText(p)));
  }
  return ul;
}
