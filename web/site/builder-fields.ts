// The "Build a widget" page's form, read from custom-elements.json (the published description
// of every attribute): what kind of field each attribute gets, and the texts the page hands
// out (the HTML snippet, the packaged page). Pure: no DOM, so Node tests read the real
// manifest through it.

/** An attribute as custom-elements.json describes it (`type` and `default` where a manifest has them). */
export interface ManifestAttribute {
  name: string;
  description?: string;
  default?: string;
  type?: { text?: string };
}

/** What the form shows for one attribute. */
export type Field =
  | { kind: 'text'; name: string; description: string; default?: string }
  | { kind: 'boolean'; name: string; description: string }
  | { kind: 'enum'; name: string; description: string; values: string[]; default?: string }
  | { kind: 'tokens'; name: string; description: string; values: string[] };

/** A value as the descriptions quote one: a word such as `final` or `"half-angle"`. */
const WORD = /^[a-z][a-z0-9-]*$/;

/** `text` without its (parenthesized) asides, nested or not. */
function withoutAsides(text: string): string {
  let out = text;
  for (let before = ''; before !== out; ) {
    before = out;
    out = out.replace(/\([^()]*\)/g, '');
  }
  return out;
}

/** The quoted words (`a`, `"b"`) of the first sentence of `text`, asides left out. */
function quotedWords(text: string): string[] {
  const sentence = withoutAsides(text).split(/\.(?:\s|$)/)[0];
  const words = [...sentence.matchAll(/`"?([^`"]*)"?`/g)].map((m) => m[1]).filter((w) => WORD.test(w));
  return [...new Set(words)];
}

/** The values a manifest type such as `'a' | 'b'` names, if it names only string literals. */
function typeValues(type: string | undefined): string[] | undefined {
  if (!type) return undefined;
  const parts = type.split('|').map((p) => p.trim());
  const values = parts.map((p) => /^(['"])([^'"]*)\1$/.exec(p)?.[2]);
  return values.every((v): v is string => v !== undefined) && values.length > 1 ? values : undefined;
}

/** The default the description names: `Default `0 0 1`.`, `Default 4.`, `` `"hamilton"` (…, default) ``. */
export function describedDefault(description: string): string | undefined {
  const marked = /`"?([^`"]+)"?`\s*\((?:default\b|[^()]*[,;]\s*default\))/.exec(description);
  if (marked) return marked[1];
  const stated = /\bDefault:?\s+(?:`"?([^`"]+)"?`|([\w+-]+(?:\.\d+)?)\.(?:\s|$))/.exec(description);
  return stated ? (stated[1] ?? stated[2]) : undefined;
}

/** The form field of one attribute. */
export function fieldOf(attribute: ManifestAttribute): Field {
  const { name } = attribute;
  const description = attribute.description ?? '';
  const fallback = attribute.default?.replace(/^(['"])(.*)\1$/, '$2') ?? describedDefault(description);
  const typed = typeValues(attribute.type?.text);
  if (attribute.type?.text === 'boolean' || /^\(boolean\)/.test(description)) return { kind: 'boolean', name, description };
  const list = /\ba list of:\s*([^]*)$/.exec(description);
  if (list) {
    const values = quotedWords(list[1]);
    if (values.length) return { kind: 'tokens', name, description, values };
  }
  if (typed) return { kind: 'enum', name, description, values: typed, default: fallback };
  // Values named first (`"rotate"` (default), `"compose"` …) or as "one of `a`, `b` …".
  const first = /^\s*(?:one of\s+)?`"?([^`"]*)"?`/.exec(description);
  if (first && WORD.test(first[1])) return { kind: 'enum', name, description, values: quotedWords(description), default: fallback };
  return { kind: 'text', name, description, default: fallback };
}

/** The attributes a form's values give: the fields left empty are left out. */
export type Attributes = Record<string, string>;

const escapeAttribute = (s: string) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
const escapeText = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** What readers without JavaScript see inside the tag. */
export const FALLBACK_TEXT = 'This widget needs JavaScript.';

/** The script a page loads: the classic bundle, which also works from a file opened on disk. */
export const SNIPPET_SCRIPT = 'quatlab-embed-classic.js';

/** `<tag a="…" b>fallback</tag>` (an empty value is written as a bare attribute). */
export function elementHtml(tag: string, attributes: Attributes): string {
  const attrs = Object.entries(attributes).map(([name, value]) => (value === '' ? ` ${name}` : ` ${name}="${escapeAttribute(value)}"`)).join('');
  return `<${tag}${attrs}>${FALLBACK_TEXT}</${tag}>`;
}

/** The HTML snippet for a page: one script tag and the element. */
export function snippetHtml(tag: string, attributes: Attributes): string {
  return `<script src="${SNIPPET_SCRIPT}"></script>\n${elementHtml(tag, attributes)}`;
}

/**
 * The page that goes into the SCORM package: the snippet in a page of its own, titled. The
 * same text given to `npx quatlab scorm` (with the same title and mastery) makes the same zip.
 */
export function scormPageHtml(title: string, tag: string, attributes: Attributes): string {
  const t = escapeText(title);
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>${t}</title>
</head>
<body>
<h1>${t}</h1>
${snippetHtml(tag, attributes)}
</body>
</html>
`;
}
