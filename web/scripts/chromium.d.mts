/** Flags that work headless as root in a container; WebGL2 renders through SwiftShader. */
export const CHROMIUM_ARGS: string[];
/** The Chromium binary; throws, saying how to get one, when there is none. */
export function chromiumPath(): string;
/** The looks the screenshot scripts take each page in: light, dark and a 320 px phone width. */
export const SCREENSHOT_VARIANTS: { name: string; colorScheme: 'light' | 'dark'; viewport: { width: number; height: number } }[];
/** Where the screenshot scripts write (test-results/screenshots/, not committed), made if missing. */
export function screenshotsFolder(): URL;
/** Screenshots each widget `selector` finds on `url` in each variant, as `<prefix>-<n>-<variant>.png`; prints counts, page width and console errors. */
export function screenshotWidgets(browser: import('playwright-core').Browser, options: { url: string; selector: string; prefix: string; settleMs?: number }): Promise<void>;
