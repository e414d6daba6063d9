// <quatlab-exercise>'s progress in localStorage. The item is named "quatlab:" + the author's
// storage-key, so that a storage-key from an embed link cannot name another key of the page's
// origin (a session token, another app's state); it holds
//   { "quatlab": "progress", "entries": { "<type>:<level>:<mode>": { seed, attempts, correct, score } } }
// and an item without that mark is someone else's: it is never overwritten. Every entry read
// back is checked, ranges as well as types, since any script of the origin can write there.
// What is kept per key is capped (entries and characters), so that reading it back on each
// check stays instant: an item beyond the caps is not one quatlab wrote, and is left alone.

/** What every storage item name starts with. */
export const STORAGE_PREFIX = 'quatlab:';

const MARK = 'progress';

/** The most attempts counted at one problem (more are not counted: a number a student can read). */
export const MAX_ATTEMPTS = 9999;
/** The most problems kept per key (one per type, level and mode: 8 × 3, rotate-vector's steps too, is 27). */
export const MAX_ENTRIES = 64;
/** The most characters a progress item has (64 entries at ~90 characters each fit). */
export const MAX_ITEM_LENGTH = 8192;

/** A problem's id: `<type>:<level>:<mode>`. */
const PROBLEM_ID = /^[a-z]+(?:-[a-z]+)*:[123]:(?:final|steps)$/;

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
  return isCount(seed, 0xffffffff) && isCount(attempts, MAX_ATTEMPTS) && typeof correct === 'boolean' && typeof score === 'number' && score >= 0 && score <= 1;
}

/** The progress kept under one storage-key. */
export class ProgressStore {
  readonly item: string;

  constructor(key: string) {
    this.item = STORAGE_PREFIX + key;
  }

  /** The valid entries; `undefined` when the item holds a value quatlab did not write. */
  #entries(): Record<string, Progress> | undefined {
    const read = this.#read();
    return typeof read === 'string' ? undefined : read;
  }

  /** The valid entries, or why the item is not quatlab's. */
  #read(): Record<string, Progress> | string {
    let text: string | null;
    try {
      text = localStorage.getItem(this.item);
    } catch {
      return {}; // storage blocked: progress is optional
    }
    if (text === null) return {};
    const notOurs = 'holds a value quatlab did not write';
    // Not parsed at all past the cap: quatlab never writes that much.
    if (text.length > MAX_ITEM_LENGTH) return `holds ${text.length} characters, more than quatlab keeps (at most ${MAX_ITEM_LENGTH})`;
    let value: unknown;
    try {
      value = JSON.parse(text);
    } catch {
      return notOurs;
    }
    const { quatlab, entries } = (typeof value === 'object' && value !== null ? value : {}) as Record<string, unknown>;
    if (quatlab !== MARK || typeof entries !== 'object' || entries === null) return notOurs;
    const kept = Object.entries(entries).filter(([id, p]) => PROBLEM_ID.test(id) && isProgress(p));
    if (kept.length > MAX_ENTRIES) return `holds ${kept.length} problems, more than quatlab keeps (at most ${MAX_ENTRIES})`;
    return Object.fromEntries(kept) as Record<string, Progress>;
  }

  /** Why progress is not kept here (the item is not quatlab's), or undefined. */
  problem(): string | undefined {
    const read = this.#read();
    return typeof read === 'string' ? `localStorage item "${this.item}" ${read}; progress is not saved` : undefined;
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
