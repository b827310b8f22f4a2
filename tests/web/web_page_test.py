#!/usr/bin/python3
"""The web page (docs/web.md) in headless Chromium, driven by selenium with chromium-driver.

Serves the built folder with python3 -m http.server on a free port and checks, each a line PASS or
FAIL: the default scene loads; Up raises the selected component by 0.1; a drag moves the light; P and
S offer a PNG and a scene file; a bad scene is refused with its JSON pointer and the scene kept;
?scene= opens an example; the in-page reference match passes on the default scene and every scene in
scenes/, and fails on a perturbed GPU image. Prints the browser, the GL renderer and the in-page
frame times (medians). Exit status 0 only when every check passed.

Usage: /usr/bin/python3 tests/web/web_page_test.py [--page build/web/web] [--screenshot FILE]
       [--frames N]   (run with Debian's python3, which has python3-selenium)
"""
import argparse
import base64
import contextlib
import json
import pathlib
import socket
import struct
import subprocess
import sys
import time

try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.support.ui import Select
    from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
    from selenium.webdriver.common.keys import Keys
except ImportError as error:
    sys.exit(f'{error}: the browser test needs python3-selenium, chromium and chromium-driver '
             '(scripts/setup.sh, the web group), run with /usr/bin/python3')

ROOT = pathlib.Path(__file__).resolve().parents[2]
CANVAS = 800
# Chromium in a container has no user namespaces for its sandbox; SwiftShader is the GPU it has.
CHROMIUM_FLAGS = ['--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox',
                  '--window-size=1800,1000', '--disable-dev-shm-usage']

failures = []


def check(name, ok, detail=''):
    print(('PASS ' if ok else 'FAIL ') + name + (': ' + detail if detail else ''), flush=True)
    if not ok:
        failures.append(name)


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def served(folder):
    port = free_port()
    server = subprocess.Popen([sys.executable, '-m', 'http.server', str(port), '--bind', '127.0.0.1',
                               '--directory', str(folder)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(100):  # until it answers
            with socket.socket() as s:
                if s.connect_ex(('127.0.0.1', port)) == 0:
                    break
            time.sleep(0.05)
        yield f'http://127.0.0.1:{port}/'
    finally:
        server.terminate()
        server.wait()


def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = '/usr/bin/chromium'
    for flag in CHROMIUM_FLAGS:
        options.add_argument(flag)
    return webdriver.Chrome(service=Service('/usr/bin/chromedriver'), options=options)


def open_page(driver, url):
    driver.get(url)
    for _ in range(240):
        state = driver.execute_script('return window.phonglab ? window.phonglab.state : "no page"')
        if state != 'loading' and state != 'no page':
            return state
        time.sleep(0.25)
    return 'timed out'


def console(driver):
    return driver.find_element('id', 'console').text


def wait_for_console(driver, text, seconds=10.0):
    end = time.time() + seconds
    while time.time() < end:
        if text in console(driver):
            return True
        time.sleep(0.1)
    return False


def wait_until(condition, seconds=10.0):
    end = time.time() + seconds
    while time.time() < end:
        if condition():
            return True
        time.sleep(0.1)
    return False


def press(driver, keys):
    ActionChains(driver).send_keys(keys).perform()
    time.sleep(0.3)  # a few animation frames: the page steps the viewer once per frame


def downloads(driver):
    return driver.execute_script(
        'return window.phonglab.downloads.map(d => ({name: d.name, type: d.type, bytes: Array.from(d.bytes)}))')


def png_size(data):
    if data[:8] != b'\x89PNG\r\n\x1a\n' or data[12:16] != b'IHDR':
        return None
    return struct.unpack('>II', data[16:24])


def canvas_png(driver):
    return driver.find_element('id', 'canvas').screenshot_as_png


def scene_check(driver, name):
    start = time.time()
    result = driver.execute_script('return window.phonglab.check(false)')
    seconds = time.time() - start
    report = result['report'].splitlines()
    detail = f'{seconds:.1f} s; ' + (report[0] if report else '')
    check(f'in-page reference match on {name}', result['matches'], detail)
    print('\n'.join('    ' + line for line in report[1:]))


def save_screenshot(driver, path, scale=0.6):
    """The page's canvas and panel, scaled (DevTools' Page.captureScreenshot), as a PNG."""
    box = driver.execute_script('const r = document.querySelector("main").getBoundingClientRect();'
                                'return {x: r.x, y: r.y, width: r.width, height: r.height};')
    shot = driver.execute_cdp_cmd('Page.captureScreenshot', {'format': 'png', 'clip': dict(box, scale=scale), 'captureBeyondViewport': True})
    pathlib.Path(path).write_bytes(base64.b64decode(shot['data']))
    print(f'screenshot: {path} ({pathlib.Path(path).stat().st_size // 1024} KiB)')


def frame_times(driver, frames):
    return driver.execute_script(f'return window.phonglab.medianFrameMs({frames})')


def run(args):
    page = (ROOT / args.page).resolve()
    if not (page / 'index.html').is_file():
        print(f'no page at {page}/index.html: build it with scripts/build_web.sh', file=sys.stderr)
        return 2
    times = []
    panel_anew = panel_refresh = None
    with served(page) as url:
        driver = browser()
        try:
            state = open_page(driver, url)
            print('browser:', driver.capabilities.get('browserName'), driver.capabilities.get('browserVersion'),
                  '(' + ' '.join(CHROMIUM_FLAGS[:3]) + ')')
            print('WebGL GL_RENDERER:', driver.execute_script('return window.phonglab.glRenderer()'),
                  '| unmasked:', driver.execute_script('return window.phonglab.unmaskedRenderer()'))
            check('the page starts the viewer', state == 'running', state + ('' if state == 'running' else
                                                                         '\n' + console(driver)))
            if state != 'running':
                return 1
            # Before any check the heat map has no source: an <img> shown so would be a broken image.
            unloaded = driver.execute_script(
                'return Array.from(document.images).filter(i => i.getClientRects().length > 0 &&'
                ' !(i.complete && i.naturalWidth > 0)).map(i => i.id || i.alt)')
            check('before the first check no image without a source is shown', not unloaded, ', '.join(unloaded))
            default_line = 'light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.80 0.00'
            check('the default scene loads', default_line in console(driver), console(driver).splitlines()[-1])

            # Up: the selected component (light 0's ambient R) + 0.1, on the console and in S's file.
            before = canvas_png(driver)
            press(driver, Keys.ARROW_UP)
            raised = 'light 0  ambient 0.20 0.10 0.00'
            check('Up raises ambient R by 0.1', wait_for_console(driver, raised),
                  console(driver).splitlines()[-1])
            check('the canvas changes with the colour', canvas_png(driver) != before)

            # X: the object ray-cast with no mesh (WebGL 2 compiles the ray-cast's shaders too), and back.
            mesh_png = canvas_png(driver)
            press(driver, 'x')
            check('X ray-casts the object', wait_for_console(driver, 'object: ray-cast, no mesh'),
                  console(driver).splitlines()[-1])
            check('... and the canvas shows the surface itself', canvas_png(driver) != mesh_png)
            press(driver, 'x')
            check('X again draws the mesh', wait_for_console(driver, 'object: drawn from its mesh'),
                  console(driver).splitlines()[-1])

            # A drag from light 0's marker (where the default scene puts it at 800x800) moves the light
            # (light_drag.h): the console says where.
            canvas = driver.find_element('id', 'canvas')
            said_before = console(driver).count('light 0 at theta')
            actions = ActionChains(driver)
            actions.move_to_element_with_offset(canvas, 638 - CANVAS // 2, 246 - CANVAS // 2).click_and_hold()
            for _ in range(10):
                actions.move_by_offset(-20, 15)
            actions.release().perform()
            time.sleep(0.3)
            lines = [line for line in console(driver).splitlines() if line.startswith('light 0 at theta')]
            check('a drag moves the light', len(lines) > said_before and 'theta 30.0 phi 20.0' not in lines[-1],
                  lines[-1] if lines else 'no line about light 0')

            # The wheel: a notch away from the user (100 px up) is the distance x 0.9 (controller.h's
            # kScrollFactor), a notch back undoes it.
            distances = []
            for notch in (-100, 100):
                ActionChains(driver).scroll_from_origin(ScrollOrigin.from_element(canvas), 0, notch).perform()
                time.sleep(0.3)
                said = [line for line in console(driver).splitlines() if line.startswith('camera distance')]
                distances.append(float(said[-1].split()[2]) if said else None)
            closer, back = distances
            check('a wheel notch brings the camera 0.9 times as far, and one back undoes it',
                  closer is not None and back is not None and abs(closer - 0.9 * back) < 0.01,
                  f'camera distance {closer}, then {back}')

            press(driver, 's')
            press(driver, 'p')
            offered = downloads(driver)
            scenes = [d for d in offered if d['name'].endswith('.json')]
            shots = [d for d in offered if d['name'].endswith('.png')]
            if scenes:
                saved = json.loads(bytes(scenes[-1]['bytes']))
                light = saved['lights'][0]
                check('S downloads the scene with the new colour and light', light['ambient'][0] == 0.2 and
                      'orbit' in json.dumps(light), scenes[-1]['name'] + ': ' + json.dumps(light)[:120])
            else:
                check('S downloads the scene', False, 'nothing offered')
            size = png_size(bytes(shots[-1]['bytes'])) if shots else None
            check('P downloads an 800x800 PNG', size == (CANVAS, CANVAS),
                  (shots[-1]['name'] + f' {size}') if shots else 'nothing offered')

            # A bad scene is refused with its JSON pointer; the scene on screen stays.
            refused = not driver.execute_script(
                'return window.phonglab.openSceneText(\'{"material": {"shininess": "shiny"}}\', "bad.json")')
            check('a bad scene is refused with its JSON pointer', refused and '/material/shininess' in console(driver),
                  ' '.join([line for line in console(driver).splitlines() if 'bad.json' in line][-1:]))
            press(driver, Keys.ARROW_UP)
            check('... and the scene on screen is kept', 'light 0  ambient 0.30 0.10 0.00' in console(driver))

            # The proof in the page: the reference match, on the default scene and on every example.
            driver.execute_script('return window.phonglab.openSceneText(arguments[0], "default")',
                                  json.dumps({}))
            scene_check(driver, 'the default scene')
            heat_shown = driver.execute_script(
                'const i = document.getElementById("heatmap"); return new Promise(done => i.decode()'
                '.then(() => done(i.getClientRects().length > 0 && i.naturalWidth > 0), () => done(false)))')
            check('after a check the heat map is shown, loaded', heat_shown)
            checks_said = console(driver).count('reference check: MATCH')
            press(driver, 'v')  # V: the same check, from the keyboard
            end = time.time() + 20
            while console(driver).count('reference check: MATCH') == checks_said and time.time() < end:
                time.sleep(0.2)
            check('V checks the frame too', console(driver).count('reference check: MATCH') > checks_said,
                  driver.find_element('id', 'verdict').text)
            times.append(('the default scene', frame_times(driver, args.frames)))
            # The surface rate (G twice: vertex, then surface), matched in the page like the others.
            press(driver, 'g')
            press(driver, 'g')
            check('G G shades on the surface', wait_for_console(driver, 'shading: surface'),
                  console(driver).splitlines()[-1])
            scene_check(driver, 'the default scene on the surface')
            press(driver, 'g')
            check('G again shades per fragment', wait_for_console(driver, 'shading: fragment'),
                  console(driver).splitlines()[-1])
            wrong = driver.execute_script('return window.phonglab.check(true)')
            check('the in-page match fails on a wrong image (red + 8/255 on every covered pixel)',
                  not wrong['matches'], ' '.join([line for line in wrong['report'].splitlines() if 'interior' in line][:1]))
            verdict = driver.find_element('id', 'verdict').text
            check('the page shows the verdict', verdict.startswith('NO MATCH'), verdict)
            for scene in sorted((ROOT / 'scenes').glob('*.json')):
                opened = driver.execute_script('return window.phonglab.openSceneText(arguments[0], arguments[1])',
                                               scene.read_text(), scene.name)
                check(f'opens scenes/{scene.name}', opened, '' if opened else console(driver).splitlines()[-1])
                if opened:
                    scene_check(driver, 'scenes/' + scene.name)
                    times.append(('scenes/' + scene.name, frame_times(driver, args.frames)))

            if args.screenshot:
                driver.execute_script('return window.phonglab.openSceneText(arguments[0], "default")', '{}')
                press(driver, 'h')
                driver.execute_script('return window.phonglab.check(false)')
                time.sleep(0.5)
                save_screenshot(driver, args.screenshot)

            # The panel: the desktop's list of values (panel_values.txt holds both to it) as the page's
            # controls; a choice and a slider's drag there print their keys' lines and change the picture.
            driver.execute_script('return window.phonglab.openSceneText(arguments[0], "default.json")', '{}')
            time.sleep(0.5)
            listed = [line for line in (ROOT / 'tests/app/viewer/panel_values.txt').read_text().splitlines()
                      if line and not line.startswith('#')]
            page_list = [v['id'] + '\t' + v['label'] for v in driver.execute_script('return window.phonglab.panelValues()')]
            check("the page's panel lists the desktop panel's values", page_list == listed,
                  f'{len(page_list)} values; first difference: ' +
                  next((f'{a!r} for {b!r}' for a, b in zip(page_list, listed) if a != b), 'in the length'))
            rows = driver.find_elements('css selector', '#panel .value')
            check('... each as a control of its own', len(rows) == len(listed), f'{len(rows)} rows')
            panel_before = canvas_png(driver)
            said = console(driver)
            shading = Select(driver.find_element('css selector', '#panel .value[data-id="/lighting/shading"] select'))
            shading.select_by_visible_text('vertex')
            check("a choice in the panel prints its key's line",
                  wait_until(lambda: console(driver).count('shading: vertex') > said.count('shading: vertex')),
                  console(driver).splitlines()[-1])
            time.sleep(0.3)
            check('... and changes the picture', canvas_png(driver) != panel_before)
            slider = driver.find_element('css selector',
                                         '#panel .value[data-id="/lights/0/attenuation/linear"] input[type=range]')
            ActionChains(driver).click_and_hold(slider).move_by_offset(-200, 0).release().perform()
            check("a slider's drag to its end prints the key's line",
                  wait_for_console(driver, 'light 0  constant (a) 1  linear (b) 0  quadratic (c) 0.001  radius 10.00  [attenuation.linear]'), console(driver).splitlines()[-1])
            press(driver, 'e')
            time.sleep(0.3)
            check('E hides the panel', wait_for_console(driver, 'panel: hidden') and
                  not driver.find_element('id', 'panel').is_displayed())
            press(driver, 'e')
            time.sleep(0.3)
            check('E shows it again', driver.find_element('id', 'panel').is_displayed())
            # What the panel costs: the viewer's frame with it shown and hidden, and the page's own work
            # for it (made anew; refreshed as after a change, once per 50 ms at most).
            times.append(('default scene, panel shown', frame_times(driver, args.frames)))
            panel_anew = driver.execute_script(f'return window.phonglab.panelMs(true, {args.frames})')
            panel_refresh = driver.execute_script(f'return window.phonglab.panelMs(false, {args.frames})')
            press(driver, 'e')
            times.append(('default scene, panel hidden', frame_times(driver, args.frames)))
            press(driver, 'e')

            # ?scene= opens an example at the start.
            state = open_page(driver, url + '?scene=scenes/four-lights.json')
            opened = state == 'running' and wait_for_console(driver, 'opened four-lights.json')
            check('?scene=scenes/four-lights.json opens it', opened, console(driver).splitlines()[-1])
        finally:
            driver.quit()

    print(f'\nin-page frame times, the viewer frame (scene + text) up to a 1-pixel glReadPixels, median of {args.frames}, '
          f'{CANVAS}x{CANVAS}:')
    print(f'  {"scene":32} {"median ms":>10}')
    for name, ms in times:
        print(f'  {name:32} {ms:10.2f}')
    if panel_anew is not None:
        print(f'the page\'s panel, median of {args.frames}: made anew {panel_anew:.2f} ms, '
              f'its values shown again {panel_refresh:.2f} ms')
    print(f'\n{len(failures)} of the checks failed' if failures else '\nevery check passed')
    return 1 if failures else 0


if __name__ == '__main__':
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--page', default='build/web/web', help='the built folder (scripts/build_web.sh)')
    parser.add_argument('--screenshot', type=pathlib.Path, help='save the page, help and heat map shown')
    parser.add_argument('--frames', type=int, default=40, help='frames per frame-time median')
    sys.exit(run(parser.parse_args()))
