export const WEBKIT_HINT: string;
export function webkitInstalled(): boolean;
export interface WebKitSession {
  goto(url: string): Promise<void>;
  evaluate<T, A extends unknown[]>(fn: (...args: A) => T, ...args: A): Promise<Awaited<T>>;
  close(): Promise<void>;
}
export function launchWebKit(): Promise<WebKitSession>;
