// core/format.ts, the one writer of numbers, signs, vectors, matrices and quaternions as TeX
// and as plain text: plain text has the minus sign U+2212 and TeX the ASCII '-', the two
// forms of one value say the same, and no other file in web/src writes a sign itself.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  ExactNumbers,
  Numbers,
  columnTex,
  decimalText,
  degreesTex,
  fixedText,
  degreesText,
  matrixTex,
  matrixText,
  numberTex,
  numberText,
  piTex,
  piText,
  quaternionTex,
  quaternionText,
  roundedText,
  scalarVectorTex,
  shortest,
  shortestText,
  signedText,
  significant,
  significantText,
  vectorTex,
  vectorText,
} from '../../web/src/core/format.js';

const R = Math.SQRT1_2;

describe('numbers and signs', () => {
  it('writes plain text with U+2212 and TeX with an ASCII minus', () => {
    expect([numberText(-R), numberTex(-R)]).toEqual(['−√2/2', '-\\tfrac{\\sqrt{2}}{2}']);
    expect([numberText(-0.12345), numberTex(-0.12345), decimalText(-0.00001)]).toEqual(['−0.1235', '-0.1235', '0']);
    expect([fixedText(-1.25, 4), fixedText(-0.00001, 4), fixedText(0.5, 4)]).toEqual(['−1.2500', '0.0000', '0.5000']);
    expect([roundedText(-12.5, 2), shortest(-1.23456), shortestText(-1.23456), shortest(-0.00001), shortest(2.5e-7, 3)]).toEqual(['−12.5', '-1.2346', '−1.2346', '0', '0']);
    expect([signedText(90), signedText(-45), signedText(0)]).toEqual(['+90', '−45', '+0']);
    expect([degreesText(-90), degreesTex(-90), degreesText(161.66), degreesText(0.25), degreesText(0.004)]).toEqual(['−90', '-90', '161.7', '0.25', '0.004']);
    expect([piText(-2 / 3), piTex(-2 / 3), piText(0), piTex(0), piText(R)]).toEqual(['−2π/3', '-\\tfrac{2\\pi}{3}', undefined, '0', undefined]);
    expect([significant(1.0000002, 8), significant(-1.0000002, 8), significantText(-1.0000002, 8), significant(2, 8)]).toEqual(['1.0000002', '-1.0000002', '−1.0000002', '2']);
  });
});

describe('vectors, matrices and quaternions', () => {
  it('writes each as TeX and as text', () => {
    expect(vectorTex([0.5, -R, 0])).toBe('\\left(\\tfrac{1}{2},\\ -\\tfrac{\\sqrt{2}}{2},\\ 0\\right)');
    expect(vectorTex([0.5, -1], decimalText, false)).toBe('(0.5,\\ −1)');
    expect(vectorText([0.5, -R, 0])).toBe('(1/2, −√2/2, 0)');
    expect(matrixTex([1, 0, 0, 0, 0, -1, 0, 1, 0])).toBe('\\begin{pmatrix}1 & 0 & 0\\\\0 & 0 & -1\\\\0 & 1 & 0\\end{pmatrix}');
    expect(matrixText([1, 0, 0, 0, 0, -1, 0, 1, 0])).toBe('1  0  0 ; 0  0  −1 ; 0  1  0');
    expect(columnTex([1, -2])).toBe('\\begin{pmatrix}1\\\\-2\\end{pmatrix}');
    expect(quaternionTex([R, 0, 0, -R])).toBe('\\tfrac{\\sqrt{2}}{2} - \\tfrac{\\sqrt{2}}{2}k');
    expect(quaternionText([R, 0, 0, -R])).toBe('√2/2 − √2/2 k');
    expect(quaternionText([-1, 1, 0, -0.25], decimalText)).toBe('−1 + i − 0.25k');
    expect(quaternionText([0, 0, 0, 0])).toBe('0');
    expect(scalarVectorTex({ w: 0.5, x: -0.5, y: 0, z: 1 })).toBe('\\left(\\tfrac{1}{2},\\ (-\\tfrac{1}{2},\\ 0,\\ 1)\\right)');
  });

  it('says the same in text as in TeX where the numbers are decimals', () => {
    for (const q of [[0.5, -0.5, 0.25, -1], [-0.3827, 0, 0, -0.9239], [0, 1, -1, 0], [-0, 0, 0, -0.00001]]) {
      const n = new Numbers(4, 'hamilton');
      const shown = { w: q[0], x: q[1], y: q[2], z: q[3] };
      expect(n.quatText(shown)).toBe(n.quat(shown).replace(/-/g, '−'));
      expect(n.vecText(q)).toBe(n.vec(q).replace(/-/g, '−').replace(/,\\ /g, ', '));
      expect(quaternionText(q, shortest)).toBe(quaternionTex(q, shortest).replace(/-/g, '−'));
    }
  });

  it('writes derivations at a fixed precision, or exactly', () => {
    const n = new Numbers(3, 'scalar-vector');
    expect(n.quat({ w: 0.70711, x: 0, y: -0.70711, z: 0 })).toBe('\\left(0.707,\\ (0,\\ -0.707,\\ 0)\\right)');
    expect(n.matrix([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16])).toBe('\\begin{pmatrix}1 & 5 & 9 & 13\\\\2 & 6 & 10 & 14\\\\3 & 7 & 11 & 15\\\\4 & 8 & 12 & 16\\end{pmatrix}');
    expect([n.num(-0.0001), n.numText(-1.5), n.num(Infinity), n.small(2.2e-16)]).toEqual(['0', '−1.5', 'Infinity', '2.2\\times 10^{-16}']);
    const exact = new ExactNumbers();
    expect([exact.num(-R), exact.numText(-R), exact.quatText({ w: R, x: R, y: 0, z: 0 })]).toEqual(['-\\tfrac{\\sqrt{2}}{2}', '−√2/2', '√2/2 + √2/2 i']);
  });
});

describe('web/src', () => {
  it('writes no sign by hand outside core/format.ts', () => {
    const root = new URL('../../web/src/', import.meta.url).pathname;
    const offenders: string[] = [];
    const walk = (dir: string) => {
      for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
        const file = path.join(dir, entry.name);
        if (entry.isDirectory()) {
          if (entry.name !== 'generated') walk(file);
        } else if (file.endsWith('.ts') && !file.endsWith(path.join('core', 'format.ts'))) {
          fs.readFileSync(file, 'utf8').split('\n').forEach((line, k) => {
            // A hyphen turned into a minus, or a minus chosen by a sign test.
            if (/replace\(\s*(['"]-['"]|\/-\/g?)\s*,\s*['"]−['"]|\?\s*'−'\s*:/.test(line)) offenders.push(`${path.relative(root, file)}:${k + 1}`);
          });
        }
      }
    };
    walk(root);
    expect(offenders).toEqual([]);
  });
});
