// @ts-check
// The generated reference, read from the TSDoc in the sources (nothing here is written by hand):
//   elementsManifest()  a custom-elements manifest (schema 1.0.0) of every element of the
//                       registry (web/src/elements/registry.ts, in its order; the classes
//                       from web/src/elements.ts): the attributes and reflected properties
//                       from the class's declarations (`static attributes`, see
//                       web/src/elements/shared/declared-attributes.ts), the other
//                       properties and methods from the class's public members and their
//                       TSDoc, and the @event @csspart @cssproperty tags of the class doc;
//                       shipped as dist/custom-elements.json (package.json "customElements");
//   apiReference()      every export of web/src/index.ts: kind, signature, doc, @param,
//                       @returns, @throws, @example, and the members of classes/interfaces;
//   render*Html()       HTML for the docs site (web/site/vite.config.mjs puts it into pages).
//
// TypeDoc does not support TypeScript 7 (the compiler here), whose compiler API is not a
// JavaScript library; so this reads the sources with the TypeScript 6 compiler API
// (devDependency `typescript6`, an alias of typescript@6), which parses the same syntax.
//
//   node web/scripts/reference.mjs [out.json]   writes the manifest (default dist/custom-elements.json)
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript6';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const CORE_ENTRY = path.join(ROOT, 'web/src/index.ts');
const ELEMENTS_ENTRY = path.join(ROOT, 'web/src/elements.ts');
const ELEMENT_REGISTRY_FILE = path.join(ROOT, 'web/src/elements/registry.ts');

/**
 * @param {string[]} entries
 * @returns {ts.Program}
 */
function program(entries) {
  return ts.createProgram(entries, {
    target: ts.ScriptTarget.ES2022,
    module: ts.ModuleKind.ESNext,
    moduleResolution: ts.ModuleResolutionKind.Bundler,
    lib: ['lib.es2022.d.ts', 'lib.dom.d.ts', 'lib.dom.iterable.d.ts'],
    types: ['node', 'vite/client'],
    strict: true,
    skipLibCheck: true,
    noEmit: true,
  });
}

// ---------------------------------------------------------------------------------------
// Custom elements manifest

/** @typedef {{ name: string, description: string }} Entry one thing a TSDoc tag names */
/** @typedef {{ kind: 'field' | 'method', name: string, signature?: string, description: string }} ElementMember */
/** @typedef {'attributes' | 'members' | 'events' | 'cssParts' | 'cssProperties' | 'slots'} EntryKind */
/**
 * @typedef {object} ElementDeclaration
 * @property {'class'} kind
 * @property {string} name
 * @property {string} tagName
 * @property {true} customElement
 * @property {string} description
 * @property {Entry[]} attributes
 * @property {ElementMember[]} members
 * @property {Entry[]} events
 * @property {Entry[]} cssParts
 * @property {Entry[]} cssProperties
 * @property {Entry[]} slots
 * @property {Partial<Record<EntryKind, string>>} notes the words of tags that name nothing, by kind
 */
/**
 * @typedef {object} ManifestModule
 * @property {'javascript-module'} kind
 * @property {string} path
 * @property {ElementDeclaration[]} declarations
 * @property {{ kind: 'custom-element-definition', name: string, declaration: { name: string, module: string } }[]} exports
 */
/** @typedef {{ schemaVersion: string, readme: string, modules: ManifestModule[] }} Manifest */

/**
 * The raw text of the JSDoc block right before `node`, without the comment markers.
 * @param {ts.Node} node
 */
function jsDocText(node) {
  const docs = ts.getJSDocCommentsAndTags(node).filter(ts.isJSDoc);
  const doc = docs.at(-1);
  if (!doc) return '';
  return doc
    .getText()
    .replace(/^\/\*\*\s*/, '')
    .replace(/\s*\*\/$/, '')
    .split('\n')
    .map((line) => line.replace(/^\s*\* ?/, ''))
    .join('\n');
}

/**
 * Splits a doc block into its description and its tags (`@name rest…`, continued lines joined).
 * @param {string} text
 */
function splitTags(text) {
  /** @type {{ tag: string, text: string }[]} */
  const tags = [];
  const description = [];
  for (const line of text.split('\n')) {
    const m = /^@(\w+)\s*(.*)$/.exec(line.trim());
    if (m) tags.push({ tag: m[1], text: m[2] });
    else if (tags.length) tags[tags.length - 1].text += line.trim() ? ` ${line.trim()}` : '';
    else description.push(line);
  }
  return { description: description.join('\n').trim(), tags };
}

/**
 * `names - description`, where names may be a comma list (`from, to`, `layout, inputs`).
 * Words in the list that are not names (e.g. "and the shared theme's properties") are kept
 * as a note, so nothing the TSDoc says is lost.
 * @param {string} text
 */
function namedEntries(text) {
  const dash = text.search(/\s[-–]\s/);
  const [namesPart, description] = dash >= 0 ? [text.slice(0, dash), text.slice(dash).replace(/^\s[-–]\s/, '').trim()] : [text, ''];
  /** @type {Entry[]} */
  const entries = [];
  /** @type {string[]} */
  const notes = [];
  for (const raw of namesPart.split(',').map((s) => s.trim()).filter(Boolean)) {
    const name = /^(--)?[\w-]+(\([^)]*\))?$/.test(raw) ? raw : undefined;
    if (name) entries.push({ name, description });
    // The list's own "and" would read "also and …" in the note.
    else notes.push(raw.replace(/^and\s+/, ''));
  }
  return { entries, note: notes.join(', ') };
}

/** @type {Record<string, Exclude<EntryKind, 'attributes' | 'members'>>} TSDoc tag → where its entries go (attributes and members are declared: see DECLARED_TAGS) */
const TAG_KINDS = {
  event: 'events',
  fires: 'events',
  csspart: 'cssParts',
  cssprop: 'cssProperties',
  cssproperty: 'cssProperties',
  slot: 'slots',
};

/** The tags the declarations replace: an element that still writes one is refused (the docs would say it twice). */
const DECLARED_TAGS = ['attr', 'attribute', 'prop', 'property', 'method'];

/** The public members of every element that are the custom elements' lifecycle, not the element's API. */
const LIFECYCLE = new Set(['connectedCallback', 'disconnectedCallback', 'attributeChangedCallback', 'adoptedCallback']);

/**
 * The text of a string expression: a literal, or literals joined with `+`.
 * @param {ts.Expression} node
 * @param {string} where what the text is, for the error
 * @returns {string}
 */
function literalText(node, where) {
  if (ts.isStringLiteral(node) || ts.isNoSubstitutionTemplateLiteral(node)) return node.text;
  if (ts.isParenthesizedExpression(node)) return literalText(node.expression, where);
  if (ts.isBinaryExpression(node) && node.operatorToken.kind === ts.SyntaxKind.PlusToken) return literalText(node.left, where) + literalText(node.right, where);
  throw new Error(`${where}: not a string literal (the reference reads it from the source)`);
}

/**
 * The object literal an expression stands for: itself, or the one a `const` is initialized with.
 * @param {ts.Expression} node
 * @param {ts.TypeChecker} checker
 * @returns {ts.ObjectLiteralExpression | undefined}
 */
function objectLiteral(node, checker) {
  if (ts.isObjectLiteralExpression(node)) return node;
  if (ts.isSatisfiesExpression(node) || ts.isAsExpression(node) || ts.isParenthesizedExpression(node)) return objectLiteral(node.expression, checker);
  if (!ts.isIdentifier(node)) return undefined;
  let symbol = checker.getSymbolAtLocation(node);
  if (symbol && symbol.flags & ts.SymbolFlags.Alias) symbol = checker.getAliasedSymbol(symbol);
  const decl = symbol?.declarations?.find(ts.isVariableDeclaration);
  return decl?.initializer ? objectLiteral(decl.initializer, checker) : undefined;
}

/**
 * An element's declared attributes (its `static attributes`: `name: attribute(reader, { doc, property, propertyDoc, … })`
 * or `hide: hideAttribute(parts, doc)`), and the properties reflecting them.
 * @param {ts.ClassDeclaration} cls
 * @param {ts.TypeChecker} checker
 * @param {string} tagName
 * @returns {{ attributes: Entry[], reflected: ElementMember[] }}
 */
function declaredAttributes(cls, checker, tagName) {
  const member = cls.members.find((m) => ts.isPropertyDeclaration(m) && m.name.getText() === 'attributes' && m.modifiers?.some((x) => x.kind === ts.SyntaxKind.StaticKeyword));
  const declarations = member && ts.isPropertyDeclaration(member) && member.initializer ? objectLiteral(member.initializer, checker) : undefined;
  if (!declarations) throw new Error(`${tagName}: its class declares no \`static attributes\` object (web/src/elements/shared/declared-attributes.ts)`);
  /** @type {Entry[]} */
  const attributes = [];
  /** @type {ElementMember[]} */
  const reflected = [];
  /** @type {Entry | undefined} `hide`, which every element has, goes last */
  let hide;
  for (const p of declarations.properties) {
    if (!ts.isPropertyAssignment(p) || !(ts.isIdentifier(p.name) || ts.isStringLiteral(p.name))) throw new Error(`${tagName}: each declared attribute is \`name: attribute(…)\``);
    const name = p.name.text;
    const call = p.initializer;
    if (!ts.isCallExpression(call)) throw new Error(`${tagName} ${name}: not declared with attribute(…) or hideAttribute(…)`);
    const callee = call.expression.getText();
    if (callee === 'hideAttribute') {
      hide = { name, description: `${literalText(call.arguments[1], `${tagName} ${name} doc`)} ${hideDocTail(checker, call)}` };
      continue;
    }
    const options = call.arguments[1] && ts.isObjectLiteralExpression(call.arguments[1]) ? call.arguments[1] : undefined;
    if (callee !== 'attribute' || !options) throw new Error(`${tagName} ${name}: not declared with attribute(reader, { … })`);
    /** @param {string} key */
    const option = (key) => options.properties.find((o) => ts.isPropertyAssignment(o) && o.name.getText() === key);
    /** @param {string} key */
    const text = (key) => {
      const o = option(key);
      return o && ts.isPropertyAssignment(o) ? literalText(o.initializer, `${tagName} ${name} ${key}`) : undefined;
    };
    attributes.push({ name, description: text('doc') ?? '' });
    const kind = text('property');
    if (kind) {
      const description = text('propertyDoc') ?? (kind === 'text' ? `reflects the \`${name}\` attribute, as written (a string; null while absent).` : `the \`${name}\` attribute's value (the last that could be read; the default while absent); setting it sets the attribute.`);
      reflected.push({ kind: 'field', name, description });
    }
  }
  return { attributes: hide ? [...attributes, hide] : attributes, reflected };
}

/**
 * The words after every `hide` doc: `HIDE_DOC_TAIL` of the module that declares `hideAttribute`.
 * @param {ts.TypeChecker} checker
 * @param {ts.CallExpression} call a call of hideAttribute
 */
function hideDocTail(checker, call) {
  let symbol = checker.getSymbolAtLocation(call.expression);
  if (symbol && symbol.flags & ts.SymbolFlags.Alias) symbol = checker.getAliasedSymbol(symbol);
  const file = symbol?.declarations?.[0]?.getSourceFile();
  /** @type {ts.Expression | undefined} */
  let tail;
  file?.forEachChild((node) => {
    if (!ts.isVariableStatement(node)) return;
    for (const d of node.declarationList.declarations) if (d.name.getText() === 'HIDE_DOC_TAIL') tail = d.initializer;
  });
  if (!tail) throw new Error('web/src/elements/shared/declared-attributes.ts has no HIDE_DOC_TAIL');
  return literalText(tail, 'HIDE_DOC_TAIL');
}

/**
 * The element's own public properties and methods (its class's and its bases', not
 * HTMLElement's, not the lifecycle callbacks, not `@internal`), each with its TSDoc.
 * @param {ts.ClassDeclaration} cls
 * @param {ts.TypeChecker} checker
 * @returns {ElementMember[]}
 */
function publicMembers(cls, checker) {
  const symbol = /** @type {ts.Symbol} */ (checker.getSymbolAtLocation(/** @type {ts.Identifier} */ (cls.name)));
  /** @type {ElementMember[]} */
  const members = [];
  for (const m of checker.getPropertiesOfType(checker.getDeclaredTypeOfSymbol(symbol))) {
    const decl = m.declarations?.[0];
    // Only what a class of web/src declares (the probes' and the reflected properties' types are merged interfaces).
    if (!decl || !ts.isClassDeclaration(decl.parent) || decl.getSourceFile().isDeclarationFile) continue;
    if (LIFECYCLE.has(m.name) || isHidden(m, checker)) continue;
    const description = ts.displayPartsToString(m.getDocumentationComment(checker)).replace(/\s*\n\s*/g, ' ').trim();
    if (ts.isMethodDeclaration(decl)) {
      members.push({ kind: 'method', name: m.name, signature: `${m.name}(${decl.parameters.map((p) => p.name.getText()).join(', ')})`, description });
    } else {
      members.push({ kind: 'field', name: m.name, description });
    }
  }
  return members;
}

/**
 * The classes `cls` extends, nearest first (those declared in the sources).
 * @param {ts.ClassDeclaration} cls
 * @param {ts.TypeChecker} checker
 * @returns {ts.ClassDeclaration[]}
 */
function baseClasses(cls, checker) {
  const heritage = cls.heritageClauses?.find((h) => h.token === ts.SyntaxKind.ExtendsKeyword)?.types[0];
  if (!heritage) return [];
  let symbol = checker.getSymbolAtLocation(heritage.expression);
  if (symbol && symbol.flags & ts.SymbolFlags.Alias) symbol = checker.getAliasedSymbol(symbol);
  const base = symbol?.declarations?.find(ts.isClassDeclaration);
  return base && !base.getSourceFile().isDeclarationFile ? [base, ...baseClasses(base, checker)] : [];
}

/**
 * @param {ts.ClassDeclaration} cls
 * @param {ts.TypeChecker} checker
 * @param {string} name the class's name
 * @param {string} tagName
 * @param {string} modulePath
 * @returns {ManifestModule}
 */
function describeElement(cls, checker, name, tagName, modulePath) {
  const { description, tags: own } = splitTags(jsDocText(cls));
  // What a base class gives every element that extends it (the parts and CSS properties of
  // QuatlabElement's doc), after the element's own; an element's entry of the same name wins.
  const named = (/** @type {{ tag: string, text: string }} */ t) => `${t.tag} ${t.text.split(/\s[-–]\s/)[0]}`;
  const inherited = baseClasses(cls, checker).flatMap((base) => splitTags(jsDocText(base)).tags).filter((t) => TAG_KINDS[t.tag]);
  const tags = [...own, ...inherited.filter((t) => !own.some((o) => named(o) === named(t)))];
  const written = tags.find((t) => DECLARED_TAGS.includes(t.tag));
  if (written) throw new Error(`${tagName}: @${written.tag} in the class doc; attributes and properties are declared (static attributes) and documented where they are`);
  const { attributes, reflected } = declaredAttributes(cls, checker, tagName);
  /** @type {ElementDeclaration} */
  const decl = {
    kind: 'class',
    name,
    tagName,
    customElement: true,
    description,
    attributes,
    members: [...reflected, ...publicMembers(cls, checker)],
    events: [],
    cssParts: [],
    cssProperties: [],
    slots: [],
    notes: {},
  };
  for (const { tag, text } of tags) {
    const kind = TAG_KINDS[tag];
    if (!kind) continue;
    const { entries, note } = namedEntries(text);
    for (const e of entries) decl[kind].push(e);
    if (note) decl.notes[kind] = [decl.notes[kind], note].filter(Boolean).join('; ');
  }
  return { kind: 'javascript-module', path: modulePath, declarations: [decl], exports: [{ kind: 'custom-element-definition', name: tagName, declaration: { name: decl.name, module: modulePath } }] };
}

/**
 * The string-keyed properties `'key': value` of the object literals under `node`.
 * @param {ts.Node} node
 * @returns {[string, ts.Expression][]}
 */
function stringKeyedProperties(node) {
  /** @type {[string, ts.Expression][]} */
  const found = [];
  /** @param {ts.Node} n */
  const visit = (n) => {
    if (ts.isPropertyAssignment(n) && (ts.isStringLiteral(n.name) || ts.isIdentifier(n.name))) found.push([n.name.text, n.initializer]);
    ts.forEachChild(n, visit);
  };
  visit(node);
  return found;
}

/**
 * The manifest of every element of the registry (its `tag`s, in order), each described from
 * the class that elements.ts gives its tag (`ELEMENT_CLASSES`).
 * @returns {Manifest}
 */
export function elementsManifest() {
  const p = program([ELEMENTS_ENTRY]);
  const checker = p.getTypeChecker();
  // Root files of the program (elements.ts imports the registry), so they are there.
  const entry = /** @type {ts.SourceFile} */ (p.getSourceFile(ELEMENTS_ENTRY));
  const registry = p.getSourceFile(ELEMENT_REGISTRY_FILE);
  if (!registry) throw new Error('web/src/elements.ts does not import web/src/elements/registry.ts');
  const tags = stringKeyedProperties(registry).flatMap(([key, value]) => (key === 'tag' && ts.isStringLiteral(value) ? [value.text] : []));
  if (!tags.length) throw new Error('web/src/elements/registry.ts registers no element: the reference would be empty');
  const classes = new Map(stringKeyedProperties(entry).flatMap(([key, value]) => (ts.isIdentifier(value) ? [/** @type {[string, ts.Identifier]} */ ([key, value])] : [])));
  /** @type {[string, ts.Identifier][]} */
  const pairs = tags.map((tag) => {
    const id = classes.get(tag);
    if (!id) throw new Error(`${tag} is registered but web/src/elements.ts gives it no class`);
    return [tag, id];
  });
  const modules = pairs.map(([tag, id]) => {
    let symbol = checker.getSymbolAtLocation(id);
    if (symbol && symbol.flags & ts.SymbolFlags.Alias) symbol = checker.getAliasedSymbol(symbol);
    const cls = symbol?.declarations?.find(ts.isClassDeclaration);
    if (!cls?.name) throw new Error(`${tag}: ${id.text} is not a named class declaration`);
    return describeElement(cls, checker, cls.name.text, tag, path.relative(ROOT, cls.getSourceFile().fileName).replace(/\\/g, '/'));
  });
  return { schemaVersion: '1.0.0', readme: '', modules };
}

// ---------------------------------------------------------------------------------------
// Core API reference

const FORMAT = ts.TypeFormatFlags.NoTruncation | ts.TypeFormatFlags.UseAliasDefinedOutsideCurrentScope | ts.TypeFormatFlags.WriteArrowStyleSignature;

/** @typedef {{ name: string, text: string }} Tag a TSDoc tag of an export or member */
/**
 * @typedef {object} ApiMember
 * @property {'method' | 'property'} kind
 * @property {string} name
 * @property {boolean} static
 * @property {string[]} signatures
 * @property {string} doc
 * @property {Tag[]} tags
 */
/**
 * @typedef {object} ApiItem
 * @property {'function' | 'class' | 'interface' | 'type' | 'const'} kind
 * @property {string} name
 * @property {string} source the file that declares it, relative to the repository
 * @property {string[]} signatures
 * @property {string} doc
 * @property {Tag[]} tags
 * @property {ApiMember[]} members
 */

/**
 * @param {ts.Symbol} symbol
 * @param {ts.TypeChecker} checker
 * @returns {{ doc: string, tags: Tag[] }}
 */
function docOf(symbol, checker) {
  const text = ts.displayPartsToString(symbol.getDocumentationComment(checker));
  const tags = symbol.getJsDocTags(checker).map((t) => ({ name: t.name, text: ts.displayPartsToString(t.text ?? []) }));
  return { doc: text, tags };
}

/**
 * @param {ts.Symbol} symbol
 * @param {ts.TypeChecker} checker
 */
function isHidden(symbol, checker) {
  if (symbol.name.startsWith('__#') || symbol.name.startsWith('#') || symbol.name === 'prototype') return true;
  const decl = symbol.declarations?.[0];
  if (!decl) return false;
  // Members inherited from the platform (Error's captureStackTrace, stack…) are not ours to document.
  if (decl.getSourceFile().isDeclarationFile && /node_modules/.test(decl.getSourceFile().fileName)) return true;
  const flags = ts.getCombinedModifierFlags(decl);
  if (flags & (ts.ModifierFlags.Private | ts.ModifierFlags.Protected)) return true;
  return symbol.getJsDocTags(checker).some((t) => t.name === 'internal');
}

/**
 * @param {ts.Symbol} symbol
 * @param {ts.TypeChecker} checker
 * @param {string} name what the signatures start with
 * @returns {string[]}
 */
function signatures(symbol, checker, name) {
  const type = checker.getTypeOfSymbol(symbol);
  return checker.getSignaturesOfType(type, ts.SignatureKind.Call).map((sig) => {
    const text = checker.signatureToString(sig, undefined, FORMAT & ~ts.TypeFormatFlags.WriteArrowStyleSignature);
    return `${name}${text}`;
  });
}

/**
 * @param {ts.Symbol} symbol
 * @param {ts.TypeChecker} checker
 * @param {boolean} isStatic
 * @returns {ApiMember}
 */
function member(symbol, checker, isStatic) {
  const decl = symbol.declarations?.[0];
  const { doc, tags } = docOf(symbol, checker);
  const prefix = isStatic ? 'static ' : '';
  const isMethod = decl && (ts.isMethodDeclaration(decl) || ts.isMethodSignature(decl));
  if (isMethod) return { kind: 'method', name: symbol.name, static: isStatic, signatures: signatures(symbol, checker, `${prefix}${symbol.name}`), doc, tags };
  const type = checker.typeToString(checker.getTypeOfSymbol(symbol), undefined, FORMAT);
  const readonly = decl && (ts.getCombinedModifierFlags(decl) & ts.ModifierFlags.Readonly || (ts.isGetAccessor(decl) && !symbol.declarations?.some(ts.isSetAccessor)));
  const optional = symbol.flags & ts.SymbolFlags.Optional ? '?' : '';
  return { kind: 'property', name: symbol.name, static: isStatic, signatures: [`${prefix}${readonly ? 'readonly ' : ''}${symbol.name}${optional}: ${type}`], doc, tags };
}

/**
 * Every export of the core entry, in source order of the entry's export list.
 * @returns {ApiItem[]}
 */
export function apiReference() {
  const p = program([CORE_ENTRY]);
  const checker = p.getTypeChecker();
  // The program's root file, and a module (it has exports), so both are there.
  const entry = /** @type {ts.SourceFile} */ (p.getSourceFile(CORE_ENTRY));
  const moduleSymbol = /** @type {ts.Symbol} */ (checker.getSymbolAtLocation(entry));
  /** @type {ApiItem[]} */
  const items = [];
  for (const exported of checker.getExportsOfModule(moduleSymbol)) {
    const symbol = exported.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(exported) : exported;
    const decl = symbol.declarations?.[0];
    if (!decl) continue;
    const name = exported.name;
    const { doc, tags } = docOf(symbol, checker);
    const source = path.relative(ROOT, decl.getSourceFile().fileName).replace(/\\/g, '/');
    if (ts.isClassDeclaration(decl)) {
      const statics = checker.getPropertiesOfType(checker.getTypeOfSymbol(symbol)).filter((m) => !isHidden(m, checker)).map((m) => member(m, checker, true));
      const instance = checker.getPropertiesOfType(checker.getDeclaredTypeOfSymbol(symbol)).filter((m) => !isHidden(m, checker)).map((m) => member(m, checker, false));
      const heritage = decl.heritageClauses?.map((h) => h.getText()).join(' ') ?? '';
      items.push({ kind: 'class', name, source, signatures: [`class ${name}${heritage ? ` ${heritage}` : ''}`], doc, tags, members: [...statics, ...instance] });
    } else if (ts.isFunctionDeclaration(decl)) {
      items.push({ kind: 'function', name, source, signatures: signatures(symbol, checker, name), doc, tags, members: [] });
    } else if (ts.isInterfaceDeclaration(decl)) {
      const members = checker.getPropertiesOfType(checker.getDeclaredTypeOfSymbol(symbol)).filter((m) => !isHidden(m, checker)).map((m) => member(m, checker, false));
      items.push({ kind: 'interface', name, source, signatures: [`interface ${name}`], doc, tags, members });
    } else if (ts.isTypeAliasDeclaration(decl)) {
      // An alias of a union generated from the Rust tables (web/src/generated/) shows that union.
      const target = ts.isTypeReferenceNode(decl.type) ? checker.getTypeAtLocation(decl.type).aliasSymbol?.declarations?.[0] : undefined;
      const shown = target && ts.isTypeAliasDeclaration(target) && target.getSourceFile().fileName.includes('/generated/') ? target : decl;
      const text = shown.type.getText().replace(/\s+/g, ' ').replace(/^\| /, '');
      items.push({ kind: 'type', name, source, signatures: [`type ${name} = ${text}`], doc, tags, members: [] });
    } else if (ts.isVariableDeclaration(decl)) {
      const type = checker.typeToString(checker.getTypeOfSymbol(symbol), undefined, FORMAT);
      items.push({ kind: 'const', name, source, signatures: [`const ${name}: ${type}`], doc, tags, members: [] });
    }
  }
  return items;
}

// ---------------------------------------------------------------------------------------
// HTML (everything from the sources is escaped; `code` spans and {@link}s become markup)

/** @param {unknown} s */
const escapeHtml = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/**
 * Doc text → HTML: paragraphs, "- " lists, `code`, {@link Name} / {@link Name | text}.
 * @param {string} text
 * @returns {string}
 */
export function docHtml(text) {
  if (!text) return '';
  /** @param {string} s */
  const inline = (s) =>
    escapeHtml(s)
      .replace(/`([^`]+)`/g, '<code>$1</code>')
      .replace(/\{@link\s+([\w.]+)\s*(?:\|\s*([^}]+))?\}/g, (_, target, label) => `<a href="#${target.split('.')[0]}">${label ?? target}</a>`);
  const blocks = text.split(/\n\s*\n/);
  return blocks
    .map((block) => {
      const lines = block.split('\n');
      if (lines.every((l) => /^\s*- /.test(l) || /^\s{2,}\S/.test(l))) {
        /** @type {string[]} */
        const items = [];
        for (const l of lines) {
          if (/^\s*- /.test(l)) items.push(l.replace(/^\s*- /, ''));
          else items[items.length - 1] += ` ${l.trim()}`;
        }
        return `<ul>${items.map((i) => `<li>${inline(i)}</li>`).join('')}</ul>`;
      }
      return `<p>${inline(lines.join(' '))}</p>`;
    })
    .join('\n');
}

/** @param {Tag[]} tags */
function tagsHtml(tags) {
  const rows = tags.filter((t) => ['param', 'returns', 'throws', 'example', 'deprecated'].includes(t.name));
  if (!rows.length) return '';
  return rows
    .map((t) => {
      if (t.name === 'example') return `<pre class="example"><code>${escapeHtml(t.text.trim())}</code></pre>`;
      const label = /** @type {Record<string, string>} */ ({ param: 'Parameter', returns: 'Returns', throws: 'Throws', deprecated: 'Deprecated' })[t.name];
      if (t.name === 'param') {
        const m = /^(\w+)\s*(?:-\s*)?([\s\S]*)$/.exec(t.text);
        return `<p class="tag"><span class="tag-name">${label}</span> <code>${escapeHtml(m?.[1] ?? '')}</code> ${docHtml(m?.[2] ?? '').replace(/^<p>|<\/p>$/g, '')}</p>`;
      }
      return `<p class="tag"><span class="tag-name">${label}</span> ${docHtml(t.text).replace(/^<p>|<\/p>$/g, '')}</p>`;
    })
    .join('\n');
}

/** @type {Record<string, string>} ApiItem kind → section title */
const KIND_TITLES = { function: 'Functions', class: 'Classes', interface: 'Interfaces', type: 'Types', const: 'Constants' };

/**
 * The core API reference as HTML: a table of contents, then one section per export.
 * @param {ApiItem[]} [items]
 * @returns {string}
 */
export function renderApiHtml(items = apiReference()) {
  const kinds = Object.keys(KIND_TITLES).filter((k) => items.some((i) => i.kind === k));
  const toc = kinds
    .map((k) => `<li><strong>${KIND_TITLES[k]}</strong>: ${items.filter((i) => i.kind === k).map((i) => `<a href="#${i.name}"><code>${i.name}</code></a>`).join(', ')}</li>`)
    .join('\n');
  const sections = kinds.flatMap((k) =>
    items.filter((i) => i.kind === k).map((i) => {
      const members = i.members
        .map((m) => `<div class="member" id="${i.name}.${m.name}">
<pre class="signature"><code>${m.signatures.map(escapeHtml).join('\n')}</code></pre>
${docHtml(m.doc)}
${tagsHtml(m.tags)}
</div>`)
        .join('\n');
      return `<section class="api-item" id="${i.name}" data-kind="${i.kind}">
<h3><code>${escapeHtml(i.name)}</code> <span class="kind">${i.kind}</span></h3>
<pre class="signature"><code>${i.signatures.map(escapeHtml).join('\n')}</code></pre>
${docHtml(i.doc)}
${tagsHtml(i.tags)}
${members ? `<div class="members">${members}</div>` : ''}
<p class="source">Source: <code>${escapeHtml(i.source)}</code></p>
</section>`;
    }),
  );
  return `<nav class="api-toc" aria-label="exports"><ul>${toc}</ul></nav>\n${sections.join('\n')}`;
}

/**
 * @param {string} caption
 * @param {{ name: string, signature?: string, description: string }[]} rows
 * @param {string} [note]
 */
function table(caption, rows, note) {
  if (!rows.length && !note) return '';
  const body = rows.map((r) => `<tr><td><code>${escapeHtml(r.signature ?? r.name)}</code></td><td>${docHtml(r.description).replace(/^<p>|<\/p>$/g, '')}</td></tr>`).join('\n');
  return `<table class="reference" data-table="${caption.toLowerCase().replace(/[^a-z]+/g, '-')}">
<caption>${caption}</caption>
<thead><tr><th scope="col">Name</th><th scope="col">Description</th></tr></thead>
<tbody>${body}</tbody>
</table>${note ? `\n<p class="reference-note">${caption}: also ${docHtml(note).replace(/^<p>|<\/p>$/g, '')}.</p>` : ''}`;
}

/**
 * One element's reference (attributes, properties, methods, events, parts, CSS properties).
 * @param {string} tag
 * @param {Manifest} [manifest]
 * @returns {string}
 */
export function renderElementHtml(tag, manifest = elementsManifest()) {
  const decl = manifest.modules.flatMap((m) => m.declarations).find((d) => d.tagName === tag);
  if (!decl) throw new Error(`no element ${tag} in the manifest (is it registered in web/src/elements/registry.ts?)`);
  return [
    `<div class="element-reference" data-element="${escapeHtml(tag)}">`,
    docHtml(decl.description),
    table('Attributes', decl.attributes, decl.notes.attributes),
    table('Properties', decl.members.filter((m) => m.kind === 'field'), decl.notes.members),
    table('Methods', decl.members.filter((m) => m.kind === 'method')),
    table('Events', decl.events, decl.notes.events),
    table('CSS parts', decl.cssParts, decl.notes.cssParts),
    table('CSS custom properties', decl.cssProperties, decl.notes.cssProperties),
    table('Slots', decl.slots, decl.notes.slots),
    `<p class="source">Generated from the TSDoc of <code>${escapeHtml(decl.name)}</code>.</p>`,
    '</div>',
  ].filter(Boolean).join('\n');
}

/**
 * A section with a heading and what is under it.
 * @param {string} id the heading's id
 * @param {string} heading the heading's HTML
 * @param {string} body
 */
const section = (id, heading, body) => `<section aria-labelledby="${id}">\n<h2 id="${id}">${heading}</h2>\n${body}\n</section>`;

/**
 * Replaces the markers in a page: `<!-- reference:api -->`; `<!-- reference:element quatlab-… -->`,
 * an element page's "Reference" section; and `<!-- reference:elements -->`, a section for each
 * registered element, in the registry's order (the API reference page).
 * @param {string} html
 * @returns {string}
 */
export function fillReferences(html) {
  /** @type {Manifest | undefined} */
  let manifest;
  let api;
  const elements = () => (manifest ??= elementsManifest());
  return html
    .replace(/<!--\s*reference:api\s*-->/g, () => (api ??= renderApiHtml()))
    .replace(/<!--\s*reference:element\s+([a-z-]+)\s*-->/g, (_, tag) => section('reference', 'Reference', renderElementHtml(tag, elements())))
    .replace(/<!--\s*reference:elements\s*-->/g, () =>
      elements()
        .modules.map((m) => m.declarations[0].tagName)
        .map((tag) => section(`el-${tag.replace(/^quatlab-/, '')}`, `<code>&lt;${escapeHtml(tag)}&gt;</code>`, renderElementHtml(tag, elements())))
        .join('\n'));
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const out = path.resolve(process.argv[2] ?? path.join(ROOT, 'dist/custom-elements.json'));
  fs.mkdirSync(path.dirname(out), { recursive: true });
  const manifest = elementsManifest();
  // In the package the elements live in dist/elements.js.
  for (const m of manifest.modules) {
    m.path = 'dist/elements.js';
    for (const e of m.exports) e.declaration.module = 'dist/elements.js';
  }
  fs.writeFileSync(out, `${JSON.stringify(manifest, null, 2)}\n`);
  console.log(`    wrote ${path.relative(ROOT, out)} (${manifest.modules.map((m) => m.declarations[0].tagName).join(', ')})`);
}
