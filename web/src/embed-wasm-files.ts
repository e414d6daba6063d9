// The embed's stand-in for core/wasm-files.ts: the .wasm files inside the one-file bundle,
// handed to the loader as bytes. The glue instantiates bytes with no fetch, so a page's
// Content-Security-Policy needs no connect-src for them. Of the core, the scalar build only,
// which every engine runs: SIMD only speeds up the bulk buffer API, which course-page
// widgets do not use, and a second build would cost ~45 KB gzipped.
//
// Each .wasm is gzipped before it is base64-encoded (web/scripts/build-elements.mjs): the
// page's own gzip cannot shrink base64 text of a .wasm to the .wasm's gzipped size (it
// left 134 KB for 98), while base64 of gzipped bytes gzips back to about their size. The
// browser's DecompressionStream inflates them (no decoder of our own).
//
// Each is imported when first asked for: the one-file bundles inline those imports (Rollup's
// inlineDynamicImports), while the embed in parts (dist/embed-parts/, web/src/embed-parts.ts)
// makes each a file of its own, fetched only by a page whose elements use that module.

/** The bytes of base64 text (Uint8Array.fromBase64 where the engine has it). */
function fromBase64(base64: string): Uint8Array {
  const native = (Uint8Array as { fromBase64?: (text: string) => Uint8Array }).fromBase64;
  if (native) return native(base64);
  const binary = atob(base64);
  const out = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) out[i] = binary.charCodeAt(i);
  return out;
}

/** The .wasm inside gzipped, base64-encoded text. */
async function inflate(base64: string): Promise<Uint8Array> {
  if (typeof DecompressionStream !== 'function') throw new Error('quatlab-embed.js needs a browser with DecompressionStream (2023 or later)');
  const gzipped = new Blob([fromBase64(base64) as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Uint8Array(await new Response(gzipped).arrayBuffer());
}

export const wasmFiles: { scalar: () => Promise<Uint8Array>; simd?: () => Promise<Uint8Array>; text: () => Promise<Uint8Array>; exercise: () => Promise<Uint8Array> } = {
  scalar: async () => inflate((await import('./generated/quatlab_bg.wasm?gzip-base64')).default),
  text: async () => inflate((await import('./generated/quatlab_text_bg.wasm?gzip-base64')).default),
  exercise: async () => inflate((await import('./generated/quatlab_exercise_bg.wasm?gzip-base64')).default),
};
