// @ts-check
// The template's server: each page's MyST AST (from myst's content server) as plain HTML,
// and each `{anywidget}` node as a <div data-anywidget> that public/anywidget-runtime.js
// mounts as MyST's own theme does (MystAnyModel, a shadow root, render({ model, el })).
import http from 'node:http';

const port = Number(process.env.PORT);
const content = `http://localhost:${process.env.CONTENT_CDN_PORT}`;

// The files myst asks every theme for (a missing one fails the build): plain, small ones.
/** @type {Record<string, [string, string]>} */
const ASSETS = {
  'robots.txt': ['text/plain', 'User-agent: *\n'],
  'myst-theme.css': ['text/css', 'body { font-family: system-ui, sans-serif; max-width: 60rem; margin: 0 auto; padding: 1rem; }\n'],
  'sitemap.xml': ['application/xml', '<?xml version="1.0" encoding="UTF-8"?><urlset xmlns="http://www.sitemaps.org/schemas/sitemap/0.9"/>\n'],
  'sitemap_style.xsl': ['application/xml', '<?xml version="1.0"?><xsl:stylesheet version="1.0" xmlns:xsl="http://www.w3.org/1999/XSL/Transform"/>\n'],
  'favicon.ico': ['image/x-icon', ''],
};

/** @param {string} s */
const escape = (s) => s.replace(/[&<>"]/g, (c) => `&#${c.charCodeAt(0)};`);

// The project's files (the widget's module): myst copies them into build/ and rewrites
// /myst_assets_folder/ to /build/ in the pages, as for its own themes.
const ASSETS_FOLDER = 'myst_assets_folder';
/** @param {string} url */
const asset = (url) => (url.startsWith('/') ? `/${ASSETS_FOLDER}${url}` : url);

/** @param {any} node */
function html(node) {
  if (!node || typeof node !== 'object') return '';
  const inner = () => (node.children ?? []).map(html).join('');
  switch (node.type) {
    case 'text': return escape(node.value ?? '');
    case 'inlineCode': return `<code>${escape(node.value ?? '')}</code>`;
    case 'heading': return `<h${node.depth}>${inner()}</h${node.depth}>`;
    case 'paragraph': return `<p>${inner()}</p>`;
    case 'anywidget': return `<div data-anywidget="${escape(JSON.stringify({ esm: asset(node.esm), model: node.model, css: node.css && asset(node.css) }))}"></div>`;
    default: return inner();
  }
}

/** @param {string} slug */
async function page(slug) {
  const data = await (await fetch(`${content}/content/${slug}.json`)).json();
  const title = escape(data.frontmatter?.title ?? slug);
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>${title}</title>` +
    '<meta name="viewport" content="width=device-width, initial-scale=1"><link rel="stylesheet" href="/myst-theme.css">' +
    `<script type="module" src="/anywidget-runtime.js"></script></head><body><main><h1>${title}</h1>${html(data.mdast)}</main></body></html>`;
}

http.createServer(async (req, res) => {
  try {
    const config = await (await fetch(`${content}/config.json`)).json();
    const index = config.projects?.[0]?.index ?? 'index';
    const route = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname).replace(/^\/+|\/+$/g, '');
    if (route.startsWith(`${ASSETS_FOLDER}/`)) {
      const r = await fetch(`${content}/${route.slice(ASSETS_FOLDER.length + 1)}`);
      res.writeHead(r.status, { 'content-type': r.headers.get('content-type') ?? 'application/octet-stream' }).end(Buffer.from(await r.arrayBuffer()));
    } else if (route.endsWith('.json')) {
      const r = await fetch(`${content}/content/${route}`);
      res.writeHead(r.status, { 'content-type': 'application/json' }).end(await r.text());
    } else if (ASSETS[route]) {
      res.writeHead(200, { 'content-type': ASSETS[route][0] }).end(ASSETS[route][1]);
    } else if (!route.includes('.')) {
      res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' }).end(await page(route || index));
    } else {
      res.writeHead(404).end();
    }
  } catch (error) {
    res.writeHead(500).end(String(error));
  }
}).listen(port, () => console.log(`quatlab test template at http://localhost:${port}`));
