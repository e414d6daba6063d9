// The to-matrix exercise type: what the element shows of it, its title, hints and
// worked solution (what the core says of it: ./words.ts).
import { matrixTex, numberTex } from '../../core/format.js';
import { MATRIX_COLUMNS } from '../../elements/shared/matrix-columns.js';
import { type TypeSolution, given, num, sol } from '../solution.js';

export const toMatrixSolution: TypeSolution = {
  title: 'Quaternion to rotation matrix',
  unmatchedParts: {
    matrix: 'Not the matrix of q: recheck the entries one by one, the diagonal first.',
  },
  steps(ex) {
    const [s, x, y, z] = given(ex, 'q');
    return [
      { id: 'q', title: 'The components', tex: `s = ${numberTex(s)},\\ x = ${numberTex(x)},\\ y = ${numberTex(y)},\\ z = ${numberTex(z)}` },
      {
        id: 'matrix',
        title: 'The rotation matrix',
        tex:
          `M = \\begin{pmatrix} 1 - 2(y^2 + z^2) & 2xy - 2sz & 2xz + 2sy \\\\ 2xy + 2sz & 1 - 2(x^2 + z^2) & 2yz - 2sx \\\\ 2xz - 2sy & 2yz + 2sx & 1 - 2(x^2 + y^2) \\end{pmatrix}` +
          `\\\\ = ${matrixTex(sol(ex, 0))}`,
        note: MATRIX_COLUMNS,
      },
    ];
  },
  hints(ex) {
    const [s, x, y, z] = given(ex, 'q');
    const xyzw = ex.given.some((g) => g.kind === 'quaternion-xyzw');
    return [
      `Start by naming the components${xyzw ? ' (the list is x, y, z, w: s is its last number)' : ''}: s = ${num(s)}, x = ${num(x)}, y = ${num(y)}, z = ${num(z)}.`,
      'The diagonal entries need only the squares of x, y and z; every other entry pairs a product of two of x, y, z with s times the third.',
      'Mirror entries (row i, column j and row j, column i) share the product of two components and differ only in the sign of the s term: work out one of each pair, then flip that sign.',
    ];
  },
};
