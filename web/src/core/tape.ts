// Decodes crate/src/tape.rs: the traces (text module) and the exercises and verdicts
// (exercise module) cross as bytes, decoded here
// into the plain objects serde-wasm-bindgen would have built (structs as objects with their
// fields in order, sequences as arrays, None as undefined), without serde-wasm-bindgen and
// its one JS call per field in the modules (issue 22: each .wasm ≤ 40 KB gzipped).
const UNDEFINED = 0;
const FALSE = 1;
const TRUE = 2;
const NUMBER = 3;
const STRING = 4;
const ARRAY = 5;
const OBJECT = 6;

const utf8 = new TextDecoder();

/** The value encoded in `bytes`; undefined for no bytes (the call failed: its error is recorded). */
export function decodeTape(bytes: Uint8Array): unknown {
  if (bytes.length === 0) return undefined;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let at = 0;
  const length = () => {
    const n = view.getUint32(at, true);
    at += 4;
    return n;
  };
  const text = () => {
    const n = length();
    const s = utf8.decode(bytes.subarray(at, at + n));
    at += n;
    return s;
  };
  const value = (): unknown => {
    const tag = view.getUint8(at++);
    switch (tag) {
      case UNDEFINED: return undefined;
      case FALSE: return false;
      case TRUE: return true;
      case NUMBER: {
        const x = view.getFloat64(at, true);
        at += 8;
        return x;
      }
      case STRING: return text();
      case ARRAY: {
        const items: unknown[] = [];
        for (let n = length(); n > 0; n--) items.push(value());
        return items;
      }
      case OBJECT: {
        const fields: Record<string, unknown> = {};
        for (let n = length(); n > 0; n--) {
          const key = text();
          fields[key] = value();
        }
        return fields;
      }
      default: throw new Error(`quatlab: unknown tag ${tag} at byte ${at - 1} of an encoded result`);
    }
  };
  const decoded = value();
  if (at !== bytes.length) throw new Error(`quatlab: ${bytes.length - at} bytes left after an encoded result`);
  return decoded;
}
