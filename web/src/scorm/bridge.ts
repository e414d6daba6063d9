// The SCORM runtime bridge: on a page in an LMS, it finds the run-time API (lms.ts),
// initialises, and reports what the page's exercises do: after each `quatlab-answer` (and
// each `quatlab-set-progress` / `quatlab-set-complete`) the score, the status, one
// cmi.interactions.n per exercise and suspend_data, then commits; on leaving the page it
// writes the session time and exit and terminates. Without an API it does nothing, and
// the page works as a plain page.
import { LmsSession, interval2004, learnerResponse2004, time12, time2004, timespan12 } from './lms.js';
import { DEFAULT_MASTERY, type ScormVersion } from './package.js';
import { SUSPEND_LIMIT, Tracker, type ExerciseRecord } from './tracker.js';
import { durationSeconds } from './xapi.js';

/** What the bridge reads of a `quatlab-answer` detail (ExerciseAnswerDetail, with its xAPI statement). */
interface AnswerDetail {
  type: string;
  seed: number;
  level: number;
  correct: boolean;
  score: number;
  attempts: number;
  diagnoses: { code: string }[];
  statement?: { result?: { response?: string; duration?: string } };
}

/** The set's `quatlab-set-progress` / `quatlab-set-complete` detail. */
interface SetDetail {
  score: number;
  maxScore: number;
  scaled: number;
  passed: boolean;
  exercises: unknown[];
}

export interface BridgeOptions {
  version: ScormVersion;
  /** The scaled score that passes when the LMS gives none (the manifest's mastery). */
  mastery?: number;
}

export interface Bridge {
  session: LmsSession;
  tracker: Tracker;
  /** Ends the session as leaving the page does. */
  finish(): void;
}

// The page's plain exercises: not those of a set, which the set scores.
const PLAIN_EXERCISES = 'quatlab-exercise:not(quatlab-exercise-set quatlab-exercise)';

/** Starts the bridge on `win`'s document; undefined when no LMS API is found. */
export function startScormBridge(win: Window, options: BridgeOptions): Bridge | undefined {
  const session = LmsSession.open(win, options.version);
  if (!session) return undefined;
  const doc = win.document;
  const v12 = session.version === '1.2';
  const started = Date.now();
  const tracker = new Tracker(0);
  tracker.resume(session.get(session.names.suspend));
  tracker.keepInteractions(Number(session.get('cmi.interactions._count')) || 0);
  const mastery = lmsMastery(session) ?? options.mastery ?? DEFAULT_MASTERY;

  const plainExercises = () => [...doc.querySelectorAll<HTMLElement>(PLAIN_EXERCISES)];
  const onReady = () => {
    const exercises = plainExercises();
    tracker.total = exercises.length;
    // Exercises without a seed draw one each visit: back from a suspended session, they get the same problem again.
    exercises.forEach((el, i) => {
      const seed = tracker.seeds[i];
      if (!el.hasAttribute('seed') && typeof seed === 'number') el.setAttribute('seed', String(seed));
    });
    // Not started ('' from an LMS that leaves it unset): started now.
    if (['not attempted', 'unknown', ''].includes(session.get(v12 ? 'cmi.core.lesson_status' : 'cmi.completion_status'))) {
      session.set(v12 ? 'cmi.core.lesson_status' : 'cmi.completion_status', 'incomplete');
      session.commit();
    }
  };
  if (doc.readyState === 'loading') doc.addEventListener('DOMContentLoaded', onReady, { once: true });
  else onReady();

  const report = () => {
    // A page with a set is scored by the set: its exercises' answers alone would look complete after the first.
    if (!tracker.set && doc.querySelector('quatlab-exercise-set')) {
      session.set(session.names.suspend, tracker.suspendData(SUSPEND_LIMIT[session.version]));
      session.commit();
      return;
    }
    const score = tracker.score();
    if (v12) {
      // 1.2: raw is 0–100 and there is no cmi.core.score.scaled (scorm-again refuses it, 401).
      session.set(session.names.scoreRaw, round(score.scaled * 100, 2));
      session.set(session.names.scoreMin, 0);
      session.set(session.names.scoreMax, 100);
      session.set('cmi.core.lesson_status', !score.complete ? 'incomplete' : score.scaled >= mastery ? 'passed' : 'failed');
    } else {
      // 2004: scaled in [−1, 1], and raw as well (a player that reads only raw still shows a score).
      session.set('cmi.score.scaled', round(score.scaled, 4));
      session.set(session.names.scoreRaw, round(score.raw, 4));
      session.set(session.names.scoreMin, 0);
      session.set(session.names.scoreMax, round(score.max, 4));
      if (score.total > 0) session.set('cmi.progress_measure', round(Math.min(1, score.answered / score.total), 4));
      session.set('cmi.completion_status', score.complete ? 'completed' : 'incomplete');
      session.set('cmi.success_status', !score.complete ? 'unknown' : score.scaled >= mastery ? 'passed' : 'failed');
    }
    session.set(session.names.suspend, tracker.suspendData(SUSPEND_LIMIT[session.version]));
    session.commit();
  };

  doc.addEventListener('quatlab-answer', (e) => {
    const detail = (e as CustomEvent<AnswerDetail>).detail;
    if (!detail || typeof detail.type !== 'string') return;
    const exercises = plainExercises();
    const slot = exercises.indexOf(e.target as HTMLElement);
    const record = tracker.answer(detail, slot < 0 ? undefined : slot);
    if (slot >= 0) rememberSeed(tracker, exercises, slot, detail.seed);
    writeInteraction(session, record, detail);
    report();
  });
  const onSet = (complete: boolean) => (e: Event) => {
    const d = (e as CustomEvent<SetDetail>).detail;
    if (!d || ![d.score, d.maxScore, d.scaled].every(Number.isFinite)) return;
    tracker.set = { score: d.score, maxScore: d.maxScore, scaled: d.scaled, complete: complete || tracker.set?.complete === true };
    report();
  };
  doc.addEventListener('quatlab-set-progress', onSet(false));
  doc.addEventListener('quatlab-set-complete', onSet(true));

  const finish = () => {
    if (session.finished) return;
    const seconds = (Date.now() - started) / 1000;
    const complete = tracker.score().complete;
    session.set(session.names.sessionTime, v12 ? timespan12(seconds) : interval2004(seconds));
    // Suspend while unfinished, so the LMS offers the same attempt (with suspend_data) next time.
    session.set(session.names.exit, complete ? (v12 ? '' : 'normal') : 'suspend');
    session.commit();
    session.finish();
  };
  win.addEventListener('pagehide', finish);
  win.addEventListener('beforeunload', finish);
  return { session, tracker, finish };
}

/** cmi.interactions.n of the exercise (its index kept from its first answer on). */
function writeInteraction(session: LmsSession, record: ExerciseRecord, detail: AnswerDetail): void {
  const n = `cmi.interactions.${record.interaction}`;
  const response = detail.statement?.result?.response ?? '';
  const latency = durationSeconds(detail.statement?.result?.duration);
  const now = new Date();
  session.set(`${n}.id`, record.id);
  session.set(`${n}.type`, 'fill-in');
  if (session.version === '1.2') {
    // 1.2 has no description: the diagnosis codes stay in suspend_data.
    session.set(`${n}.time`, time12(now));
    session.set(`${n}.student_response`, response.slice(0, 255));
    session.set(`${n}.result`, detail.correct ? 'correct' : 'wrong');
    session.set(`${n}.latency`, timespan12(latency));
  } else {
    const codes = detail.diagnoses.map((d) => d.code);
    session.set(`${n}.description`, `${detail.type}, seed ${detail.seed}, level ${detail.level}${codes.length ? `; diagnoses: ${codes.join(' ')}` : ''}`.slice(0, 250));
    session.set(`${n}.timestamp`, time2004(now));
    session.set(`${n}.learner_response`, learnerResponse2004(response));
    session.set(`${n}.result`, detail.correct ? 'correct' : 'incorrect');
    session.set(`${n}.latency`, interval2004(latency));
  }
  session.set(`${n}.weighting`, 1);
}

/** The seed an exercise without a seed attribute drew, kept for the next session. */
function rememberSeed(tracker: Tracker, exercises: HTMLElement[], i: number, seed: number): void {
  // An author's seed attribute is the page's own; only a seed the bridge set on resume is followed.
  if (exercises[i].hasAttribute('seed') && typeof tracker.seeds[i] !== 'number') return;
  while (tracker.seeds.length < exercises.length) tracker.seeds.push(null);
  tracker.seeds[i] = seed;
}

/** The LMS's passing score as a scaled score (1.2's mastery_score is 0–100), if it gives one. */
function lmsMastery(session: LmsSession): number | undefined {
  const text = session.get(session.names.mastery);
  if (text === '') return undefined;
  const value = Number(text) / (session.version === '1.2' ? 100 : 1);
  return Number.isFinite(value) && value >= 0 && value <= 1 ? value : undefined;
}

function round(x: number, digits: number): number {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}
