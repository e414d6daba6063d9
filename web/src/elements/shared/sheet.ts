// Constructed style sheets: shadow roots adopt them (one parse per page, however many
// elements), and CSP allows them without style-src 'unsafe-inline'.

/**
 * A getter of one sheet holding `css`, made on first use (not at import: Node, which has no
 * CSSStyleSheet, imports the element modules too).
 */
export function constructedSheet(css: string): () => CSSStyleSheet {
  let sheet: CSSStyleSheet | undefined;
  return () => {
    if (!sheet) {
      sheet = new CSSStyleSheet();
      sheet.replaceSync(css);
    }
    return sheet;
  };
}
