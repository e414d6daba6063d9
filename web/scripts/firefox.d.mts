import type { Browser } from 'puppeteer-core';

export function firefoxPath(): string | null;
export const FIREFOX_HINT: string;
export function launchFirefox(): Promise<Browser>;
