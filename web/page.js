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
