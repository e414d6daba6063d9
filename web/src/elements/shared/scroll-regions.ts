// A formula wider than its box scrolls sideways (overflow-x: auto), as on a phone. Keyboard
// users must be able to scroll it too (WCAG 2.1.1; axe's scrollable-region-focusable):
// while a region overflows it is a tab stop, and only then, so that a wide page gets no
// extra tab stops. Checked again when the element is resized or its content changes.

/** What can scroll sideways in the elements' shadow DOM (formulas, givens, rows of the slerp formula, code). */
const SCROLLERS = '.formula, .substituted, .result, .tex, .given, .general, .row, pre';
/** Marks the tab stops set here, so that a tabindex of the element's own is never removed. */
const MARK = 'data-scroll-stop';

/** Makes each region of `root` that overflows sideways a tab stop. */
function update(root: ShadowRoot): void {
  for (const region of root.querySelectorAll<HTMLElement>(SCROLLERS)) {
    const overflowing = region.scrollWidth > region.clientWidth + 1 && /auto|scroll/.test(getComputedStyle(region).overflowX);
    if (overflowing && !region.hasAttribute('tabindex')) {
      region.tabIndex = 0;
      region.setAttribute(MARK, '');
    } else if (!overflowing && region.hasAttribute(MARK)) {
      region.removeAttribute('tabindex');
      region.removeAttribute(MARK);
    }
  }
}

/**
 * Keeps the overflowing regions of `root` reachable by keyboard while `host` is connected;
 * returns the stop (call it on disconnect).
 */
export function watchScrollRegions(host: HTMLElement, root: ShadowRoot): () => void {
  let frame = 0;
  const soon = () => {
    if (!frame) frame = requestAnimationFrame(() => {
      frame = 0;
      update(root);
    });
  };
  const resized = new ResizeObserver(soon);
  const changed = new MutationObserver(soon);
  resized.observe(host);
  changed.observe(root, { childList: true, subtree: true, characterData: true });
  // KaTeX's fonts arriving change the formulas' widths, not the DOM.
  document.fonts?.addEventListener('loadingdone', soon);
  soon();
  return () => {
    resized.disconnect();
    changed.disconnect();
    document.fonts?.removeEventListener('loadingdone', soon);
    cancelAnimationFrame(frame);
    frame = 0;
  };
}
