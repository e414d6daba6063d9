// What the SCORM bridge keeps of a page's exercises between answers and sessions, and the
// score it reports: a set's own score when the page has a <quatlab-exercise-set>, else the
// mean of the page's plain exercises (an exercise not yet answered counts 0). Pure: no DOM,
// no LMS, so Node tests read it directly.

/** One exercise's record: its best score so far, so a right answer is not lost to a later slip. */
export interface ExerciseRecord {
  /** Which exercise: `p3` for the page's fourth plain exercise (whatever problem it shows), else the id. */
  key: string;
  id: string;
  type: string;
  seed: number;
  level: number;
  correct: boolean;
  best: number;
  attempts: number;
  diagnoses: string[];
  /** Its `cmi.interactions.n` index; −1 until it is next written (the LMS lost the one it had). */
  interaction: number;
}

export interface SetScore {
  score: number;
  maxScore: number;
  scaled: number;
  complete: boolean;
}

export interface Score {
  raw: number;
  max: number;
  scaled: number;
  /** Every exercise answered (or the set complete). */
  complete: boolean;
  answered: number;
  total: number;
}

/** 1.2 allows 4,096 characters of suspend_data (2004: 64,000). */
export const SUSPEND_LIMIT = { '1.2': 4096, '2004': 64000 } as const;

export class Tracker {
  readonly records: ExerciseRecord[] = [];
  set: SetScore | undefined;
  /** The seeds drawn by the page's exercises that have no seed attribute, in page order, for resume. */
  seeds: (number | null)[] = [];
  /** The next free `cmi.interactions.n` index. */
  nextInteraction = 0;

  /** `total`: how many plain exercises the page has. */
  constructor(public total: number) {}

  /**
   * Records an answer to the page's plain exercise number `slot` (undefined for one of a set);
   * returns the exercise's record (a new one gets the next interaction index). A new problem
   * in the same plain exercise keeps its record, its best score and its interaction.
   */
  answer(a: { type: string; seed: number; level: number; correct: boolean; score: number; attempts: number; diagnoses: { code: string }[] }, slot?: number): ExerciseRecord {
    const id = interactionId(a.type, a.seed, a.level);
    const key = slot === undefined ? id : `p${slot}`;
    let record = this.records.find((r) => r.key === key);
    if (!record) {
      record = { key, id, type: a.type, seed: a.seed, level: a.level, correct: false, best: 0, attempts: 0, diagnoses: [], interaction: -1 };
      this.records.push(record);
    }
    if (record.interaction < 0) record.interaction = this.nextInteraction++;
    if (record.id !== id) Object.assign(record, { id, type: a.type, seed: a.seed, level: a.level, correct: false, attempts: 0 });
    record.correct ||= a.correct;
    record.best = Math.max(record.best, clamp01(a.score));
    record.attempts = Math.max(record.attempts, a.attempts);
    record.diagnoses = a.diagnoses.map((d) => d.code);
    return record;
  }

  score(): Score {
    if (this.set) {
      const { score, maxScore, scaled, complete } = this.set;
      return { raw: score, max: maxScore, scaled: clamp01(scaled), complete, answered: this.records.length, total: Math.max(this.total, this.records.length) };
    }
    const total = Math.max(this.total, this.records.length);
    const raw = this.records.reduce((sum, r) => sum + r.best, 0);
    return { raw, max: total, scaled: total ? clamp01(raw / total) : 0, complete: total > 0 && this.records.length >= total, answered: this.records.length, total };
  }

  /** The records as suspend_data, within `limit` characters (the oldest kept when not all fit). */
  suspendData(limit: number): string {
    const encode = (records: ExerciseRecord[]) => JSON.stringify({
      v: 1,
      r: records.map((r) => [r.key, r.type, r.seed, r.level, r.correct ? 1 : 0, Math.round(r.best * 1000) / 1000, r.attempts, r.interaction, r.diagnoses.join(' ')]),
      ...(this.set ? { set: [this.set.score, this.set.maxScore, this.set.scaled, this.set.complete ? 1 : 0] } : {}),
      ...(this.seeds.some((s) => s !== null) ? { seeds: this.seeds } : {}),
    });
    let kept = this.records.length;
    let text = encode(this.records);
    while (text.length > limit && kept > 0) text = encode(this.records.slice(0, --kept));
    return text.length <= limit ? text : '';
  }

  /** Reads what {@link suspendData} wrote; ignores anything else (a package's older data, a hand edit). */
  resume(text: string): void {
    let data: unknown;
    try {
      data = JSON.parse(text);
    } catch {
      return;
    }
    if (!data || typeof data !== 'object' || (data as { v?: unknown }).v !== 1) return;
    const { r, set, seeds } = data as { r?: unknown; set?: unknown; seeds?: unknown };
    if (Array.isArray(r)) {
      for (const row of r) {
        if (!Array.isArray(row) || row.length < 9) continue;
        const [key, type, seed, level, correct, best, attempts, interaction, diagnoses] = row as unknown[];
        if (typeof key !== 'string' || typeof type !== 'string' || !isCount(seed) || !isCount(level) || typeof best !== 'number' || !isCount(attempts) || !isCount(interaction) || typeof diagnoses !== 'string') continue;
        this.records.push({ key, id: interactionId(type, seed, level), type, seed, level, correct: correct === 1, best: clamp01(best), attempts, diagnoses: diagnoses ? diagnoses.split(' ') : [], interaction });
      }
    }
    if (Array.isArray(set) && set.length === 4 && set.slice(0, 3).every((x) => typeof x === 'number' && Number.isFinite(x))) {
      this.set = { score: set[0], maxScore: set[1], scaled: set[2], complete: set[3] === 1 };
    }
    if (Array.isArray(seeds)) this.seeds = seeds.map((s) => (isCount(s) ? s : null));
    this.nextInteraction = Math.max(0, ...this.records.map((r) => r.interaction + 1));
  }

  /**
   * The LMS holds `kept` interactions (cmi.interactions._count): a record whose index it does
   * not hold gets a new one, after those, when it is next answered (an index past the count
   * would be refused).
   */
  keepInteractions(kept: number): void {
    for (const r of this.records) if (r.interaction >= kept) r.interaction = -1;
    this.nextInteraction = Math.max(kept, ...this.records.map((r) => r.interaction + 1));
  }
}

/** An interaction id from the exercise's type, seed and level: `rotate-vector-7-L1` (a SCORM 1.2 CMIIdentifier too). */
export function interactionId(type: string, seed: number, level: number): string {
  return `${type.replace(/[^A-Za-z0-9-]/g, '_')}-${seed}-L${level}`;
}

function isCount(x: unknown): x is number {
  return typeof x === 'number' && Number.isInteger(x) && x >= 0;
}

function clamp01(x: number): number {
  return Number.isFinite(x) ? Math.min(1, Math.max(0, x)) : 0;
}
