// The traces and the exercise module's results cross as a tape of bytes (crate/src/tape.rs, whose Rust tests
// pin the bytes of each kind of value); decodeTape turns them into the objects
// serde-wasm-bindgen built before: fields in order, undefined kept as a field, -0 and NaN as
// they are. No bytes is a failed call; a tape with bytes left over or an unknown tag is refused.
import { describe, expect, it } from 'vitest';
import { decodeTape } from '../../web/src/core/tape.js';

const u32 = (n: number) => [n & 255, (n >> 8) & 255, (n >> 16) & 255, n >>> 24];
const text = (s: string) => { const b = [...new TextEncoder().encode(s)]; return [...u32(b.length), ...b]; };
const number = (x: number) => [3, ...new Uint8Array(new Float64Array([x]).buffer)];

describe('decodeTape', () => {
  it('decodes objects, arrays, strings, numbers, booleans and undefined', () => {
    const bytes = new Uint8Array([
      6, ...u32(4),
      ...text('part'), 4, ...text('q⁻¹'),
      ...text('parsed'), 5, ...u32(3), ...number(-0), ...number(NaN), ...number(0.5),
      ...text('flags'), 5, ...u32(2), 2, 1,
      ...text('reading'), 0,
    ]);
    const decoded = decodeTape(bytes) as Record<string, unknown>;
    expect(Object.keys(decoded)).toEqual(['part', 'parsed', 'flags', 'reading']);
    expect(decoded).toStrictEqual({ part: 'q⁻¹', parsed: [-0, NaN, 0.5], flags: [true, false], reading: undefined });
    expect(Object.is((decoded.parsed as number[])[0], -0)).toBe(true);
  });

  it('reads a tape that is a view into a larger buffer', () => {
    const whole = new Uint8Array([9, 9, ...number(2.25), 9]);
    expect(decodeTape(whole.subarray(2, 11))).toBe(2.25);
  });

  it('gives undefined for no bytes, and refuses bytes left over or an unknown tag', () => {
    expect(decodeTape(new Uint8Array(0))).toBeUndefined();
    expect(() => decodeTape(new Uint8Array([1, 1]))).toThrow(/1 bytes left/);
    expect(() => decodeTape(new Uint8Array([7]))).toThrow(/unknown tag 7/);
  });
});
