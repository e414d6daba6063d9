// <quatlab-exercise>'s progress in localStorage. The item is named "quatlab:" + the author's
// storage-key, so that a storage-key from an embed link cannot name another key of the page's
// origin (a session token, another app's state); it holds
//   { "quatlab": "progress", "entries": { "<type>:<level>:<mode>": { seed, attempts, correct, score } } }
// and an item without that mark is someone else's: it is never overwritten. Every entry read
// back is checked, since any script of the origin can write there.

/** What every storage item name starts with. */
export const STORAGE_PREFIX = 'quatlab:';

const MARK = 'progress';

/** One problem's progress: the seed last shown, checked attempts at it, solved, best score. */
export interface Progress {
  seed: number;
  attempts: number;
  correct: boolean;
  score: number;
}

const isCount = (n: unknown, max: number) => typeof n === 'number' && Number.isInteger(n) && n >= 0 && n <= max;

function isProgress(p: unknown): p is Progress {
  if (typeof p !== 'object' || p === null) return false;
  const { seed, attempts, correct, score } = p as Record<string, unknown>;
  return isCount(seed, 0xffffffff) && isCount(attempts, Number.MAX_SAFE_INTEGER) && typeof correct === 'boolean' && typeof score === 'number' && score >= 0 && score <= 1;
}

/** The progress kept under one storage-key. */
export class ProgressStore {
  readonly item: string;

  constructor(key: string) {
    this.item = STORAGE_PREFIX + key;
  }

  /** The valid entries; `undefined` when the item holds a value quatlab did not write. */
  #entries(): Record<string, Progress> | undefined {
    let text: string | null;
    try {
      text = localStorage.getItem(this.item);
    } catch {
      return {}; // storage blocked: progress is optional
    }
    if (text === null) return {};
    let value: unknown;
    try {
      value = JSON.parse(text);
    } catch {
      return undefined;
    }
    const { quatlab, entries } = (typeof value === 'object' && value !== null ? value : {}) as Record<string, unknown>;
    if (quatlab !== MARK || typeof entries !== 'object' || entries === null) return undefined;
    return Object.fromEntries(Object.entries(entries).filter(([, p]) => isProgress(p))) as Record<string, Progress>;
  }

  /** Why progress is not kept here (the item is not quatlab's), or undefined. */
  problem(): string | undefined {
    return this.#entries() ? undefined : `localStorage item "${this.item}" holds a value quatlab did not write; progress is not saved`;
  }

  /** The progress of problem `id`, if a valid one is stored. */
  get(id: string): Progress | undefined {
    return this.#entries()?.[id];
  }

  /** Stores `update(before)` for problem `id`, unless the item is someone else's. */
  update(id: string, update: (before: Progress | undefined) => Progress): void {
    const entries = this.#entries();
    if (!entries) return;
    entries[id] = update(entries[id]);
    try {
      localStorage.setItem(this.item, JSON.stringify({ quatlab: MARK, entries }));
    } catch {
      // storage full or blocked: progress is optional
    }
  }
}
