// The KaTeX fonts the derivations use, as data URLs, so the elements need no asset set-up in
// any bundler and work offline. Which fonts: those the pages of every element load (checked
// with document.fonts); KaTeX's AMS and Main-Italic (45 KB) are never used by the TeX the
// elements write. Each is subset at build time to the characters that TeX can use
// (web/scripts/katex-glyphs.mjs; tests/node/katex-glyphs.test.ts checks every character drawn
// is kept). The embed in parts swaps this module for katex-font-files.ts (files beside it).
import mainBold from '../../generated-fonts/KaTeX_Main-Bold.woff2?inline';
import mainRegular from '../../generated-fonts/KaTeX_Main-Regular.woff2?inline';
import mathItalic from '../../generated-fonts/KaTeX_Math-Italic.woff2?inline';
import size1 from '../../generated-fonts/KaTeX_Size1-Regular.woff2?inline';
import size2 from '../../generated-fonts/KaTeX_Size2-Regular.woff2?inline';
import size3 from '../../generated-fonts/KaTeX_Size3-Regular.woff2?inline';
import size4 from '../../generated-fonts/KaTeX_Size4-Regular.woff2?inline';

/** Each font's URL by its KaTeX file name. */
export const FONTS: Record<string, string> = {
  'KaTeX_Main-Bold': mainBold,
  'KaTeX_Main-Regular': mainRegular,
  'KaTeX_Math-Italic': mathItalic,
  'KaTeX_Size1-Regular': size1,
  'KaTeX_Size2-Regular': size2,
  'KaTeX_Size3-Regular': size3,
  'KaTeX_Size4-Regular': size4,
};
