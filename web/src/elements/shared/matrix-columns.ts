// Words shared by the rotation element's matrix step and the to-matrix worked solution.

/** What the columns of the rotation matrix are, for the matrix step and the to-matrix solution. */
export const MATRIX_COLUMNS =
  'Its columns are where the basis vectors go: q x̂ q⁻¹, q ŷ q⁻¹, q ẑ q⁻¹ (x̂, ŷ, ẑ the unit vectors along x, y, z). They are orthonormal, so Mᵀ M = I and ' +
  'the transpose Mᵀ = M⁻¹ is the inverse rotation, q⁻¹ (its columns are M’s rows).';
// How programs store M (three.js and WebGL: column-major, so the 16 numbers read row by row
// give Mᵀ) is for programmers: it is on the docs' conventions page, not in the students' note.
