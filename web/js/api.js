// The REST API (api/openapi.yaml). Errors come back as problem+json with a
// title and a detail that says how to fix it; ApiError carries both.

export class ApiError extends Error {
  // field: the request field the server refused, when it names one.
  constructor(status, title, detail, field = '') {
    super(detail ? `${title}: ${detail}` : title);
    this.status = status;
    this.title = title;
    this.detail = detail || '';
    this.field = field || '';
  }
}

// A server started with --token wants it for changes and streams: the page
// takes it once from ?token= (or a prompt after a 401) and keeps it for the tab.
export function accessToken() {
  const fromUrl = new URLSearchParams(location.search).get('token');
  if (fromUrl) sessionStorage.setItem('curio-token', fromUrl);
  return sessionStorage.getItem('curio-token') || '';
}

function authHeaders() {
  const t = accessToken();
  return t ? {Authorization: `Bearer ${t}`} : {};
}

async function problem(res) {
  let title = `${res.status} ${res.statusText}`, detail = '', field = '';
  try {
    const p = await res.json();
    title = p.title || title;
    detail = p.detail || '';
    field = p.field || '';
  } catch { /* not problem+json */ }
  if (res.status === 401) {
    const t = prompt('This Curio server needs its access token (curio-server --token):');
    if (t) sessionStorage.setItem('curio-token', t);
  }
  return new ApiError(res.status, title, detail, field);
}

// JSON in, JSON out; null for 204.
export async function api(path, {method = 'GET', json, body, type} = {}) {
  const headers = {...authHeaders()};
  if (json !== undefined) {
    headers['Content-Type'] = 'application/json';
    body = JSON.stringify(json);
  } else if (type) headers['Content-Type'] = type;
  let res;
  try {
    res = await fetch(path, {method, headers, body});
  } catch (e) {
    throw new ApiError(0, 'Server unreachable', `${method} ${path} failed (${e.message}); is curio-server running?`);
  }
  if (!res.ok) throw await problem(res);
  if (res.status === 204) return null;
  return res.json();
}

// Uploads a file as the raw request body with progress (fetch has none for uploads).
export function upload(path, file, method, onProgress) {
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open(method, path);
    for (const [k, v] of Object.entries(authHeaders())) xhr.setRequestHeader(k, v);
    xhr.setRequestHeader('Content-Type', file.type || 'application/octet-stream');
    xhr.upload.onprogress = e => e.lengthComputable && onProgress?.(e.loaded / e.total);
    xhr.onerror = () => reject(new ApiError(0, 'Upload failed', 'the connection broke; try again'));
    xhr.onload = () => {
      let body = null;
      try { body = JSON.parse(xhr.responseText); } catch { /* empty */ }
      if (xhr.status >= 200 && xhr.status < 300) resolve(body);
      else reject(new ApiError(xhr.status, body?.title || `HTTP ${xhr.status}`, body?.detail || '', body?.field));
    };
    xhr.send(file);
  });
}

export const health = () => api('/api/health');
export const planners = () => api('/api/planners');
export const sessionParameters = () => api('/api/session-parameters');
export const maps = () => api('/api/maps');
export const map = id => api(`/api/maps/${id}`);
export const sessions = () => api('/api/sessions');
export const session = id => api(`/api/sessions/${id}`);
export const createSession = params => api('/api/sessions', {method: 'POST', json: params});
export const control = (id, action) => api(`/api/sessions/${id}/${action}`, {method: 'POST'});
export const setPeriod = (id, periodMs) => api(`/api/sessions/${id}`, {method: 'PATCH', json: {period_ms: periodMs}});
export const cell = (id, col, row) => api(`/api/sessions/${id}/cells/${col}/${row}`);
export const comparison = mapId => api(`/api/maps/${mapId}/comparison`);
export const summary = id => api(`/api/sessions/${id}/results/summary.json`);
export const resultUrl = (id, file) => `/api/sessions/${id}/results/${file}`;
// Experiments: the paper's experiment as a server resource.
export const experimentParameters = () => api('/api/experiment-parameters');
export const experiments = () => api('/api/experiments');
export const experiment = id => api(`/api/experiments/${id}`);
export const createExperiment = spec => api('/api/experiments', {method: 'POST', json: spec});
export const experimentAction = (id, action) => api(`/api/experiments/${id}/${action}`, {method: 'POST'});
export const deleteExperiment = id => api(`/api/experiments/${id}`, {method: 'DELETE'});
export const experimentJobs = id => api(`/api/experiments/${id}/jobs`);
