// Helpers shared by the browser tests.

/** Resolves after `n` animation frames (the elements draw in the next one). */
export const frames = (n = 2) => new Promise<void>((resolve) => {
  const tick = (left: number) => (left === 0 ? resolve() : requestAnimationFrame(() => tick(left - 1)));
  tick(n);
});

/** Sum of a 3D view's pixels: 0 while nothing is drawn, and changes when what it shows changes. */
export function canvasPixels(canvas: HTMLCanvasElement): number {
  const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
  let sum = 0;
  for (let i = 0; i < data.length; i += 7) sum += data[i] * ((i % 13) + 1);
  return sum;
}
