// The "Build a widget" page: a form for every attribute of the chosen element, read from
// custom-elements.json (builder-fields.ts); the live preview is the element itself, so its
// own alert is the validation (shown beside the form, the fields it names marked invalid);
// the snippet, the iframe code and the link (share.ts, as the elements' own Copy buttons
// make them); and a SCORM zip built here with buildScormPackage from the bytes of the embed
// bundle and the bridge that the site build copies beside the page (builder-files.mjs).
import { ELEMENT_REGISTRY, elementByWidget, type ElementRecord } from '../src/elements/registry.js';
import { WIDGET_PARAM, embedCode, embedUrl } from '../src/elements/shared/share.js';
import { BRIDGE_FILE, DEFAULT_MASTERY, EMBED_FILE, buildScormPackage, pageMastery, type ScormVersion } from '../src/scorm/package.js';
import { fieldOf, scormPageHtml, snippetHtml, type Attributes, type Field, type ManifestAttribute } from './builder-fields.js';

const FILES = './builder-files/';
/** The events that report a score: an element firing one can go into an LMS. */
const SCORING_EVENTS = ['quatlab-answer', 'quatlab-set-complete'];
const SCORM_LAUNCH = 'index.html';

interface Declaration { tagName: string; description?: string; attributes?: ManifestAttribute[]; events?: { name: string }[] }

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const chooser = $<HTMLSelectElement>('element');
const form = $<HTMLFormElement>('fields');
const problems = $<HTMLParagraphElement>('problems');
const previewBox = $<HTMLDivElement>('preview');

let declarations = new Map<string, Declaration>();
let record: ElementRecord;
let fields: Field[] = [];
let preview: HTMLElement | undefined;
let alertWatch: MutationObserver | undefined;

/** A description with its `code` spans, as text nodes (never parsed as HTML). */
function describe(target: HTMLElement, text: string): void {
  target.replaceChildren(...text.split('`').map((part, i) => {
    if (i % 2 === 0) return document.createTextNode(part);
    const code = document.createElement('code');
    code.textContent = part;
    return code;
  }));
}

const controlId = (name: string) => `attr-${name}`;

/** The form's part for one field: a labelled control and the attribute's description. */
function fieldBox(field: Field, value: string | null): HTMLElement {
  const doc = document.createElement('p');
  doc.className = 'field-doc';
  doc.id = `doc-${field.name}`;
  describe(doc, field.description);
  if (field.kind === 'tokens') {
    const set = document.createElement('fieldset');
    set.className = 'tokens';
    set.dataset.attribute = field.name;
    set.setAttribute('aria-describedby', doc.id);
    const legend = document.createElement('legend');
    legend.textContent = field.name;
    const chosen = new Set((value ?? '').toLowerCase().split(/[\s,]+/));
    set.append(legend, ...field.values.map((token) => {
      const label = document.createElement('label');
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.value = token;
      box.checked = chosen.has(token);
      label.append(box, ` ${token}`);
      return label;
    }), doc);
    return set;
  }
  const box = document.createElement('div');
  box.className = 'field';
  box.dataset.attribute = field.name;
  const label = document.createElement('label');
  label.htmlFor = controlId(field.name);
  label.textContent = field.name;
  let control: HTMLInputElement | HTMLSelectElement;
  if (field.kind === 'enum') {
    control = document.createElement('select');
    const unset = new Option(field.default ? `default (${field.default})` : 'not set', '');
    control.append(unset, ...field.values.map((v) => new Option(v, v)));
    // A value the manifest does not name (from a link) is kept, so the element can say what is wrong with it.
    if (value && !field.values.includes(value)) control.append(new Option(value, value));
    control.value = value ?? '';
  } else if (field.kind === 'boolean') {
    control = document.createElement('input');
    control.type = 'checkbox';
    control.checked = value !== null;
    label.className = 'check';
  } else {
    control = document.createElement('input');
    control.type = 'text';
    control.spellcheck = false;
    control.autocomplete = 'off';
    if (field.default) control.placeholder = field.default;
    control.value = value ?? '';
  }
  control.id = controlId(field.name);
  control.setAttribute('aria-describedby', doc.id);
  if (field.kind === 'boolean') box.append(control, ' ', label, doc);
  else box.append(label, control, doc);
  return box;
}

/** The attributes the form gives now: the fields left empty are left out. */
function formAttributes(): Attributes {
  const out: Attributes = {};
  for (const field of fields) {
    if (field.kind === 'tokens') {
      const tokens = [...form.querySelectorAll<HTMLInputElement>(`fieldset[data-attribute="${field.name}"] input:checked`)].map((b) => b.value);
      if (tokens.length) out[field.name] = tokens.join(' ');
      continue;
    }
    const control = document.getElementById(controlId(field.name)) as HTMLInputElement | HTMLSelectElement | null;
    if (!control) continue;
    if (control instanceof HTMLInputElement && control.type === 'checkbox') {
      if (control.checked) out[field.name] = '';
    } else if (control.value !== '') out[field.name] = control.value;
  }
  return out;
}

/** The element's own alert, beside the form; the fields it names (`name="…": …`) marked invalid. */
function showProblems(): void {
  const text = preview?.shadowRoot?.querySelector('[role="alert"]')?.textContent ?? '';
  problems.textContent = text ? `The widget says: ${text}` : '';
  const named = new Set(text.split(' · ').map((part) => /^([a-z][a-z0-9-]*)="/.exec(part)?.[1]).filter(Boolean));
  for (const field of fields) {
    const controls = field.kind === 'tokens'
      ? [...form.querySelectorAll<HTMLInputElement>(`fieldset[data-attribute="${field.name}"] input`)]
      : [document.getElementById(controlId(field.name))].filter((c) => c !== null);
    for (const control of controls) {
      const describedBy = [`doc-${field.name}`, ...(named.has(field.name) ? ['problems'] : [])].join(' ');
      control.setAttribute('aria-describedby', describedBy);
      if (named.has(field.name)) control.setAttribute('aria-invalid', 'true');
      else control.removeAttribute('aria-invalid');
    }
  }
}

/** The preview's attributes made the form's, and everything that is copied from them. */
function update(): void {
  const attributes = formAttributes();
  if (preview) {
    for (const field of fields) {
      const value = attributes[field.name];
      if (value === undefined) preview.removeAttribute(field.name);
      else if (preview.getAttribute(field.name) !== value) preview.setAttribute(field.name, value);
    }
  }
  $<HTMLTextAreaElement>('snippet').value = snippetHtml(record.tag, attributes);
  $<HTMLTextAreaElement>('embed-code').value = embedCode(record.tag, attributes);
  $<HTMLTextAreaElement>('permalink').value = embedUrl(record.tag, attributes);
  $<HTMLTextAreaElement>('scorm-page').value = scormPageHtml(scormTitle(), record.tag, attributes);
  // This page's own address keeps the widget too (the query embed.html reads): a reload or a bookmark comes back to it.
  const query = new URLSearchParams({ [WIDGET_PARAM]: record.widget, ...attributes });
  history.replaceState(null, '', `?${query}`);
  $<HTMLSpanElement>('copy-status').textContent = '';
  showProblems();
}

/** Shows the form and a fresh preview of `widget`, with the values of `values` (a query). */
function choose(widget: string, values: URLSearchParams = new URLSearchParams()): void {
  record = elementByWidget(widget) ?? ELEMENT_REGISTRY[0];
  chooser.value = record.widget;
  const declaration = declarations.get(record.tag);
  const about = $<HTMLParagraphElement>('element-about');
  describe(about, (declaration?.description ?? '').split('\n\n')[0].replace(/\s+/g, ' '));
  // The old controls go first: a control removed while edited fires a change, read with the old fields.
  const next = (declaration?.attributes ?? []).map(fieldOf);
  form.replaceChildren(...next.map((f) => fieldBox(f, values.get(f.name))));
  fields = next;
  alertWatch?.disconnect();
  preview = document.createElement(record.tag);
  preview.textContent = 'This widget needs JavaScript.';
  previewBox.replaceChildren(preview);
  const alert = preview.shadowRoot?.querySelector('[role="alert"]');
  alertWatch = new MutationObserver(showProblems);
  if (alert) alertWatch.observe(alert, { childList: true, characterData: true, subtree: true });
  const scores = (declaration?.events ?? []).some((e) => SCORING_EVENTS.includes(e.name));
  $<HTMLButtonElement>('scorm-download').disabled = !scores;
  $<HTMLParagraphElement>('scorm-note').textContent = scores ? '' : `A ${record.navTitle.toLowerCase()} widget reports no score: choose an exercise or an exercise set to make a SCORM package.`;
  $<HTMLSpanElement>('scorm-status').textContent = '';
  update();
}

// ---- copying ----

async function copy(id: string, label: string): Promise<void> {
  const source = $<HTMLTextAreaElement>(id);
  const status = $<HTMLSpanElement>('copy-status');
  try {
    await navigator.clipboard.writeText(source.value);
    status.textContent = `${label} copied.`;
  } catch {
    // No clipboard here (no permission, not a secure context): the text is selected to copy by hand.
    source.focus();
    source.select();
    status.textContent = `${label} selected: copy it with Ctrl+C (⌘C on a Mac).`;
  }
}

// ---- the SCORM package ----

const scormTitle = () => $<HTMLInputElement>('scorm-title').value.trim() || 'Quaternion exercises';

let runtime: Promise<Record<string, Uint8Array>> | undefined;
/** The embed bundle and the bridge, as the site build copied them from dist/ (fetched once, from this site). */
function runtimeFiles(): Promise<Record<string, Uint8Array>> {
  runtime ??= Promise.all([EMBED_FILE, BRIDGE_FILE].map(async (name) => {
    const response = await fetch(`${FILES}${name}`);
    if (!response.ok) throw new Error(`${name} is missing beside this page (the server answers ${response.status})`);
    return [name, new Uint8Array(await response.arrayBuffer())] as const;
  })).then(Object.fromEntries, (error: unknown) => {
    runtime = undefined;
    throw error;
  });
  return runtime;
}

async function downloadScorm(): Promise<void> {
  const status = $<HTMLSpanElement>('scorm-status');
  const masteryBox = $<HTMLInputElement>('scorm-mastery');
  const version = (document.querySelector<HTMLInputElement>('input[name="scorm-version"]:checked')?.value ?? '1.2') as ScormVersion;
  const title = scormTitle();
  const page = scormPageHtml(title, record.tag, formAttributes());
  // As the command decides: the mastery given, else the set's mastery attribute, else 0.8.
  const typed = masteryBox.value.trim();
  const mastery = typed === '' ? (pageMastery(page) ?? DEFAULT_MASTERY) : Number(typed);
  if (!Number.isFinite(mastery) || mastery < 0 || mastery > 1 || (typed === '' && masteryBox.validity.badInput)) {
    masteryBox.setAttribute('aria-invalid', 'true');
    status.textContent = `Mastery ${typed || masteryBox.validationMessage}: give a share of the marks from 0 to 1, such as 0.8.`;
    return;
  }
  masteryBox.removeAttribute('aria-invalid');
  status.textContent = 'Building the package…';
  try {
    const zip = buildScormPackage({ page, files: await runtimeFiles(), version, title, mastery, launch: SCORM_LAUNCH });
    const name = `${title.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '') || 'quatlab'}-scorm-${version}.zip`;
    const link = document.createElement('a');
    link.href = URL.createObjectURL(new Blob([zip as BlobPart], { type: 'application/zip' }));
    link.download = name;
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(link.href), 60_000);
    status.textContent = `Downloaded ${name} (${Math.round(zip.length / 1024)} KB): SCORM ${version === '1.2' ? '1.2' : '2004 4th Edition'}, "${title}", mastery ${mastery}.`;
  } catch (error) {
    status.textContent = `Not built: ${error instanceof Error ? error.message : String(error)}`;
  }
}

// ---- start ----

async function start(): Promise<void> {
  chooser.append(...ELEMENT_REGISTRY.map((e) => new Option(`${e.navTitle} (<${e.tag}>)`, e.widget)));
  try {
    const response = await fetch(`${FILES}custom-elements.json`);
    if (!response.ok) throw new Error(`the server answers ${response.status}`);
    const manifest = (await response.json()) as { modules: { declarations?: Declaration[] }[] };
    declarations = new Map(manifest.modules.flatMap((m) => m.declarations ?? []).map((d) => [d.tagName, d]));
  } catch (error) {
    problems.textContent = `The description of the widgets (custom-elements.json) could not be loaded: ${error instanceof Error ? error.message : String(error)}`;
    return;
  }
  // The preview's alert is in its shadow root, which the element makes once it is defined.
  await Promise.all(ELEMENT_REGISTRY.map((e) => customElements.whenDefined(e.tag)));
  const query = new URLSearchParams(location.search);
  choose(query.get(WIDGET_PARAM) ?? 'exercise', query);
  chooser.addEventListener('change', () => choose(chooser.value));
  form.addEventListener('input', update);
  form.addEventListener('change', update);
  form.addEventListener('submit', (event) => event.preventDefault());
  for (const button of document.querySelectorAll<HTMLButtonElement>('button[data-copy]')) {
    button.addEventListener('click', () => copy(button.dataset.copy!, button.textContent!.replace(/^Copy /, '').replace(/^./, (c) => c.toUpperCase())));
  }
  $<HTMLInputElement>('scorm-title').addEventListener('input', update);
  $<HTMLButtonElement>('scorm-download').addEventListener('click', () => void downloadScorm());
}

void start();
