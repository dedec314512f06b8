// The start page: upload a map (drag and drop or a file picker) with its
// optional ground-truth labels, watch its words being extracted, and browse
// the stored maps by thumbnail.

import * as API from '../api.js';
import {h, fill, bytes, alertError} from '../dom.js';

const ACCEPT = 'image/png,image/jpeg,image/tiff,.png,.jpg,.jpeg,.tif,.tiff';

export function mountMaps(main) {
  let timer = 0, alive = true;
  const list = h('div', {class: 'map-grid', 'aria-live': 'polite'});
  fill(main,
    h('h1', {}, 'Maps'),
    h('p', {class: 'lede'}, 'Upload an aerial, satellite or underwater map, then let a curious robot explore it.'),
    uploadPanel(() => refresh()),
    h('h2', {}, 'Stored maps'),
    list);

  async function refresh() {
    clearTimeout(timer);
    let maps;
    try {
      maps = (await API.maps()).maps;
    } catch (e) {
      fill(list, h('p', {class: 'muted'}, `Could not list the maps: ${e.message}`));
      if (alive) timer = setTimeout(refresh, 3000);
      return;
    }
    if (!alive) return;
    fill(list, maps.length ? maps.map(mapCard) : h('p', {class: 'muted'}, 'No maps yet: upload one above.'));
    if (maps.some(m => m.status === 'extracting')) timer = setTimeout(refresh, 700);
  }
  refresh();
  return () => { alive = false; clearTimeout(timer); };
}

function mapCard(m) {
  const status = m.status === 'ready'
    ? h('span', {class: 'badge ok'}, 'ready')
    : m.status === 'extracting'
      ? h('span', {}, h('label', {}, 'extracting words ', h('progress', {max: 1, value: m.progress || 0, 'aria-label': `extracting ${m.name}`}),
        ` ${Math.round((m.progress || 0) * 100)}%`))
      : h('span', {class: 'badge bad', title: m.error}, `failed: ${m.error}`);
  const thumb = m.status === 'ready'
    ? h('img', {src: `/api/maps/${m.id}/thumbnail`, alt: `Thumbnail of ${m.name}`, loading: 'lazy'})
    : h('div', {class: 'thumb-placeholder', 'aria-hidden': 'true'});
  return h('a', {class: 'map-card', href: `#/maps/${m.id}`, dataset: {mapId: m.id, status: m.status}},
    thumb,
    h('div', {class: 'map-card-body'},
      h('strong', {}, m.name),
      h('span', {class: 'muted'}, `${m.width}×${m.height} ${m.format}${m.has_labels ? ' · labelled' : ''}`),
      m.words ? h('span', {class: 'muted'}, `${m.words.toLocaleString()} words`) : null,
      status));
}

// A drop zone that is also a button (keyboard: Enter or Space opens the picker).
function dropZone(label, input, onFile) {
  const name = h('span', {class: 'file-name'}, 'no file chosen');
  const zone = h('div', {class: 'drop-zone', role: 'button', tabindex: 0, 'aria-label': `${label}: drop a file or press Enter to choose`,
    onclick: () => input.click(),
    onkeydown: e => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); input.click(); } },
    ondragover: e => { e.preventDefault(); zone.classList.add('over'); },
    ondragleave: () => zone.classList.remove('over'),
    ondrop: e => {
      e.preventDefault();
      zone.classList.remove('over');
      if (e.dataTransfer.files[0]) set(e.dataTransfer.files[0]);
    }},
  h('strong', {}, label), h('span', {class: 'muted'}, 'drop here or click to choose'), name);
  function set(file) {
    name.textContent = `${file.name} (${bytes(file.size)})`;
    onFile(file);
  }
  input.addEventListener('change', () => input.files[0] && set(input.files[0]));
  zone.reset = () => { name.textContent = 'no file chosen'; input.value = ''; };
  return zone;
}

function uploadPanel(onUploaded) {
  let mapFile = null, labelFile = null;
  const mapInput = h('input', {type: 'file', accept: ACCEPT, hidden: true, id: 'map-file', 'aria-label': 'Map image'});
  const labelInput = h('input', {type: 'file', accept: ACCEPT, hidden: true, id: 'label-file', 'aria-label': 'Ground-truth labels'});
  const name = h('input', {type: 'text', id: 'map-name', maxlength: 200, required: true, placeholder: 'e.g. reef-survey-3'});
  const progress = h('progress', {max: 1, value: 0, hidden: true, 'aria-label': 'upload progress'});
  const message = h('span', {class: 'muted', role: 'status'});
  const button = h('button', {type: 'submit', class: 'primary', disabled: true}, 'Upload');
  const mapZone = dropZone('Map image (PNG, JPEG, TIFF)', mapInput, f => {
    mapFile = f;
    if (!name.value) name.value = f.name.replace(/\.[^.]+$/, '');
    button.disabled = false;
  });
  const labelZone = dropZone('Ground-truth labels (optional, same size)', labelInput, f => { labelFile = f; });
  const form = h('form', {class: 'panel upload', onsubmit: async e => {
    e.preventDefault();
    if (!mapFile) return;
    button.disabled = true;
    progress.hidden = false;
    try {
      message.textContent = `uploading ${mapFile.name}…`;
      const map = await API.upload(`/api/maps?name=${encodeURIComponent(name.value || mapFile.name)}`, mapFile, 'POST',
        f => { progress.value = f; });
      if (labelFile) {
        message.textContent = 'uploading labels…';
        progress.value = 0;
        await API.upload(`/api/maps/${map.id}/labels`, labelFile, 'PUT', f => { progress.value = f; });
      }
      message.textContent = `${map.name} uploaded: extracting its words (progress below)`;
      mapFile = labelFile = null;
      mapZone.reset();
      labelZone.reset();
      name.value = '';
      onUploaded();
    } catch (err) {
      message.textContent = '';
      alertError(err.title || 'Upload failed', err.detail || err.message);
      button.disabled = false;
    } finally {
      progress.hidden = true;
    }
  }},
  h('div', {class: 'drop-row'}, mapZone, labelZone),
  mapInput, labelInput,
  h('div', {class: 'form-row'},
    h('label', {for: 'map-name'}, 'Name'), name, button, progress, message));
  return form;
}
