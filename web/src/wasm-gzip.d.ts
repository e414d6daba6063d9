// A .wasm gzipped and base64-encoded at build time, for the one-file embed (the plugin in
// web/scripts/build-elements.mjs makes the module; web/src/embed-wasm-files.ts inflates it).
declare module '*.wasm?gzip-base64' {
  const base64: string;
  export default base64;
}
