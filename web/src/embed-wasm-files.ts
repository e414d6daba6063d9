// The embed's stand-in for core/wasm-files.ts: the .wasm files inlined into the one-file
// bundle, handed to the loader as bytes. The glue instantiates bytes with no fetch, so a
// page's Content-Security-Policy needs no connect-src for them (the data: URLs they are
// inlined as would be fetched, which `default-src 'self'` refuses). Of the core, the scalar
// build only, which every engine runs: SIMD only speeds up the bulk buffer API, which
// course-page widgets do not use, and a second inlined build would cost ~40 KB gzipped.

/** The bytes of an inlined asset (Vite's library build makes each a base64 data: URL). */
function bytes(url: URL): Uint8Array {
  if (url.protocol !== 'data:') throw new Error(`quatlab-embed.js: the .wasm was not inlined (${url.href.slice(0, 60)})`);
  const binary = atob(url.href.slice(url.href.indexOf(',') + 1));
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

export const wasmFiles: { scalar: () => Uint8Array; simd?: () => Uint8Array; text: () => Uint8Array } = {
  scalar: () => bytes(new URL('./generated/quatlab_bg.wasm', import.meta.url)),
  text: () => bytes(new URL('./generated/quatlab_text_bg.wasm', import.meta.url)),
};
