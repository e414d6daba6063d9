// The LMS's SCORM run-time API, found and spoken to the same way for 1.2 (`API`, LMS…
// calls, cmi.core.*) and 2004 (`API_1484_11`, cmi.*): the data model's names and formats
// differ, the bridge's reports do not.
import type { ScormVersion } from './package.js';

interface Api12 {
  LMSInitialize(arg: ''): string;
  LMSFinish(arg: ''): string;
  LMSGetValue(key: string): string;
  LMSSetValue(key: string, value: string): string;
  LMSCommit(arg: ''): string;
  LMSGetLastError(): string | number;
}

interface Api2004 {
  Initialize(arg: ''): string;
  Terminate(arg: ''): string;
  GetValue(key: string): string;
  SetValue(key: string, value: string): string;
  Commit(arg: ''): string;
  GetLastError(): string | number;
}

const API_NAME = { '1.2': 'API', '2004': 'API_1484_11' } as const;

// The run-time spec's search: up the parent chain from this window (at most 500 steps in
// 2004's algorithm, 7 in 1.2's sample; 500 here, cheap), then from the opener's.
const MAX_STEPS = 500;

/** The API object named for `version` in `win`, its parents, or its opener's chain. */
export function findApi(win: Window, version: ScormVersion): unknown {
  const name = API_NAME[version];
  const search = (start: Window | null | undefined): unknown => {
    let w = start;
    for (let step = 0; w && step <= MAX_STEPS; step++) {
      try {
        const api = (w as unknown as Record<string, unknown>)[name];
        if (api && typeof api === 'object') return api;
      } catch {
        return undefined; // a frame of another origin: the search stops there
      }
      let parent: Window | null;
      try {
        parent = w.parent;
      } catch {
        return undefined;
      }
      if (!parent || parent === w) return undefined;
      w = parent;
    }
    return undefined;
  };
  let opener: Window | null | undefined;
  try {
    opener = win.top?.opener ?? win.opener;
  } catch {
    opener = undefined;
  }
  return search(win) ?? search(opener);
}

/** The names of what the bridge writes, per version. */
export interface CmiNames {
  scoreRaw: string;
  scoreMin: string;
  scoreMax: string;
  suspend: string;
  exit: string;
  sessionTime: string;
  entry: string;
  mastery: string;
}

const NAMES: Record<ScormVersion, CmiNames> = {
  '1.2': {
    scoreRaw: 'cmi.core.score.raw', scoreMin: 'cmi.core.score.min', scoreMax: 'cmi.core.score.max',
    suspend: 'cmi.suspend_data', exit: 'cmi.core.exit', sessionTime: 'cmi.core.session_time',
    entry: 'cmi.core.entry', mastery: 'cmi.student_data.mastery_score',
  },
  '2004': {
    scoreRaw: 'cmi.score.raw', scoreMin: 'cmi.score.min', scoreMax: 'cmi.score.max',
    suspend: 'cmi.suspend_data', exit: 'cmi.exit', sessionTime: 'cmi.session_time',
    entry: 'cmi.entry', mastery: 'cmi.scaled_passing_score',
  },
};

/** A session with the LMS: initialised when made, every call guarded (an LMS that throws does not break the page). */
export class LmsSession {
  readonly names: CmiNames;
  /** The calls that the LMS refused: `key=value → error code`, for the tests and a curious author. */
  readonly refused: string[] = [];
  #finished = false;

  private constructor(readonly version: ScormVersion, private readonly api: Api12 | Api2004) {
    this.names = NAMES[version];
  }

  /** Finds the API of `preferred` (then of the other version) and initialises it; undefined without an LMS. */
  static open(win: Window, preferred: ScormVersion): LmsSession | undefined {
    for (const version of preferred === '1.2' ? (['1.2', '2004'] as const) : (['2004', '1.2'] as const)) {
      const api = findApi(win, version);
      if (!api) continue;
      const session = new LmsSession(version, api as Api12 | Api2004);
      if (session.#call(() => (version === '1.2' ? (api as Api12).LMSInitialize('') : (api as Api2004).Initialize(''))) === 'true') return session;
    }
    return undefined;
  }

  get(key: string): string {
    const api = this.api;
    return String(this.#call(() => ('LMSGetValue' in api ? api.LMSGetValue(key) : api.GetValue(key))) ?? '');
  }

  set(key: string, value: string | number): boolean {
    const api = this.api;
    const text = String(value);
    const ok = this.#call(() => ('LMSSetValue' in api ? api.LMSSetValue(key, text) : api.SetValue(key, text))) === 'true';
    if (!ok) this.refused.push(`${key}=${text} → ${this.#call(() => ('LMSGetLastError' in api ? api.LMSGetLastError() : api.GetLastError()))}`);
    return ok;
  }

  commit(): void {
    const api = this.api;
    this.#call(() => ('LMSCommit' in api ? api.LMSCommit('') : api.Commit('')));
  }

  /** Terminates the session, once. */
  finish(): void {
    if (this.#finished) return;
    this.#finished = true;
    const api = this.api;
    this.#call(() => ('LMSFinish' in api ? api.LMSFinish('') : api.Terminate('')));
  }

  get finished(): boolean {
    return this.#finished;
  }

  #call<T>(f: () => T): T | undefined {
    try {
      return f();
    } catch {
      return undefined;
    }
  }
}

/** A SCORM 1.2 CMITimespan, HHHH:MM:SS.SS. */
export function timespan12(seconds: number): string {
  const s = Math.max(0, seconds);
  const h = Math.min(9999, Math.floor(s / 3600));
  const m = Math.floor((s % 3600) / 60);
  const rest = (Math.round((s % 60) * 100) / 100).toFixed(2).padStart(5, '0');
  return `${String(h).padStart(4, '0')}:${String(m).padStart(2, '0')}:${rest === '60.00' ? '59.99' : rest}`;
}

/** A SCORM 1.2 CMITime, HH:MM:SS, of `date`'s local time. */
export function time12(date: Date): string {
  return [date.getHours(), date.getMinutes(), date.getSeconds()].map((n) => String(n).padStart(2, '0')).join(':');
}

/** A SCORM 2004 timeinterval (ISO 8601), seconds to the hundredth: PT12.34S. */
export function interval2004(seconds: number): string {
  return `PT${Math.round(Math.max(0, seconds) * 100) / 100}S`;
}

/**
 * A SCORM 2004 time in UTC: to the hundredth of a second, as the data model allows a zone
 * only after a fraction (YYYY-MM-DDThh:mm:ss.sZ; scorm-again refuses ss followed by Z, 406).
 */
export function time2004(date: Date): string {
  return `${date.toISOString().slice(0, 22)}Z`;
}

/**
 * A fill-in learner_response for SCORM 2004 from the parts joined by [,]: each part at most
 * 250 characters, and none starting with `{` (read as a {lang=…} or {case_matters=…}
 * delimiter): scorm-again refuses either (406).
 */
export function learnerResponse2004(response: string): string {
  return response.split('[,]').map((part) => (part.startsWith('{') ? ` ${part}` : part).slice(0, 250)).join('[,]').slice(0, 4000);
}
