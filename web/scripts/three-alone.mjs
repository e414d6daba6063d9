// @ts-check
// The floor of first-frame.mjs: three.js alone drawing what <quatlab-rotation>'s view draws
// (the same kinds of object and material: arrows of MeshBasicMaterial, dashed lines, text
// sprites; the same renderer options and the same copy into a 2D canvas as
// elements/shared/renderer.ts), with no quatlab, no KaTeX and no .wasm. A page module,
// bundled and minified by first-frame.mjs; not part of the package.
import * as THREE from 'three';

const view = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
const renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, canvas: document.createElement('canvas') });
renderer.setClearColor(0x000000, 0);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 100);
camera.up.set(0, 0, 1);
camera.position.set(4.2, 3.0, 2.6);
camera.lookAt(0, 0, 0);
scene.add(new THREE.AmbientLight(0xffffff, 2.2));

/** @param {string} text @param {string} color */
function label(text, color) {
  const canvas = document.createElement('canvas');
  canvas.width = 128;
  canvas.height = 64;
  const context = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  context.font = 'italic 46px Georgia, serif';
  context.fillStyle = color;
  context.fillText(text, 40, 44);
  const map = new THREE.CanvasTexture(canvas);
  map.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map, transparent: true, depthTest: false }));
  sprite.scale.set(0.6, 0.3, 1);
  return sprite;
}

/** @param {string} color @param {[number, number, number]} to @param {boolean} dashed */
function line(color, to, dashed) {
  const material = new THREE.LineDashedMaterial({ color, dashSize: dashed ? 0.08 : 1000, gapSize: dashed ? 0.06 : 0, transparent: true });
  const object = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(...to)]), material);
  object.computeLineDistances();
  return object;
}

const colors = ['#c0392b', '#27ae60', '#2980b9', '#8e44ad', '#d35400', '#16a085', '#7f8c8d'];
colors.forEach((color, i) => {
  const a = (i / colors.length) * 2 * Math.PI;
  const tip = /** @type {[number, number, number]} */ ([Math.cos(a), Math.sin(a), 0.3 * (i % 3)]);
  const material = new THREE.MeshBasicMaterial({ color, transparent: true });
  const arrow = new THREE.Group();
  arrow.add(new THREE.Mesh(new THREE.CylinderGeometry(0.02, 0.02, 1, 16).translate(0, 0.5, 0), material));
  arrow.add(new THREE.Mesh(new THREE.ConeGeometry(0.06, 0.2, 20).translate(0, 1.1, 0), material));
  arrow.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(...tip).normalize());
  const sprite = label('xyzvrqp'[i], color);
  sprite.position.set(...tip);
  scene.add(arrow, sprite, line(color, tip, i % 2 === 0));
});

// As renderer.ts: compile first, then size, draw and copy into the visible 2D canvas.
renderer.compile(scene, camera);
requestAnimationFrame(() => {
  const width = view.clientWidth;
  const height = view.clientHeight;
  view.width = width;
  view.height = height;
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
  renderer.setSize(width, height, false);
  renderer.render(scene, camera);
  /** @type {CanvasRenderingContext2D} */ (view.getContext('2d')).drawImage(renderer.domElement, 0, 0);
});
