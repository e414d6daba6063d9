// Which KaTeX font file draws each character of a formula, as a browser decides it: KaTeX's
// HTML marks the font of each symbol with classes (mathnormal, mathbf, delimsizing size2, …),
// and katex.css turns those into font-family, -weight and -style, which its @font-face rules
// turn into a file. The rules are read from katex.css itself, so a KaTeX update that moves a
// symbol to another font is followed. Used by katex-glyphs.test.ts.
import { readFileSync } from 'node:fs';
import katex from 'katex';

const css = readFileSync(new URL('../../node_modules/katex/dist/katex.css', import.meta.url), 'utf8').replace(/\/\*[\s\S]*?\*\//g, '');

interface Font { family?: string; weight?: string; style?: string }
/** One compound selector (`span`, `.delimsizing.size1`) and how it joins the one before. */
interface Compound { tag?: string; classes: string[]; child: boolean }
interface Rule { selector: Compound[]; specificity: number; order: number; font: Font }

function parseSelector(text: string): Compound[] {
  const out: Compound[] = [];
  let child = false;
  for (const token of text.trim().split(/\s+/)) {
    if (token === '>') { child = true; continue; }
    const [tag, ...classes] = token.split('.');
    out.push({ tag: tag || undefined, classes, child });
    child = false;
  }
  return out;
}

const weightOf = (w: string) => (w === 'bold' || w === '700' ? '700' : '400');
const RULES: Rule[] = [];
const FACES: { font: Required<Font>; file: string }[] = [];
for (const [, selectors, body] of css.matchAll(/([^{}]+)\{([^{}]*)\}/g)) {
  const decl = (name: string) => new RegExp(`(?:^|;)\\s*${name}\\s*:\\s*([^;]+)`).exec(body)?.[1].trim().replace(/["']/g, '');
  if (selectors.trim() === '@font-face') {
    const file = /fonts\/KaTeX_([\w-]+)\.woff2/.exec(body)?.[1];
    if (file) FACES.push({ font: { family: decl('font-family')!, weight: weightOf(decl('font-weight') ?? 'normal'), style: decl('font-style') ?? 'normal' }, file });
    continue;
  }
  const font: Font = {};
  const shorthand = decl('font'); // .katex { font: normal 1.21em KaTeX_Main, Times New Roman, serif }
  if (shorthand) Object.assign(font, { family: /(KaTeX_\w+)/.exec(shorthand)?.[1], weight: '400', style: 'normal' });
  const family = decl('font-family');
  if (family) font.family = family.split(',')[0].trim();
  const weight = decl('font-weight');
  if (weight) font.weight = weightOf(weight);
  const style = decl('font-style');
  if (style) font.style = style;
  if (!Object.keys(font).length) continue;
  for (const s of selectors.split(',')) {
    const selector = parseSelector(s);
    RULES.push({ selector, specificity: selector.reduce((n, c) => n + 100 * c.classes.length + (c.tag ? 1 : 0), 0), order: RULES.length, font });
  }
}
RULES.sort((a, b) => a.specificity - b.specificity || a.order - b.order);

/** The font file (KaTeX's name, e.g. Math-Italic) of a family, weight and style, by katex.css's @font-face rules. */
export function fontFile(family: string, weight = '400', style = 'normal'): string | undefined {
  return FACES.find((f) => f.font.family === family && f.font.weight === weightOf(weight) && f.font.style === style)?.file;
}

interface Element { tag: string; classes: readonly string[] }
const matchesCompound = (e: Element, c: Compound) => (!c.tag || c.tag === e.tag) && c.classes.every((k) => e.classes.includes(k));

/** Whether `selector` matches the last of `path` (root first). */
function matches(selector: Compound[], path: Element[]): boolean {
  const match = (s: number, p: number): boolean => {
    if (!matchesCompound(path[p], selector[s])) return false;
    if (s === 0) return true;
    if (selector[s].child) return p > 0 && match(s - 1, p - 1);
    for (let q = p - 1; q >= 0; q--) if (match(s - 1, q)) return true;
    return false;
  };
  return match(selector.length - 1, path.length - 1);
}

/** A node of KaTeX's HTML tree (katex.__renderToHTMLTree): a span, an svg, a symbol. */
interface TreeNode { classes?: string[]; children?: TreeNode[]; text?: string; constructor: { name: string } }
// KaTeX's tree before it becomes HTML (exported for tests, untyped in its .d.ts).
const { __renderToHTMLTree: renderToHTMLTree } = katex as unknown as { __renderToHTMLTree(source: string, options: katex.KatexOptions): TreeNode };
const TAGS: Record<string, string> = { Span: 'span', SymbolNode: 'span', Anchor: 'a', SvgNode: 'svg', PathNode: 'path', LineNode: 'line', Img: 'img' };

/**
 * Every character KaTeX draws for `source`, with the font file (KaTeX's name, e.g.
 * Math-Italic) the browser draws it with, or `KaTeX_Family weight style` when no @font-face
 * of katex.css has that font.
 */
export function charactersByFont(source: string, displayMode: boolean): Map<string, Set<string>> {
  const tree = renderToHTMLTree(source, { displayMode, throwOnError: true, strict: false });
  const out = new Map<string, Set<string>>();
  const walk = (node: TreeNode, path: Element[], inherited: Font) => {
    // A fragment's children go into its parent (no element of its own).
    if (node.constructor.name === 'DocumentFragment') return node.children?.forEach((child) => walk(child, path, inherited));
    const tag = TAGS[node.constructor.name];
    if (tag === undefined) throw new Error(`an unknown KaTeX node: ${node.constructor.name}`);
    if (tag === 'svg') return; // drawn as paths (stretchy arrows, tall roots): no font
    const here = [...path, { tag, classes: (node.classes ?? []).filter(Boolean) }];
    const font = { ...inherited };
    for (const rule of RULES) if (matches(rule.selector, here)) Object.assign(font, rule.font);
    if (node.text) {
      const file = fontFile(font.family ?? '', font.weight, font.style) ?? `${font.family} ${font.weight} ${font.style}`;
      const chars = out.get(file) ?? new Set<string>();
      for (const ch of node.text) chars.add(ch);
      out.set(file, chars);
    }
    for (const child of node.children ?? []) walk(child, here, font);
  };
  walk(tree, [], {});
  return out;
}
