// The page around the viewer (shell.html; the viewer itself is web_main.cpp): its console, the
// downloads P and S offer, a scene from a file or from ?scene=URL, and the reference check's verdict
// and heat map. window.phonglab is what a test drives (tests/web/).
Module.canvas = document.getElementById('canvas');

function phonglabLog(text, isError) {
  const line = document.createElement('div');
  line.textContent = text;
  if (isError) line.className = 'error';
  const console_ = document.getElementById('console');
  console_.appendChild(line);
  console_.scrollTop = console_.scrollHeight;
  (isError ? console.error : console.log)(text);
}
Module.print = (text) => phonglabLog(text, false);
Module.printErr = (text) => phonglabLog(text, true);

const phonglabDownloads = [];  // every download offered, oldest first: {name, bytes, type}

function phonglabOfferDownload(name, bytes, type) {
  phonglabDownloads.push({name: name, bytes: bytes, type: type});
  const url = URL.createObjectURL(new Blob([bytes], {type: type}));
  const link = document.createElement('a');
  link.href = url;
  link.download = name;
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60000);
}

function phonglabOpenSceneText(text, name) {
  return Module.ccall('phonglab_open_scene', 'number', ['string', 'string'], [text, name]) === 1;
}

// ?scene=URL (relative to the page: ?scene=scenes/four-lights.json) opens that scene at the start.
function phonglabOpenSceneUrl(url) {
  const name = url.split('/').pop() || url;
  return fetch(url)
      .then((response) => {
        if (!response.ok) throw new Error('HTTP ' + response.status);
        return response.text();
      })
      .then((text) => phonglabOpenSceneText(text, name))
      .catch((error) => {
        phonglabLog('cannot open ' + url + ': ' + error.message + ' (the scene on screen is kept)', true);
        return false;
      });
}

// The CPU reference of the frame on screen, matched against it (reference_check.h): the verdict and
// the heat map beside the canvas. wrongImage: the test hook that perturbs the GPU image first.
function phonglabCheck(wrongImage) {
  const verdict = document.getElementById('verdict');
  const result = Module.ccall('phonglab_check_reference', 'number', ['number'], [wrongImage ? 1 : 0]);
  const report = Module.ccall('phonglab_check_report', 'string', [], []);
  const pointer = Module.ccall('phonglab_heat_png', 'number', [], []);
  const size = Module.ccall('phonglab_heat_png_size', 'number', [], []);
  const heat = document.getElementById('heatmap');
  if (size > 0) {
    heat.src = URL.createObjectURL(new Blob([HEAPU8.slice(pointer, pointer + size)], {type: 'image/png'}));
    heat.title = Module.ccall('phonglab_heat_legend', 'string', [], []);
    heat.hidden = false;
  }
  verdict.textContent = (result === 1 ? 'MATCH' : 'NO MATCH') + (wrongImage ? ' (GPU image perturbed on purpose)' : '');
  verdict.className = result === 1 ? 'match' : 'mismatch';
  document.getElementById('report').textContent = report;
  return {matches: result === 1, report: report, wrongImage: !!wrongImage};
}

function phonglabStarted(ok) {
  window.phonglab.state = ok ? 'running' : 'failed';
  if (!ok) return;
  const scene = new URLSearchParams(window.location.search).get('scene');
  window.phonglab.sceneFromUrl = scene ? phonglabOpenSceneUrl(scene) : Promise.resolve(true);
}

window.phonglab = {
  state: 'loading',
  downloads: phonglabDownloads,
  openSceneText: phonglabOpenSceneText,
  openSceneUrl: phonglabOpenSceneUrl,
  check: phonglabCheck,
  medianFrameMs: (frames) => Module.ccall('phonglab_median_frame_ms', 'number', ['number'], [frames]),
  glRenderer: () => Module.ccall('phonglab_gl_renderer', 'string', [], []),
  // What the browser's WebGL runs on: WebGL masks GL_RENDERER, the debug extension tells it.
  unmaskedRenderer: () => {
    const gl = Module.ctx;
    const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
    return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : '(not told)';
  },
};

document.getElementById('open').addEventListener('change', (event) => {
  const file = event.target.files[0];
  if (file) file.text().then((text) => phonglabOpenSceneText(text, file.name));
  event.target.value = '';  // the same file again is a change too
});
document.getElementById('check').addEventListener('click', () => phonglabCheck(false));

// The wheel over the canvas, in GLFW's terms: notches, positive away from the user. Emscripten 3.1.6's
// GLFW hands the scroll callback the browser's raw deltaY (pixels, positive towards the user), which
// would move the camera a hundred notches the wrong way; this listener, on the window in the capture
// phase, comes first and keeps the event from it. A notch: 100 pixels, 3 lines or a page.
window.addEventListener('wheel', (event) => {
  if (event.target !== Module.canvas || window.phonglab.state !== 'running') return;
  event.preventDefault();
  event.stopPropagation();
  const perNotch = [100, 3, 1][event.deltaMode] || 100;
  Module.ccall('phonglab_scroll', null, ['number', 'number'], [-event.deltaY / perNotch, -event.deltaX / perNotch]);
}, {capture: true, passive: false});

// The panel: the viewer's values (panel_model.h, as phonglab_panel_json lists them, the desktop's
// Dear ImGui panel's list) as the page's own controls. They are made again when the list changes
// shape (another light selected, the other shape) and refreshed when a value changes, by a key or a
// drag too; a control's change goes to the viewer as the desktop panel's does.
const phonglabPanel = {version: -1, shape: '', values: [], onGrid: true};

function phonglabPanelSet(id, value) {
  Module.ccall('phonglab_panel_set', null, ['string', 'number', 'number', 'number'], [id, value[0], value[1], value[2]]);
}

// A logarithmic slider's position (0 … 1000) and its value: four decades below `high` where `low` is 0.
function phonglabSliderValue(v, position) {
  if (!v.logarithmic) return v.low + (v.high - v.low) * position / 1000;
  if (v.low <= 0) return position === 0 ? 0 : v.high * Math.pow(10, -4 * (1 - position / 1000));
  return v.low * Math.pow(v.high / v.low, position / 1000);
}
function phonglabSliderPosition(v, value) {
  if (!v.logarithmic) return 1000 * (value - v.low) / (v.high - v.low);
  if (v.low <= 0) return value <= 0 ? 0 : Math.max(0, 1000 * (1 + Math.log10(value / v.high) / 4));
  return 1000 * Math.log(value / v.low) / Math.log(v.high / v.low);
}

function phonglabHex(rgb) {
  return '#' + rgb.map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255).toString(16).padStart(2, '0')).join('');
}
function phonglabTenths(value) {
  return phonglabPanel.onGrid ? Math.round(value * 10) / 10 : value;
}

function phonglabControl(v) {
  const row = document.createElement('div');
  row.className = 'value';
  row.dataset.id = v.id;
  const label = document.createElement('label');
  label.className = 'name';
  row.appendChild(label);
  const add = (kind, attributes) => {
    const input = document.createElement(kind);
    Object.assign(input, attributes);
    row.insertBefore(input, label);
    return input;
  };
  const send = (value) => phonglabPanelSet(v.id, value);
  if (v.control === 'colour') {
    const channels = [0, 1, 2].map((c) => add('input', {type: 'number', min: 0, max: 1, step: 0.1, className: 'channel'}));
    const picker = add('input', {type: 'color'});
    channels.forEach((input, c) => input.addEventListener('change', () => {
      const value = channels.map((i) => Number(i.value));
      value[c] = phonglabTenths(value[c]);
      send(value);
    }));
    picker.addEventListener('input', () => {
      const hex = picker.value;
      send([1, 3, 5].map((i) => phonglabTenths(parseInt(hex.substr(i, 2), 16) / 255)));
    });
  } else if (v.control === 'slider' || v.control === 'tessellation') {
    if (v.control === 'tessellation') {
      const auto = add('input', {type: 'checkbox', className: 'auto', title: 'auto: the N this view needs'});
      auto.addEventListener('change', () => send([auto.checked ? 0 : Math.max(v.value[1], v.low), 0, 0]));
    }
    const range = add('input', {type: 'range', min: 0, max: 1000, step: 1});
    add('output', {className: 'number'});
    range.addEventListener('input', () => {
      let value = phonglabSliderValue(phonglabPanel.values.find((x) => x.id === v.id) || v, Number(range.value));
      if (v.whole || v.control === 'tessellation') value = Math.round(value);
      send([value, 0, 0]);
    });
  } else if (v.control === 'choice') {
    const select = add('select', {});
    v.choices.forEach((choice, i) => select.appendChild(new Option(choice, i)));
    select.addEventListener('change', () => send([Number(select.value), 0, 0]));
  } else {
    const box = add('input', {type: 'checkbox'});
    box.addEventListener('change', () => send([box.checked ? 1 : 0, 0, 0]));
  }
  return row;
}

// The value v holds, shown in its row (a control being dragged is left to the hand on it).
function phonglabShowValue(row, v) {
  row.querySelector('.name').textContent = v.label + (v.filled_in ? ' (default)' : '');
  const held = document.activeElement;
  if (v.control === 'colour') {
    row.querySelectorAll('.channel').forEach((input, c) => {
      if (input !== held) input.value = String(Math.round(v.value[c] * 1000) / 1000);
    });
    row.querySelector('input[type=color]').value = phonglabHex(v.value);
  } else if (v.control === 'slider' || v.control === 'tessellation') {
    const automatic = v.control === 'tessellation' && v.value[0] === 0;
    const value = automatic ? v.value[1] : v.value[0];
    const range = row.querySelector('input[type=range]');
    if (range !== held) range.value = String(Math.round(phonglabSliderPosition(v, value)));
    range.disabled = automatic;
    row.querySelector('output').textContent = automatic ? 'auto, N = ' + value : String(Number(value.toPrecision(4)));
    if (v.control === 'tessellation') row.querySelector('.auto').checked = automatic;
  } else if (v.control === 'choice') {
    row.querySelector('select').value = String(v.value[0]);
  } else {
    row.querySelector('input').checked = v.value[0] !== 0;
  }
}

function phonglabPanelRefresh() {
  if (window.phonglab.state !== 'running') return;
  const version = Module.ccall('phonglab_panel_version', 'number', [], []);
  if (version === phonglabPanel.version) return;
  phonglabPanel.version = version;
  const panel = JSON.parse(Module.ccall('phonglab_panel_json', 'string', [], []));
  const box = document.getElementById('panel');
  box.hidden = !panel.shown;
  phonglabPanel.values = panel.values;
  const shape = panel.values.map((v) => v.id + ':' + v.control + ':' + v.choices.join(',')).join('|');
  const list = document.getElementById('panel-values');
  if (shape !== phonglabPanel.shape) {
    phonglabPanel.shape = shape;
    list.replaceChildren();
    let group = '';
    for (const v of panel.values) {
      if (v.group !== group) {
        group = v.group;
        const heading = document.createElement('h3');
        heading.textContent = group;
        list.appendChild(heading);
      }
      list.appendChild(phonglabControl(v));
    }
    // A control done with gives the keyboard back to the viewer: a focused slider would take the
    // arrow keys that step the selected value.
    list.querySelectorAll('input, select').forEach((control) => control.addEventListener('change', () => control.blur()));
  }
  const rows = list.querySelectorAll('.value');
  panel.values.forEach((v, i) => phonglabShowValue(rows[i], v));
}
setInterval(phonglabPanelRefresh, 50);
document.getElementById('panel-grid').addEventListener('change', (event) => {
  phonglabPanel.onGrid = event.target.checked;
  document.querySelectorAll('#panel .channel').forEach((input) => { input.step = phonglabPanel.onGrid ? '0.1' : 'any'; });
});
window.phonglab.panelValues = () => JSON.parse(Module.ccall('phonglab_panel_json', 'string', [], [])).values;
// What the panel costs the page (tests/web/): made anew (every control), and refreshed as a change
// refreshes it (the values shown again), in ms, the median of `times`.
window.phonglab.panelMs = (anew, times) => {
  const spans = [];
  for (let i = 0; i < times; ++i) {
    phonglabPanel.version = -1;
    if (anew) phonglabPanel.shape = '';
    const start = performance.now();
    phonglabPanelRefresh();
    spans.push(performance.now() - start);
  }
  spans.sort((a, b) => a - b);
  return spans[Math.floor(spans.length / 2)];
};
