// Where the core's .wasm files are by default: next to this module. Literal
// `new URL(…, import.meta.url)` so that bundlers see both files and emit them. The embed
// bundle replaces this module with embed-wasm-files.ts (see web/scripts/build-elements.mjs).

/**
 * The default .wasm files: the core's builds (`simd` is absent where only the scalar build
 * ships), the text module and the exercise module, as URLs or (the embed's) bytes, inflated when first asked for.
 */
type WasmFile = () => URL | Uint8Array | Promise<Uint8Array>;
export const wasmFiles: { scalar: WasmFile; simd?: WasmFile; text: WasmFile; exercise: WasmFile } = {
  scalar: () => new URL('../generated/quatlab_bg.wasm', import.meta.url),
  simd: () => new URL('../generated/quatlab_simd_bg.wasm', import.meta.url),
  text: () => new URL('../generated/quatlab_text_bg.wasm', import.meta.url),
  exercise: () => new URL('../generated/quatlab_exercise_bg.wasm', import.meta.url),
};
