// quatlab's widgets in JupyterLab 4, as a user runs them: the built wheel installed into
// a venv, JupyterLab started, a notebook run cell by cell in Chromium (JupyterLab's own
// commands, through window.jupyterapp), the widgets' shadow DOM read through the page.
import fs from 'node:fs';
import path from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ELEMENT_REGISTRY } from '../../web/src/elements/registry.js';
import { type Lab, browser, newPage, notebook, pythonWithWheel, startLab, tmpDir } from './jupyter.js';

const CELLS = [
  // 0: every widget class (one per registered element), and the ones the test talks to.
  `import json, quatlab
every = [getattr(quatlab, name)() for name in quatlab._elements.__all__]
r = quatlab.Rotation(axis=(0, 0, 1), angle="90deg", vector=(1, 0, 0))
ex = quatlab.Exercise(type="multiply", seed=7, hide="new share")
answers = []
ex.on_answer(answers.append)
display(*every, r, ex)`,
  // 1: a trait set from Python, and an element method called from Python
  'r.angle = "45deg"\nex.submit("2 - i")',
  // 2: what reached Python from the page
  'print("STATE", json.dumps({"answers": answers, "last": ex.last_answer, "quaternion": r.quaternion, "current": next(w for w in every if isinstance(w, quatlab.Slerp)).current}))',
  // 3: what Python refuses itself, and what it leaves to the element
  `try:
    r.mode = "spin"
except ValueError as e:
    print("REFUSED", e)
r.axis = "0 0 0"`,
  // 4: thirty widgets
  'many = [quatlab.Rotation(angle=f"{12 * i}deg") for i in range(30)]\ndisplay(*many)',
];

let lab: Lab;
let chromium: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  const { bin } = pythonWithWheel();
  const dir = tmpDir('lab');
  fs.writeFileSync(path.join(dir, 'widgets.ipynb'), notebook(CELLS));
  lab = await startLab(dir, bin);
  chromium = await browser();
  ({ page, errors } = await newPage(chromium));
  await page.goto(lab.url('/lab/tree/widgets.ipynb'));
  await page.waitForFunction(() => {
    const panel = (window as any).jupyterapp?.shell.currentWidget;
    return panel?.sessionContext?.session?.kernel?.status === 'idle' && panel.content.widgets.length === 5;
  }, null, { timeout: 120_000 });
});

afterAll(async () => {
  await chromium?.close();
  await lab?.stop();
  if (lab) fs.rmSync(lab.dir, { recursive: true, force: true });
});

/** Runs cell `i` of the open notebook and resolves when the kernel has run it. */
async function runCell(i: number): Promise<void> {
  await page.evaluate(async (index) => {
    const app = (window as any).jupyterapp;
    const panel = app.shell.currentWidget;
    panel.content.activeCellIndex = index;
    await app.commands.execute('notebook:run-cell');
  }, i);
  await page.waitForFunction(() => (window as any).jupyterapp.shell.currentWidget.sessionContext.session.kernel.status === 'idle');
}

async function deleteCell(i: number): Promise<void> {
  await page.evaluate(async (index) => {
    const app = (window as any).jupyterapp;
    app.shell.currentWidget.content.activeCellIndex = index;
    await app.commands.execute('notebook:delete-cell');
  }, i);
}

const outputText = (i: number) => page.evaluate((index) => (window as any).jupyterapp.shell.currentWidget.content.widgets[index].node.querySelector('.jp-OutputArea')?.textContent ?? '', i);
const live = () => page.evaluate(() => (globalThis as any)[Symbol.for('quatlab.notebook')]?.live() ?? 0);

/**
 * The quatlab elements of `tags` shown in outputs, in the light DOM only (XPath does not enter
 * shadow roots, where a CSS locator would also find the exercises inside an exercise set).
 */
const inOutputs = (...tags: string[]) =>
  page.locator(`xpath=//*[contains(concat(' ', normalize-space(@class), ' '), ' jp-OutputArea ')]//*[${tags.map((t) => `self::${t}`).join(' or ')}]`);
/** Every quatlab element shown in outputs. */
const shown = () => inOutputs(...ELEMENT_REGISTRY.map((e) => e.tag));

/** Non-transparent pixels of an element's 3D view (null: it has none); views draw only when on screen. */
const pixels = (element: ReturnType<Page['locator']>) => element.evaluate((e) => {
  const canvas = e.shadowRoot?.querySelector('canvas');
  if (!canvas) return null;
  if (!canvas.width) return 0;
  const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
  let n = 0;
  for (let k = 3; k < data.length; k += 4) if (data[k] > 0) n++;
  return n;
});

describe('quatlab widgets in JupyterLab 4', () => {
  it('shows every element from Python, with its 3D view drawn', async () => {
    await runCell(0);
    await expect.poll(live, { timeout: 60_000 }).toBe(ELEMENT_REGISTRY.length + 2);
    const tags = await shown().evaluateAll((all) => all.map((e) => e.tagName.toLowerCase()));
    for (const { tag } of ELEMENT_REGISTRY) expect(tags, `<${tag}> is shown`).toContain(tag);
    let views = 0;
    for (let i = 0; i < tags.length; i++) {
      const element = shown().nth(i);
      if ((await pixels(element)) === null) continue;
      views++;
      await element.scrollIntoViewIfNeeded();
      await expect.poll(() => pixels(element), { timeout: 30_000, message: `the 3D view of ${tags[i]} drawn` }).toBeGreaterThan(500);
    }
    expect(views, 'the rotation, slerp and hypersphere views at least').toBeGreaterThanOrEqual(3);
    await shown().first().evaluate((e) => e.scrollIntoView({ block: 'start' }));
    await page.waitForTimeout(300);
    await page.screenshot({ path: path.join(process.env.QUATLAB_SCREENSHOTS ?? lab.dir, 'jupyterlab.png') });
  });

  it('turns the view when Python sets a trait', async () => {
    const rotation = inOutputs('quatlab-rotation').nth(1);
    const angle = () => rotation.evaluate((e) => e.getAttribute('angle'));
    expect(await angle()).toBe('90deg');
    await runCell(1);
    await expect.poll(angle).toBe('45deg');
    // The element's own reading of it: q = (cos 22.5°, 0, 0, sin 22.5°).
    await expect.poll(() => rotation.evaluate((e) => (e as any).quaternion?.w)).toBeCloseTo(Math.cos(Math.PI / 8), 6);
  });

  it('brings an answer typed into an exercise, and a change made in the view, to Python', async () => {
    const exercise = inOutputs('quatlab-exercise').last();
    await exercise.locator('input').first().fill('1 + 2i');
    await exercise.locator('button[part="check"]').click();
    const rotation = inOutputs('quatlab-rotation').nth(1);
    await rotation.locator('input[name="angle-number"]').fill('60');
    await page.waitForTimeout(500);
    await runCell(2);
    const text = await outputText(2);
    const state = JSON.parse(text.slice(text.indexOf('STATE') + 6));
    expect(state.answers, 'on_answer called for ex.submit() and for the typed answer').toHaveLength(2);
    expect(state.answers.map((a: { attempts: number }) => a.attempts)).toEqual([1, 2]);
    expect(state.last).toEqual(state.answers[1]);
    expect(state.last).toMatchObject({ type: 'multiply', seed: 7, correct: false });
    expect(state.last.score).toBeTypeOf('number');
    expect(state.current, "the slerp's current orientation, a property read back").toEqual([1, 0, 0, 0]);
    const [w, x, y, z] = state.quaternion.split(' ').map(Number);
    expect([w, x, y, z].map((n: number) => Number(n.toFixed(6)))).toEqual([Number(Math.cos(Math.PI / 6).toFixed(6)), 0, 0, 0.5]);
  });

  it('refuses a mode the element does not have with a ValueError naming the trait; a zero axis gets the element\'s alert', async () => {
    await runCell(3);
    expect(await outputText(3)).toContain("REFUSED Rotation.mode: 'spin' is not one of 'rotate', 'compose' or 'half-angle'");
    const rotation = inOutputs('quatlab-rotation').nth(1);
    await expect.poll(() => rotation.evaluate((e) => e.shadowRoot!.querySelector('[role="alert"]')!.textContent ?? '')).toMatch(/axis/i);
  });

  it('keeps one WebGL context for 30 more widgets, and leaves none behind when cells are re-run and deleted', async () => {
    await runCell(4);
    await expect.poll(live, { timeout: 90_000 }).toBe(ELEMENT_REGISTRY.length + 2 + 30);
    expect(await page.evaluate(() => (window as any).__webglContexts), 'one WebGL context').toBe(1);
    await runCell(0); // re-run: its old widgets go
    await expect.poll(live, { timeout: 60_000 }).toBe(ELEMENT_REGISTRY.length + 2 + 30);
    await deleteCell(4);
    await expect.poll(live, { timeout: 30_000 }).toBe(ELEMENT_REGISTRY.length + 2);
    await deleteCell(0);
    await expect.poll(live, { timeout: 30_000 }).toBe(0);
    expect(await page.evaluate(() => [...document.querySelectorAll('*')].some((e) => e.tagName.startsWith('QUATLAB-'))), 'no element left').toBe(false);
    expect(await page.evaluate(() => (window as any).__webglContexts), 'still one WebGL context').toBe(1);
    expect(await page.evaluate(() => (window as any).__quatlabDefines), 'each element defined once for 36 widgets and a re-run').toBe(ELEMENT_REGISTRY.length);
    // No frame loop left: once JupyterLab is idle, nobody asks for animation frames.
    await page.waitForTimeout(1500);
    const before = await page.evaluate(() => (window as any).__frames);
    await page.waitForTimeout(1000);
    expect(await page.evaluate(() => (window as any).__frames) - before, 'animation frames asked for in 1 s').toBe(0);
    expect(errors.filter((e) => /quatlab/i.test(e)), 'no quatlab error in the console').toEqual([]);
  });
});
