// The embed in parts' stand-in for katex-fonts.ts (web/scripts/build-elements.mjs): the same
// fonts as files beside the bundle's parts, so that a page fetches only the faces its formulas
// draw (a FontFace with a URL loads when first used). The URL is made at run time from the
// part's own address: a bundler would otherwise inline the file.
const NAMES = ['KaTeX_Main-Bold', 'KaTeX_Main-Regular', 'KaTeX_Math-Italic', 'KaTeX_Size1-Regular', 'KaTeX_Size2-Regular', 'KaTeX_Size3-Regular', 'KaTeX_Size4-Regular'];
const here = import.meta.url;

/** Each font's URL by its KaTeX file name. */
export const FONTS: Record<string, string> = Object.fromEntries(NAMES.map((name) => [name, new URL(`${name}.woff2`, here).href]));
