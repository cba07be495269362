// The interactive window: the map's textures, the model's fragment shader (assembled at build
// time from lib/model/*.glsl), and the controls.  Everything the page needs is in the page.
//
// URL parameters set the first frame, for links and for tests:
//   light=x,y,z  intensity=E  exposure=EV  tonemap=none|soft|reinhard|aces  eye=x,y,z
//   paint=0|1  model=paper|physical  time=K (the K-th entry of the sun table)  test=1 (write
//   the first frame's pixels and any errors into #vt-result; with drag=u,v, after a drag to
//   that point of the canvas; with keys=ArrowLeft,..., after those keys)  bench=N (time N frames, into #vt-result)
(function () {
  'use strict';
  const $ = (id) => document.getElementById(id);
  const errors = [];
  const query = new URLSearchParams(window.location.search);
  const testing = query.has('test') || query.has('bench');
  window.addEventListener('error', (e) => errors.push(String(e.message || e)));
  window.addEventListener('unhandledrejection', (e) => errors.push(String(e.reason && e.reason.message || e.reason)));
  document.addEventListener('securitypolicyviolation', (e) => errors.push('blocked request: ' + e.blockedURI));

  function say(text, isError) {
    const m = $('vt-message');
    m.textContent = text;
    m.classList.toggle('vt-error', !!isError);
  }
  function report(result) {
    result.errors = errors.slice();
    const r = $('vt-result');
    r.textContent = JSON.stringify(result);
    r.dataset.done = '1';
  }
  // A failure the user must see: the page says what and why, instead of staying blank.
  function fail(text) {
    errors.push(text);
    say(text, true);
    if (testing) report({ ok: false, message: text });
  }

  let data;
  try {
    data = JSON.parse($('vt-data').textContent);
  } catch (e) {
    fail('This page is damaged: its map data cannot be read (' + e.message + ').');
    return;
  }
  const W = data.width, H = data.height;
  const win = { w: data.window_size_m[0], h: data.window_size_m[1] };

  // ---- the frame, as lib/relight/frame.cpp makes it from the options ----------------------
  const vec = (s, n) => {
    const v = String(s).split(',').map(Number);
    return v.length === n && v.every(Number.isFinite) ? v : null;
  };
  const norm = (v) => {
    const l = Math.hypot(v[0], v[1], v[2]);
    return [v[0] / l, v[1] / l, v[2] / l];
  };
  const state = {
    light: norm(data.light.dir),
    intensity: data.light.intensity,
    exposure: data.output.exposure,
    tonemap: data.output.tonemap,
    eye: data.view.eye.slice(),
    paint: data.map.has_paint && data.map.paint_on,
    model: data.model.initial === 'physical' && data.physical ? 'physical' : 'paper',
    time: null, // index into data.sun.frames, or null for a light under the user's hand
  };
  const tonemaps = ['none', 'soft', 'reinhard', 'aces'];
  if (query.has('light') && vec(query.get('light'), 3)) state.light = norm(vec(query.get('light'), 3));
  if (query.has('intensity') && Number.isFinite(+query.get('intensity'))) state.intensity = +query.get('intensity');
  if (query.has('exposure') && Number.isFinite(+query.get('exposure'))) state.exposure = +query.get('exposure');
  if (tonemaps.includes(query.get('tonemap'))) state.tonemap = query.get('tonemap');
  if (query.has('eye') && vec(query.get('eye'), 3)) state.eye = vec(query.get('eye'), 3);
  if (query.has('paint')) state.paint = query.get('paint') !== '0' && data.map.has_paint;
  if (query.get('model') === 'paper' || (query.get('model') === 'physical' && data.physical)) state.model = query.get('model');
  if (data.sun && query.has('time')) {
    const k = Math.round(+query.get('time'));
    if (k >= 0 && k < data.sun.frames.length) state.time = k;
  }

  // The frame's light, as lib/sequence lights a frame of the day: the paper's model takes the
  // sun's colour and strength from the table, the physical model from the sun's spectrum at
  // that elevation (its band weights), with the light colour alone as the colour.
  function frameLight() {
    const c = data.light.color, E = state.intensity;
    const physical = state.model === 'physical';
    const base = physical ? data.physical.light_weight : null;
    if (state.time === null)
      return { dir: state.light, color: c, radiance: [c[0] * E, c[1] * E, c[2] * E], sky: data.light.sky,
               weights: base, spectrum: data.light.spectrum };
    const f = data.sun.frames[state.time];
    const day = f.daylight;
    const sun = physical ? (f.lit ? [1, 1, 1] : [0, 0, 0]) : f.color;
    const color = [c[0] * sun[0], c[1] * sun[1], c[2] * sun[2]];
    return {
      dir: f.light_dir,
      color,
      radiance: [color[0] * E, color[1] * E, color[2] * E],
      sky: [data.light.sky[0] * day, data.light.sky[1] * day, data.light.sky[2] * day],
      weights: physical && f.light_weight ? f.light_weight : base,
      spectrum: physical && f.light_weight ? 'sun' : data.light.spectrum,
    };
  }

  // ---- WebGL2 ------------------------------------------------------------------------------
  const canvas = $('vt-window');
  const gl = canvas.getContext('webgl2', { antialias: false, alpha: false, depth: false,
                                           preserveDrawingBuffer: true, premultipliedAlpha: false });
  if (!gl) {
    fail('This browser has no WebGL2, which the window needs (every current Chrome, Firefox and Safari has it; ' +
         'it may be switched off).');
    return;
  }
  const maxTexture = gl.getParameter(gl.MAX_TEXTURE_SIZE);
  const maxView = gl.getParameter(gl.MAX_VIEWPORT_DIMS);
  const maxRender = gl.getParameter(gl.MAX_RENDERBUFFER_SIZE);
  const limit = Math.min(maxTexture, maxView[0], maxView[1], maxRender);
  if (W > limit || H > limit) {
    fail('This window is ' + W + ' x ' + H + ' pixels, but this browser\'s WebGL2 holds at most ' + limit +
         ' pixels a side. Make the page from a smaller map.');
    return;
  }
  canvas.width = W;
  canvas.height = H;
  if (gl.drawingBufferWidth !== W || gl.drawingBufferHeight !== H) {
    fail('This window is ' + W + ' x ' + H + ' pixels, but this browser gave the page a drawing area of only ' +
         gl.drawingBufferWidth + ' x ' + gl.drawingBufferHeight + '. Make the page from a smaller map.');
    return;
  }

  function compile(type, id) {
    const s = gl.createShader(type);
    gl.shaderSource(s, $(id).textContent);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(id + ': ' + gl.getShaderInfoLog(s));
    return s;
  }
  function program(fragmentId) {
    const p = gl.createProgram();
    gl.attachShader(p, compile(gl.VERTEX_SHADER, 'vt-shader-vert'));
    gl.attachShader(p, compile(gl.FRAGMENT_SHADER, fragmentId));
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(fragmentId + ': ' + gl.getProgramInfoLog(p));
    const loc = {};
    const n = gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS);
    for (let i = 0; i < n; ++i) {
      const name = gl.getActiveUniform(p, i).name;
      loc[name] = gl.getUniformLocation(p, name);
    }
    return { p, loc };
  }

  function texture(id, unit) {
    const img = $(id);
    if (!img.complete || img.naturalWidth === 0) throw new Error(id + ' cannot be decoded');
    if (img.naturalWidth !== W || img.naturalHeight !== H)
      throw new Error(id + ' is ' + img.naturalWidth + ' x ' + img.naturalHeight + ', not ' + W + ' x ' + H);
    const t = gl.createTexture();
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, t);
    // No colour management and no premultiplication: the codes are data, not a picture.
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB8, gl.RGB, gl.UNSIGNED_BYTE, img);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    if (gl.getError() === gl.OUT_OF_MEMORY) throw new Error('out of memory for ' + id);
    img.remove(); // the texture keeps the data; the page need not keep it twice
    return t;
  }

  // The physical model's palette: sigmoid coefficients, little-endian float32, one RGB texel
  // an entry (lib/web/page_spectra.hpp).
  function palette(unit) {
    const el = $('vt-palette');
    const bin = atob(el.textContent);
    el.remove();
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    const [w, h] = data.physical.palette_size;
    if (bytes.length !== w * h * 12) throw new Error('the palette holds ' + bytes.length + ' bytes, not ' + w * h * 12);
    const t = gl.createTexture();
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB32F, w, h, 0, gl.RGB, gl.FLOAT, new Float32Array(bytes.buffer));
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    if (gl.getError() !== gl.NO_ERROR) throw new Error('the palette cannot be uploaded');
    return t;
  }

  let paperWindow, paperFloor, physicalWindow, physicalFloor, floorTarget, physicalUnavailable = '';
  const windowPass = () => (state.model === 'physical' ? physicalWindow : paperWindow);
  const floorPass = () => (state.model === 'physical' ? physicalFloor : paperFloor);
  const vao = gl.createVertexArray();

  function setFrameUniforms(pass) {
    const f = frameLight(), loc = pass.loc;
    gl.uniform3fv(loc['u_frame.light'], f.dir);
    gl.uniform1f(loc['u_frame.light_is_point'], 0);
    gl.uniform3fv(loc['u_frame.eye'], state.eye);
    gl.uniform1f(loc['u_frame.eye_is_point'], 1);
    gl.uniform3fv(loc['u_frame.radiance'], f.radiance);
    gl.uniform1f(loc['u_frame.eta'], data.model.ior);
    gl.uniform1f(loc['u_frame.highlight_n'], data.model.highlight_exponent);
    gl.uniform2f(loc['u_frame.window_size_m'], win.w, win.h);
    gl.uniform2f(loc['u_frame.image_size_px'], W, H);
    if (loc['u_frame.sky']) gl.uniform3fv(loc['u_frame.sky'], f.sky);
    gl.uniform1i(loc['u_glass'], 0);
    gl.uniform1i(loc['u_cover'], 1);
    gl.uniform1i(loc['u_normal'], 2);
    gl.uniform1f(loc['u_paint_on'], state.paint ? 1 : 0);
    gl.uniform1f(loc['u_thickness_lo_mm'], data.map.thickness_mm[0]);
    gl.uniform1f(loc['u_thickness_span_mm'], data.map.thickness_mm[1] - data.map.thickness_mm[0]);
    gl.uniform1f(loc['u_ref_thickness_mm'], data.map.ref_thickness_mm);
    gl.uniform1f(loc['u_gain'], Math.pow(2, state.exposure));
    gl.uniform1i(loc['u_tonemap'], tonemaps.indexOf(state.tonemap));
    if (loc['u_palette']) {
      const pc = data.physical;
      gl.uniform1i(loc['u_palette_index'], 3);
      gl.uniform1i(loc['u_palette'], 4);
      gl.uniform3fv(loc['u_physical.light_weight[0]'], f.weights);
      gl.uniform3fv(loc['u_physical.sky_weight[0]'], pc.sky_weight);
      gl.uniform1fv(loc['u_physical.lambda[0]'], pc.lambda);
      gl.uniform1f(loc['u_physical.diffusion'], pc.diffusion);
      gl.uniform1f(loc['u_physical.lobe_n'], pc.lobe_n);
    }
  }

  function drawWindow() {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, W, H);
    const pass = windowPass();
    gl.useProgram(pass.p);
    setFrameUniforms(pass);
    gl.bindVertexArray(vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  // The floor pool is drawn into its own framebuffer and copied into a 2D canvas.
  function drawFloor() {
    const pass = floorPass();
    if (!pass) return;
    const fl = data.floor;
    gl.bindFramebuffer(gl.FRAMEBUFFER, floorTarget.fb);
    gl.viewport(0, 0, fl.size_px[0], fl.size_px[1]);
    gl.useProgram(pass.p);
    setFrameUniforms(pass);
    gl.uniform2f(pass.loc['u_floor_size_px'], fl.size_px[0], fl.size_px[1]);
    gl.uniform2f(pass.loc['u_floor_px_m'], fl.px_m[0], fl.px_m[1]);
    gl.uniform1f(pass.loc['u_floor_x0_m'], fl.x0_m);
    gl.uniform1f(pass.loc['u_floor_y_m'], fl.floor_y_m);
    gl.bindVertexArray(vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    const px = floorTarget.pixels;
    gl.readPixels(0, 0, fl.size_px[0], fl.size_px[1], gl.RGBA, gl.UNSIGNED_BYTE, px);
    const img = floorTarget.image, rowBytes = fl.size_px[0] * 4;
    for (let y = 0; y < fl.size_px[1]; ++y) // framebuffer rows bottom-up, the image's top-down
      img.data.set(px.subarray((fl.size_px[1] - 1 - y) * rowBytes, (fl.size_px[1] - y) * rowBytes), y * rowBytes);
    floorTarget.ctx.putImageData(img, 0, 0);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  // ---- the command line that renders the same frame ---------------------------------------
  const fmt = (x) => String(Number(x.toPrecision(6)));
  const v3 = (v) => v.map(fmt).join(',');
  function commandLine() {
    const f = frameLight();
    const args = [data.command.program, data.command.verb, data.command.input, '-o', 'frame.png'];
    if (state.model === 'physical') {
      args.push('--model', 'physical');
      if (f.spectrum !== 'd65') args.push('--light-spectrum', f.spectrum);
    }
    args.push('--light-dir', v3(f.dir));
    args.push('--light-color', v3(f.color));
    args.push('--light-intensity', fmt(state.intensity));
    if (f.sky.some((s) => s !== 0)) args.push('--sky', v3(f.sky));
    args.push('--eye', v3(state.eye));
    args.push('--exposure', fmt(state.exposure), '--tonemap', state.tonemap);
    if (data.map.has_paint && !state.paint) args.push('--grisaille', 'off');
    return args.concat(data.command.fixed).map(quote).join(' ');
  }
  function quote(a) {
    return /^[A-Za-z0-9_@%+=:,./-]+$/.test(a) ? a : "'" + a.replace(/'/g, "'\\''") + "'";
  }

  // ---- controls ---------------------------------------------------------------------------
  function bindRange(id, get, set, show) {
    const input = $(id), out = $(id + '-out');
    input.value = get();
    out.textContent = show(get());
    input.addEventListener('input', () => {
      set(+input.value);
      out.textContent = show(get());
      schedule();
    });
  }
  function timeText(k) {
    const f = data.sun.frames[k];
    return f.local_time + ' (sun ' + f.elevation_deg.toFixed(1) + '\u00b0 up, azimuth ' + f.azimuth_deg.toFixed(0) + '\u00b0)';
  }
  function setupControls() {
    // Every range holds the first frame's value, however far the command line took it.
    const fit = (id, lo, hi, v) => {
      const el = $(id);
      el.min = Math.min(lo, v);
      el.max = Math.max(hi, v);
    };
    fit('vt-intensity', 0, 4, state.intensity);
    fit('vt-exposure', -4, 4, state.exposure);
    bindRange('vt-intensity', () => state.intensity, (v) => (state.intensity = v), fmt);
    bindRange('vt-exposure', () => state.exposure, (v) => (state.exposure = v), (v) => (v > 0 ? '+' : '') + v.toFixed(1));
    const eyeRange = Math.max(win.w, win.h);
    fit('vt-eye-x', -2 * eyeRange, 2 * eyeRange, state.eye[0]);
    fit('vt-eye-y', -2 * eyeRange, 2 * eyeRange, state.eye[1]);
    fit('vt-eye-z', 0.05 * eyeRange, 6 * eyeRange, state.eye[2]);
    bindRange('vt-eye-x', () => state.eye[0], (v) => (state.eye[0] = v), fmt);
    bindRange('vt-eye-y', () => state.eye[1], (v) => (state.eye[1] = v), fmt);
    bindRange('vt-eye-z', () => state.eye[2], (v) => (state.eye[2] = v), fmt);
    const tm = $('vt-tonemap');
    tm.value = state.tonemap;
    tm.addEventListener('change', () => { state.tonemap = tm.value; schedule(); });
    const model = $('vt-model');
    for (const m of data.models) {
      const o = document.createElement('option');
      o.value = m.name;
      o.textContent = m.label;
      const why = !m.available ? m.why : m.name === 'physical' ? physicalUnavailable : '';
      o.disabled = !!why;
      if (why) o.title = why;
      model.appendChild(o);
    }
    model.value = state.model;
    model.addEventListener('change', () => { state.model = model.value; schedule(); });
    const paint = $('vt-paint');
    paint.checked = state.paint;
    paint.disabled = !data.map.has_paint;
    $('vt-paint-note').textContent = data.map.has_paint ? '' : 'this map has no paint';
    paint.addEventListener('change', () => { state.paint = paint.checked; schedule(); });
    if (data.sun) {
      const t = $('vt-time');
      for (const id of ['vt-time-label', 'vt-time', 'vt-time-out']) $(id).hidden = false;
      t.min = 0; t.max = data.sun.frames.length - 1; t.step = 1;
      t.value = state.time === null ? 0 : state.time;
      $('vt-time-out').textContent = state.time === null ? 'the light is under your hand' : timeText(state.time);
      const pick = () => {
        state.time = +t.value;
        $('vt-time-out').textContent = timeText(state.time);
        schedule();
      };
      t.addEventListener('input', pick);
      // After a drag has taken the light, touching the slider where it stands gives the sun back.
      t.addEventListener('pointerdown', pick);
      t.addEventListener('keydown', pick);
    }
    // Dragging: the light sits where the pointer is, seen through the window, at up to
    // about 63 degrees from the normal at the canvas' edges.
    let dragging = false;
    const move = (e) => {
      const r = canvas.getBoundingClientRect();
      const u = ((e.clientX - r.left) / r.width) * 2 - 1, v = 1 - ((e.clientY - r.top) / r.height) * 2;
      state.light = norm([2 * u, 2 * v * (r.height / r.width), -1]);
      if (state.time !== null) {
        state.time = null;
        $('vt-time-out').textContent = 'the light is under your hand';
      }
      schedule();
    };
    canvas.addEventListener('pointerdown', (e) => {
      dragging = true;
      try {
        canvas.setPointerCapture(e.pointerId); // keeps the drag when the pointer leaves the canvas
      } catch (err) {
        // a pointer the browser does not track (a synthetic event): the drag works without capture
      }
      move(e);
    });
    canvas.addEventListener('pointermove', (e) => { if (dragging) move(e); });
    canvas.addEventListener('pointerup', () => { dragging = false; });
    // The keyboard moves the light too: the arrows by about 3 degrees, with Shift by 0.6.
    canvas.tabIndex = 0;
    canvas.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 0.01 : 0.05;
      const d = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] }[e.key];
      if (!d) return;
      e.preventDefault();
      // From the tangents of the light behind the glass; a light that is not (a sun on the
      // room side) starts from the normal.
      const L = frameLight().dir, behind = L[2] < -0.05;
      const tx = behind ? L[0] / -L[2] : 0, ty = behind ? L[1] / -L[2] : 0;
      state.light = norm([tx + d[0], ty + d[1], -1]);
      if (state.time !== null) {
        state.time = null;
        $('vt-time-out').textContent = 'the light is under your hand';
      }
      schedule();
    });
    canvas.addEventListener('pointercancel', () => { dragging = false; });
  }

  // One frame per display refresh at most, and none while nothing changes.
  let pending = false, lastMs = 0;
  function schedule() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      const t0 = performance.now();
      drawWindow();
      drawFloor();
      $('vt-command').textContent = commandLine();
      lastMs = performance.now() - t0;
      $('vt-frame-time').textContent = 'Submitted in ' + lastMs.toFixed(1) + ' ms.';
    });
  }

  function readWindow() {
    const px = new Uint8Array(W * H * 4);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const rgb = new Uint8Array(W * H * 3); // top row first, as an image file
    for (let y = 0; y < H; ++y)
      for (let x = 0; x < W; ++x)
        for (let c = 0; c < 3; ++c) rgb[(y * W + x) * 3 + c] = px[((H - 1 - y) * W + x) * 4 + c];
    return toBase64(rgb);
  }
  function toBase64(bytes) {
    let s = '';
    for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return btoa(s);
  }

  // Runs at the load event, when the textures are decoded, and draws the first frame before it
  // returns (so that a headless browser's --dump-dom sees it).
  function start() {
    try {
      paperWindow = program('vt-shader-window');
      if (data.floor) paperFloor = program('vt-shader-floor');
      texture('vt-tex-glass', 0);
      texture('vt-tex-cover', 1);
      texture('vt-tex-normal', 2);
    } catch (e) {
      fail('The window cannot be drawn in this browser: ' + e.message);
      return;
    }
    // The physical model apart: if this browser cannot run it, the paper's still can, and the
    // model list says why the physical one is missing.
    if (data.physical) {
      try {
        physicalWindow = program('vt-shader-window-physical');
        if (data.floor) physicalFloor = program('vt-shader-floor-physical');
        const [pw, ph] = data.physical.palette_size;
        if (pw > maxTexture || ph > maxTexture) throw new Error('its palette is ' + pw + ' x ' + ph + ' texels');
        texture('vt-tex-index', 3);
        palette(4);
      } catch (e) {
        physicalUnavailable = 'this browser cannot run it: ' + (e && e.message || e);
        physicalWindow = physicalFloor = undefined;
        if (state.model === 'physical') state.model = 'paper';
      }
    }
    if (data.floor) {
      const fl = data.floor;
      const tex = gl.createTexture();
      gl.activeTexture(gl.TEXTURE5); // units 0-4 hold the map, which the floor pass reads
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, fl.size_px[0], fl.size_px[1]);
      const fb = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      const fc = $('vt-floor');
      fc.width = fl.size_px[0];
      fc.height = fl.size_px[1];
      const ctx = fc.getContext('2d');
      floorTarget = { fb, ctx, image: ctx.createImageData(fl.size_px[0], fl.size_px[1]),
                      pixels: new Uint8Array(fl.size_px[0] * fl.size_px[1] * 4) };
      $('vt-floor-figure').hidden = false;
    }
    setupControls();
    say(W + ' x ' + H + ' pixels, ' + fmt(win.w) + ' x ' + fmt(win.h) + ' m. Drag on the window to move the light.');
    if (query.has('bench')) {
      const n = Math.max(1, Math.round(+query.get('bench')));
      drawWindow();
      gl.finish();
      const t0 = performance.now();
      for (let i = 0; i < n; ++i) {
        drawWindow();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4)); // waits for the frame
      }
      const ms = (performance.now() - t0) / n;
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      report({ ok: errors.length === 0, width: W, height: H, frame_ms: ms, frames: n, model: state.model,
               renderer: info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
               version: gl.getParameter(gl.VERSION),
               user_agent: navigator.userAgent });
      return;
    }
    // drag=u,v (test mode): a drag to that point of the canvas (fractions of its width and
    // height from the top left), through the same pointer handlers as a user's.
    if (query.has('test') && vec(query.get('drag'), 2)) {
      const [u, v] = vec(query.get('drag'), 2);
      const r = canvas.getBoundingClientRect();
      const at = { clientX: r.left + u * r.width, clientY: r.top + v * r.height, pointerId: 1, bubbles: true };
      canvas.dispatchEvent(new PointerEvent('pointerdown', at));
      canvas.dispatchEvent(new PointerEvent('pointermove', at));
      canvas.dispatchEvent(new PointerEvent('pointerup', at));
    }
    // keys=ArrowLeft,... (test mode): those keys pressed on the window, after any drag.
    if (query.has('test'))
      for (const key of (query.get('keys') || '').split(',').filter(Boolean))
        canvas.dispatchEvent(new KeyboardEvent('keydown', { key, bubbles: true }));
    drawWindow();
    drawFloor();
    $('vt-command').textContent = commandLine();
    if (query.has('test')) {
      const result = { ok: errors.length === 0, width: W, height: H, command: commandLine(), rgb: readWindow() };
      if (data.floor) {
        const fl = data.floor, img = floorTarget.image.data, rgb = new Uint8Array(fl.size_px[0] * fl.size_px[1] * 3);
        for (let i = 0, j = 0; i < img.length; i += 4, j += 3) rgb.set(img.subarray(i, i + 3), j);
        result.floor = { width: fl.size_px[0], height: fl.size_px[1], rgb: toBase64(rgb) };
      }
      report(result);
    }
  }
  window.addEventListener('load', () => {
    try {
      start();
    } catch (e) {
      fail('The window cannot be drawn in this browser: ' + (e && e.message || e));
    }
  });
})();
