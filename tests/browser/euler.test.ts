// <quatlab-euler> in Chromium: on held-out orders, frames and angles its quaternion is the
// core's fromEuler and three.js's (where three.js has the order); `locked` within 1° of lock
// and not beyond; the rings and the body are drawn (pixels of each colour); the jump
// demonstration jumps while q does not; the order changes keep the rotation; bad input is
// reported inline; user changes fire quatlab-change.
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { type EulerFrame, type EulerOrder, Quaternion } from '../../web/src/index.js';
import type { QuatlabEuler } from '../../web/src/elements.js';
import { alertText, elementTests, frames, mount } from './page.js';

elementTests();

const mountEuler = (attributes: Record<string, string>) => mount<QuatlabEuler>('quatlab-euler', attributes, (el) => el.snippets);
const deg = Math.PI / 180;

/** Held out from the snippet tests' angles: other orders, both frames, angles past ±180°. */
const HELD_OUT: [EulerOrder, EulerFrame, [number, number, number]][] = [
  ['XYZ', 'intrinsic', [12, -34, 56]],
  ['ZYX', 'extrinsic', [-170, 80, 200]],
  ['YXZ', 'intrinsic', [95, 15, -125]],
  ['XZY', 'extrinsic', [7, -89.5, 33]],
  ['ZXY', 'intrinsic', [-45, 60, 300]],
  ['YZX', 'extrinsic', [150, -20, -60]],
  ['ZXZ', 'intrinsic', [30, 110, -75]],
  ['YZY', 'extrinsic', [-120, 45, 10]],
  ['XYX', 'extrinsic', [200, 170, -30]],
];

/** three.js's quaternion for the sequence (intrinsic orders as Euler reads them; extrinsic ones reversed), or undefined for a proper Euler order. */
function threeQuaternion(order: EulerOrder, frame: EulerFrame, angles: number[]): THREE.Quaternion | undefined {
  const [o, a] = frame === 'intrinsic' ? [order, angles] : [[...order].reverse().join(''), [...angles].reverse()];
  if (o[0] === o[2]) return undefined;
  const byAxis = [0, 0, 0];
  [...o].forEach((axis, k) => (byAxis['XYZ'.indexOf(axis)] = a[k] * deg));
  return new THREE.Quaternion().setFromEuler(new THREE.Euler(byAxis[0], byAxis[1], byAxis[2], o as THREE.EulerOrder));
}

describe('<quatlab-euler>: the rotation', () => {
  it.each(HELD_OUT)('%s %s %j: quaternion = the core\'s fromEuler and three.js\'s', async (order, frame, angles) => {
    const el = await mountEuler({ order, frame, angles: angles.map((a) => `${a}deg`).join(' ') });
    const core = Quaternion.fromEuler(angles.map((a) => a * deg) as [number, number, number], order, frame);
    expect(el.quaternion.sameRotation(core, 1e-12), `${el.quaternion} vs the core's ${core}`).toBe(true);
    const three = threeQuaternion(order, frame, angles);
    if (three) expect(el.quaternion.sameRotation(Quaternion.fromXYZW(three.x, three.y, three.z, three.w), 1e-12), `three.js gives ${three.toArray()}`).toBe(true);
    expect(el.angles.map((a) => a / deg).map((a) => Math.round(a * 1e9) / 1e9), 'the angles as written, radians').toEqual(angles);
  });

  it('a new order or frame keeps the rotation and reads its angles back', async () => {
    const el = await mountEuler({ order: 'XYZ', angles: '30deg 45deg 60deg' });
    const q = el.quaternion;
    el.setAttribute('order', 'ZYZ');
    el.setAttribute('frame', 'extrinsic');
    expect(el.quaternion.sameRotation(q), 'the same rotation').toBe(true);
    expect(Quaternion.fromEuler(el.angles, 'ZYZ', 'extrinsic').sameRotation(q), 'the angles are its extrinsic ZYZ angles').toBe(true);
  });

  it('the quaternion attribute gives the angles back', async () => {
    const el = await mountEuler({ order: 'ZXZ', quaternion: 'axis 1 1 0 angle 70deg' });
    const q = Quaternion.fromAxisAngle([1, 1, 0], 70 * deg);
    expect(el.quaternion.sameRotation(q)).toBe(true);
    expect(Quaternion.fromEuler(el.angles, 'ZXZ').sameRotation(q)).toBe(true);
  });
});

describe('<quatlab-euler>: gimbal lock', () => {
  const cases: [EulerOrder, string, boolean][] = [
    ['ZYX', '20deg 89.2deg 10deg', true],
    ['ZYX', '20deg -89.1deg 10deg', true],
    ['ZYX', '20deg 88.8deg 10deg', false],
    ['XZY', '0 91.5deg 0', false],
    ['XZY', '0 90.9deg 0', true],
    ['ZXZ', '10deg 0.9deg 20deg', true],
    ['ZXZ', '10deg 1.2deg 20deg', false],
    ['YXY', '10deg 179.3deg 20deg', true],
    ['YXY', '10deg 178.5deg 20deg', false],
  ];
  it.each(cases)('%s angles="%s": locked is %s, and the note says so', async (order, angles, locked) => {
    const el = await mountEuler({ order, angles });
    expect(el.locked).toBe(locked);
    const note = el.shadowRoot!.querySelector<HTMLElement>('.lock-note')!;
    expect(note.hidden, 'the lock note shows only at lock').toBe(!locked);
    if (locked) expect(note.textContent).toMatch(/first and third axes .*coincide.*sum or the difference.*quaternion/);
  });

  it('the demonstration: a ±10° turn about the lost axis makes the angles jump while q moves by little', async () => {
    for (const order of ['XYZ', 'ZXZ'] as EulerOrder[]) {
      const el = await mountEuler({ order, angles: '25deg 40deg -15deg' });
      const samples = el.jumpSamples!;
      expect(samples.largestAngleStep / deg, `${order}: an angle jumps`).toBeGreaterThan(90);
      expect(samples.largestQuaternionStep, `${order}: q's steps are small (1/80 of a 20° turn)`).toBeLessThan(0.01);
      const paths = el.shadowRoot!.querySelectorAll('svg.plot path.curve');
      expect(paths.length, 'three angle curves and four components').toBe(7);
      // The jump is drawn as a break: a second move-to in an angle's curve.
      const broken = [...el.shadowRoot!.querySelectorAll('svg.plot path.angle')].some((p) => (p.getAttribute('d')!.match(/M/g) ?? []).length > 1);
      expect(broken, 'an angle curve breaks at the jump').toBe(true);
      el.remove();
    }
  });

  it('"Go to gimbal lock" locks it, and tells the page', async () => {
    const el = await mountEuler({ order: 'YXZ', angles: '25deg 40deg -15deg' });
    const changes: boolean[] = [];
    el.addEventListener('quatlab-change', (e) => changes.push((e as CustomEvent).detail.locked));
    el.shadowRoot!.querySelector<HTMLButtonElement>('.to-lock')!.click();
    expect(el.locked).toBe(true);
    expect(changes).toEqual([true]);
  });
});

/** Pixels of the view whose colour is mostly red, green, blue, or the body's grey. */
function colourCounts(canvas: HTMLCanvasElement): { red: number; green: number; blue: number; grey: number } {
  const d = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
  const n = { red: 0, green: 0, blue: 0, grey: 0 };
  for (let i = 0; i < d.length; i += 4) {
    const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
    if (r > g + 60 && r > b + 60) n.red++;
    else if (g > r + 40 && g > b + 20) n.green++;
    else if (b > r + 60 && b > g + 30) n.blue++;
    else if (Math.abs(r - g) < 20 && b - r > 5 && b - r < 40 && r > 60 && r < 170) n.grey++;
  }
  return n;
}

describe('<quatlab-euler>: the view', () => {
  it('draws the three rings in their axes\' colours and the body, and redraws when a ring turns', async () => {
    const el = await mountEuler({ order: 'XYZ', angles: '30deg 45deg 60deg' });
    await frames(3);
    const canvas = el.shadowRoot!.querySelector('canvas')!;
    const before = colourCounts(canvas);
    for (const [colour, count] of Object.entries(before)) expect(count, `${colour} pixels (the x, y, z rings; the body)`).toBeGreaterThan(200);
    el.angles = [0, 0, 0];
    await frames(3);
    expect(colourCounts(canvas), 'the rings moved').not.toEqual(before);
    // The description is set at most once a second (shared/scene.ts describeView): the last one lands.
    await expect.poll(() => canvas.getAttribute('aria-label'), { message: 'the view in words' }).toMatch(/outer ring turns 0° about x/);
  });

  it('a drag on a ring turns that angle, and a drag beside the rings does not', async () => {
    const el = await mountEuler({ order: 'XYZ', angles: '0 0 0' });
    const canvas = el.shadowRoot!.querySelector('canvas')!;
    const r = canvas.getBoundingClientRect();
    // A pixel inside the red (x) ring's tube (red all around it: not its thin axis line or label).
    const d = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    const red = (x: number, y: number) => {
      const i = (y * canvas.width + x) * 4;
      return d[i] > d[i + 1] + 60 && d[i] > d[i + 2] + 60;
    };
    let at: [number, number] | undefined;
    for (let y = 2; y < canvas.height - 2 && !at; y++) {
      for (let x = 2; x < canvas.width - 2 && !at; x++) {
        if ([-2, 0, 2].every((dy) => [-2, 0, 2].every((dx) => red(x + dx, y + dy)))) at = [x, y];
      }
    }
    expect(at, 'the x ring is on the canvas').toBeDefined();
    const [px, py] = [r.left + (at![0] / canvas.width) * r.width, r.top + (at![1] / canvas.height) * r.height];
    const changes: number[][] = [];
    el.addEventListener('quatlab-change', (e) => changes.push((e as CustomEvent).detail.angles));
    const pointer = (type: string, x: number, y: number) => canvas.dispatchEvent(new PointerEvent(type, { clientX: x, clientY: y, bubbles: true, pointerId: 1, isPrimary: true }));
    pointer('pointerdown', px, py);
    pointer('pointermove', px + 40, py);
    pointer('pointerup', px + 40, py);
    expect(el.angles[0] / deg, 'the x angle turned by 40 px × 0.5°').toBeCloseTo(20, 6);
    expect(changes.length).toBe(1);
    // Beside the rings (a corner of the view): the camera orbits, no angle changes.
    pointer('pointerdown', r.left + 4, r.top + 4);
    pointer('pointermove', r.left + 44, r.top + 4);
    pointer('pointerup', r.left + 44, r.top + 4);
    expect(el.angles[0] / deg).toBeCloseTo(20, 6);
    expect(changes.length).toBe(1);
  });
});

describe('<quatlab-euler>: the keyboard', () => {
  it('on the focused view, 2 picks the middle ring and → turns its angle by 1° (Shift: 10°); after Esc the arrows orbit', async () => {
    const el = await mountEuler({ order: 'ZYX', frame: 'extrinsic', angles: '10deg 20deg 30deg' });
    const canvas = el.shadowRoot!.querySelector('canvas')!;
    canvas.focus();
    const key = (k: string, shiftKey = false) => canvas.dispatchEvent(new KeyboardEvent('keydown', { key: k, shiftKey, bubbles: true, composed: true, cancelable: true }));
    const changes: number[][] = [];
    el.addEventListener('quatlab-change', (e) => changes.push((e as CustomEvent).detail.angles));
    key('2');
    key('ArrowRight');
    key('ArrowRight', true);
    expect(el.angles.map((a) => Math.round((a / deg) * 1e9) / 1e9)).toEqual([10, 31, 30]);
    // Extrinsic: the outer ring is the last angle's (the rings are the intrinsic reading, ZYX backwards).
    key('1');
    key('ArrowLeft');
    expect(el.angles.map((a) => Math.round((a / deg) * 1e9) / 1e9)).toEqual([10, 31, 29]);
    expect(changes).toHaveLength(3);
    key('Escape');
    const before = el.angles;
    expect(key('ArrowRight'), 'the stage takes the arrow (it orbits)').toBe(false);
    expect(el.angles).toEqual(before);
  });
});

describe('<quatlab-euler>: bad input', () => {
  it('an unknown order and two angles are reported inline; nothing is shown from them', async () => {
    const el = document.createElement('quatlab-euler');
    el.setAttribute('order', 'XYW');
    el.setAttribute('angles', '10deg 20deg');
    document.body.append(el);
    await expect.poll(() => alertText(el)).toMatch(/order="XYW".*one of XYZ/);
    expect(alertText(el)).toMatch(/angles="10deg 20deg": .*three angles/);
    expect(el.snippets, 'nothing derived from refused values').toBeUndefined();
    for (const part of ['.side', '.demo', '.snippets', '.view']) expect(el.shadowRoot!.querySelector(part)!.getClientRects().length, `${part} is not shown`).toBe(0);
    el.setAttribute('order', 'ZYX');
    el.setAttribute('angles', '10deg 20deg 30deg');
    expect(alertText(el)).toBe('');
    expect(el.snippets?.scipy).toContain("from_euler('ZYX', [0.17453292519943295, 0.3490658503988659, 0.5235987755982988])");
  });

  it('an angle too large to be shown in degrees is refused inline (attribute) or thrown (property), and the last good angles stay', async () => {
    const el = await mountEuler({ order: 'XYZ', angles: '10deg 20deg 30deg' });
    const before = el.angles;
    el.setAttribute('angles', '1e306 0 0');
    expect(alertText(el)).toMatch(/^angles="1e306 0 0": /);
    expect(el.angles, 'the last good angles').toEqual(before);
    expect(() => (el.angles = [1e306, 0, 0])).toThrow(expect.objectContaining({ code: 'NOT_FINITE' }));
    expect(el.angles, 'unchanged by the refused property').toEqual(before);
    el.setAttribute('angles', '1deg 2deg 3deg');
    expect(alertText(el)).toBe('');
    expect(el.snippets?.glam).toBeDefined();
  });

  it('the angles property refuses what is not three finite numbers', async () => {
    const el = await mountEuler({});
    expect(() => (el.angles = [1, 2] as unknown as number[])).toThrow(/three finite numbers/);
    expect(() => (el.angles = [1, NaN, 2])).toThrow(/three finite numbers/);
  });
});
