// One WebGL context for every quatlab element on the page (as <model-viewer> does):
// each element owns a 2D canvas and a scene; the shared renderer draws a scene into its
// own offscreen canvas and copies the pixels over. Browsers drop contexts past ~16, so a
// course page with 30 widgets must not have 30 of them. Rendering happens on demand only:
// when a view asks for it, and only while it is visible.
import * as THREE from 'three';

/** What an element hands to the shared renderer. */
export interface View {
  /** The element's visible canvas (a 2D context is taken from it). */
  readonly canvas: HTMLCanvasElement;
  readonly scene: THREE.Scene;
  readonly camera: THREE.PerspectiveCamera;
  /** False while the element is off-screen: requests wait until it is visible again. */
  visible: boolean;
}

let renderer: THREE.WebGLRenderer | undefined;
let failed: unknown;
const pending = new Set<View>();
let frame = 0;
const contexts = new WeakMap<HTMLCanvasElement, CanvasRenderingContext2D | null>();

/** Creates the one WebGL renderer on first use; `undefined` if WebGL is unavailable. */
function shared(): THREE.WebGLRenderer | undefined {
  if (renderer || failed) return renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, canvas: document.createElement('canvas') });
    renderer.setClearColor(0x000000, 0);
    renderer.domElement.addEventListener('webglcontextlost', (event) => {
      event.preventDefault();
    });
    renderer.domElement.addEventListener('webglcontextrestored', () => {
      // Everything must be drawn again after a restore.
      for (const view of known) requestRender(view);
    });
  } catch (error) {
    failed = error;
  }
  return renderer;
}

const known = new Set<View>();

/** Registers a view, so it is redrawn after a lost context comes back. */
export function addView(view: View): void {
  known.add(view);
}

/** How many views are registered: one per connected element with a 3D view (a leak shows here). */
export function viewCount(): number {
  return known.size;
}

/** Forgets a view (its element left the page). */
export function removeView(view: View): void {
  known.delete(view);
  pending.delete(view);
}

/** Whether WebGL works here; a view shows a fallback text when it does not. */
export function webglAvailable(): boolean {
  return shared() !== undefined;
}

/**
 * Starts compiling the shaders of what `view` shows, to be called once its scene is built and
 * before the rest of the set-up (the steps' KaTeX): WebGL compiles in the GPU process, which
 * works on them meanwhile, and the first draw waits only for what is not done by then (three.js
 * asks a program's status at its first use). Objects hidden now compile when first shown.
 */
export function prepareView(view: View): void {
  shared()?.compile(view.scene, view.camera);
}

/** Asks for one redraw of `view` in the next animation frame (several asks make one draw). */
export function requestRender(view: View): void {
  pending.add(view);
  frame ||= requestAnimationFrame(flush);
}

// A printed page (or a PDF) shows every view, also those never scrolled into sight, which
// wait undrawn: draw them before the page is laid out for print.
addEventListener('beforeprint', () => {
  const gl = shared();
  if (!gl) return;
  for (const view of pending) draw(gl, view);
  pending.clear();
});

function flush(): void {
  frame = 0;
  const gl = shared();
  if (!gl) return;
  for (const view of [...pending]) {
    if (!view.visible) continue; // stays pending until visible
    pending.delete(view);
    draw(gl, view);
  }
}

function draw(gl: THREE.WebGLRenderer, view: View): void {
  const { canvas, scene, camera } = view;
  const dpr = Math.min(window.devicePixelRatio || 1, 2);
  const width = Math.max(1, Math.round(canvas.clientWidth * dpr));
  const height = Math.max(1, Math.round(canvas.clientHeight * dpr));
  if (canvas.width !== width || canvas.height !== height) {
    canvas.width = width;
    canvas.height = height;
  }
  const aspect = width / height;
  if (camera.aspect !== aspect) {
    camera.aspect = aspect;
    camera.updateProjectionMatrix();
  }
  // Grow the shared canvas to the largest view; smaller views use its bottom-left corner.
  const target = gl.domElement;
  if (target.width < width || target.height < height) {
    gl.setSize(Math.max(target.width, width), Math.max(target.height, height), false);
  }
  gl.setViewport(0, 0, width, height);
  gl.setScissor(0, 0, width, height);
  gl.setScissorTest(true);
  gl.render(scene, camera);
  let context = contexts.get(canvas);
  if (context === undefined) {
    context = canvas.getContext('2d');
    contexts.set(canvas, context);
  }
  if (!context) return;
  context.clearRect(0, 0, width, height);
  // WebGL's origin is bottom-left, the image's top-left: the region is the last `height` rows.
  context.drawImage(target, 0, target.height - height, width, height, 0, 0, width, height);
}
