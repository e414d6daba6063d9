// <quatlab-slerp>'s compare plot and 3D labels: the difference nlerp − slerp is drawn on its
// own scale and said in words (the core's angles), and the labels q₁, q₂ do not collide.
import { describe, expect, it } from 'vitest';
import { Quaternion, nlerp, slerp, toDegrees } from '../../web/src/index.js';
import '../../web/src/elements.js';
import { elementTests, frames, mount } from './page.js';
import { type Box, type Disc, type Segment, boxCoversDisc, boxCrossesSegment, boxesOverlap } from '../../web/src/elements/shared/label-layout.js';
import type { QuatlabSlerp } from '../../web/src/elements.js';

elementTests();

const widget = (attributes: Record<string, string> = {}) => mount<QuatlabSlerp>('quatlab-slerp', attributes, (el) => el.trace);
const $ = <T extends Element = HTMLElement>(el: Element, selector: string) => el.shadowRoot!.querySelector(selector) as T;

/** nlerp − slerp in degrees over u = 0, 1/80, …, 1, through the core (short way: both under 180°). */
function coreDifferences(from: Quaternion, to: Quaternion): { u: number; d: number }[] {
  return Array.from({ length: 81 }, (_, i) => {
    const u = i / 80;
    return { u, d: toDegrees(from.angleTo(nlerp(from, to, u))) - toDegrees(from.angleTo(slerp(from, to, u))) };
  });
}

describe('<quatlab-slerp> compare: the difference shows', () => {
  for (const [to, name] of [['axis 0 0 1 angle 90deg', 'a quarter turn'], ['axis 1 1 0 angle 150deg', '150°'], ['axis 0 1 0 angle 45deg', '45°']] as const) {
    it(`${name}: the difference curve spans its panel, and the words give the core's largest differences`, async () => {
      const el = await widget({ from: '1 0 0 0', to, compare: 'nlerp' });
      const q2 = el.to;
      const samples = coreDifferences(Quaternion.identity(), q2);
      const ahead = samples.reduce((a, b) => (b.d > a.d ? b : a));
      const behind = samples.reduce((a, b) => (b.d < a.d ? b : a));
      expect(ahead.d, 'the core: nlerp runs ahead somewhere').toBeGreaterThan(0.05);
      expect(behind.d, 'the core: and falls behind').toBeLessThan(-0.05);
      const text = $(el, '.plot-difference').textContent!;
      const one = (x: number) => String(Number(x.toFixed(x >= 0.995 ? 1 : 2)));
      expect(text).toContain(`falls behind slerp by up to ${one(-behind.d)}° (at u ≈ ${behind.u.toFixed(2)})`);
      expect(text).toContain(`runs ahead by up to ${one(ahead.d)}° (at u ≈ ${ahead.u.toFixed(2)})`);
      // On screen: the difference curve is tall, though the two angle curves nearly coincide.
      const box = $(el, '.plot path.difference').getBoundingClientRect();
      const panel = $(el, '.plot svg').getBoundingClientRect();
      // The difference panel is 72 of the plot's 232 units high.
      expect(box.height, 'the difference curve spans most of its panel').toBeGreaterThan(0.6 * (72 / 232) * panel.height);
      expect(box.height, 'and is tens of pixels tall').toBeGreaterThan(30);
      // Its scale is labelled and holds the largest difference.
      const scale = Number(/^\+([\d.]+)°$/.exec([...el.shadowRoot!.querySelectorAll('.plot text')].map((t) => t.textContent!).find((t) => t.startsWith('+'))!)![1]);
      expect(scale).toBeGreaterThanOrEqual(Math.max(ahead.d, -behind.d));
      expect(scale).toBeLessThan(1.6 * Math.max(ahead.d, -behind.d));
    });
  }

  it('close orientations: says the two nearly agree', async () => {
    const el = await widget({ from: '1 0 0 0', to: 'axis 0 0 1 angle 2deg', compare: 'nlerp' });
    expect($(el, '.plot-difference').textContent).toContain('differ by less than 0.05°');
  });
});

describe('<quatlab-slerp> labels q₁ and q₂', () => {
  const pairs: [string, string, string][] = [
    ['1 0 0 0', 'axis 0 0 1 angle 90deg', 'a quarter turn'],
    ['1 0 0 0', 'axis 0 0 1 angle 20deg', 'close: 20°'],
    ['1 0 0 0', 'axis 0 0 1 angle 4deg', 'very close: 4°'],
    ['axis 1 0 0 angle 30deg', 'axis 0 1 1 angle 170deg', 'far apart'],
    ['1 0 0 0', '1 0 0 0', 'the same'],
  ];
  for (const [from, to, name] of pairs) {
    it(`${name}: the labels cover neither each other, nor a dot, nor the axes and their letters x, y, z, and stay by their ends`, async () => {
      const el = await widget({ from, to, compare: 'nlerp' });
      for (const turn of ['', 'ArrowLeft', 'ArrowUp', 'ArrowRight']) {
        if (turn) {
          const canvas = $(el, 'canvas');
          for (let i = 0; i < 6; i++) canvas.dispatchEvent(new KeyboardEvent('keydown', { key: turn, bubbles: true }));
          await frames(2);
        }
        const { labels, dots, axisLabels, lines, leaders } = el.labelBoxes!;
        expect(labels[0].w, 'the labels have a size').toBeGreaterThan(5);
        expect(axisLabels.length, "the axes' letters x, y, z").toBe(3);
        expect(lines.length, 'the axes').toBeGreaterThanOrEqual(3);
        if (from !== to) expect(boxesOverlap(labels[0], labels[1]), `${turn}: q₁ and q₂ overlap`).toBe(false);
        for (const [i, label] of labels.entries()) {
          dots.forEach((d, k) => expect(boxCoversDisc(label, d), `${turn}: label ${i + 1} covers dot ${k}`).toBe(false));
          axisLabels.forEach((a, k) => expect(boxesOverlap(label, a), `${turn}: label ${i + 1} covers the axis letter ${'xyz'[k]}`).toBe(false));
          expect(lines.filter((l) => boxCrossesSegment(label, l)).length, `${turn}: label ${i + 1} lies across an axis`).toBe(0);
          // Still next to its end: within a few label sizes of the first or last dot (a little farther with a leader line from it).
          const end = i === 0 ? dots[0] : dots[10];
          const leader = leaders[i];
          expect(Math.hypot(label.x - end.x, label.y - end.y), `${turn}: label ${i + 1} by its end`).toBeLessThan((leader ? 4 : 3) * Math.hypot(label.w, label.h));
          if (leader) {
            expect(Math.hypot(leader.a.x - end.x, leader.a.y - end.y), `${turn}: label ${i + 1}'s leader starts at its end`).toBeLessThan(end.r + 4);
            if (from !== to) expect(boxCrossesSegment(labels[1 - i], leader), `${turn}: label ${i + 1}'s leader crosses the other label`).toBe(false);
          }
        }
      }
    });
  }
});

describe('<quatlab-hypersphere> labels', () => {
  type Labelled = HTMLElement & {
    labelBoxes?: { labels: Box[]; dots: Disc[]; names: string[] };
    labelLeaders: { label: Box; leader: Segment }[];
    curveSegments: Segment[];
    points?: unknown;
  };
  const cases: [Record<string, string>, string][] = [
    [{ from: '1 0 0 0', to: 'axis 0 1 1 angle 120deg', u: '0.4' }, 'slerp from 1 (q₁ and 1 at one place)'],
    [{ from: '1 0 0 0', to: 'axis 0 0 1 angle 10deg', u: '0.5' }, 'slerp between close ends'],
    [{ mode: 'left', u: '0.6' }, 'left multiplication'],
    [{ mode: 'double-cover', angle: '90deg' }, 'double cover'],
    // The docs page's first widget: q₁, −q₂ and i were crowded together, −q₁ lay on the dashed circle.
    [{ from: 'axis 1 0 0 angle 60deg', to: 'axis 0 1 1 angle 150deg', u: '0.4' }, "hypersphere.html's first widget"],
  ];
  for (const [attributes, name] of cases) {
    it(`${name}: the labels (the axes' 1, i, j, k too) cover neither each other, nor a point, nor a great circle or arc; a leader line where one must go farther`, async () => {
      const el = await mount<Labelled>('quatlab-hypersphere', attributes, (e) => e.points);
      for (const turn of ['', 'ArrowLeft', 'ArrowUp']) {
        if (turn) {
          const canvas = el.shadowRoot!.querySelector('canvas')!;
          for (let i = 0; i < 4; i++) canvas.dispatchEvent(new KeyboardEvent('keydown', { key: turn, bubbles: true }));
          await frames(2);
        } else await frames(2);
        const { labels, dots, names } = el.labelBoxes!;
        expect(labels.length, 'several labels are shown').toBeGreaterThan(3);
        expect(names, 'the axis labels are laid out with the others').toEqual(expect.arrayContaining(['1', 'i', 'j', 'k']));
        labels.forEach((a, i) =>
          labels.forEach((b, j) => {
            if (i < j) expect(boxesOverlap(a, b, 2), `${turn}: labels ${names[i]} and ${names[j]} overlap (or touch)`).toBe(false);
          }),
        );
        labels.forEach((label, i) => dots.forEach((d, k) => expect(boxCoversDisc(label, d), `${turn}: label ${names[i]} covers point ${names[k]}`).toBe(false)));
        const curves = el.curveSegments;
        expect(curves.length, 'the great circles are there').toBeGreaterThan(100);
        labels.forEach((label, i) => expect(curves.filter((c) => boxCrossesSegment(label, c)).length, `${turn}: label ${names[i]} lies across a curve`).toBe(0));
        // A label is by its point, or joined to it by a short leader crossing no other label or point.
        const leaders = el.labelLeaders;
        labels.forEach((label, i) => {
          const leader = leaders.find((l) => l.label.x === label.x && l.label.y === label.y)?.leader;
          const far = Math.hypot(label.x - dots[i].x, label.y - dots[i].y);
          expect(far, `${turn}: label ${names[i]} near its point`).toBeLessThan((leader ? 4 : 2) * Math.hypot(label.w, label.h));
          if (!leader) return;
          expect(Math.hypot(leader.a.x - dots[i].x, leader.a.y - dots[i].y), `${turn}: ${names[i]}'s leader starts at its point`).toBeLessThan(dots[i].r + 4);
          labels.forEach((other, j) => {
            if (j !== i) expect(boxCrossesSegment(other, leader), `${turn}: ${names[i]}'s leader crosses label ${names[j]}`).toBe(false);
          });
        });
      }
    });
  }
});
