// xAPI 1.0.3 statements of the exercises' results, carried in the events' detail. quatlab
// sends none itself (the credentials of a Learning Record Store do not belong in a page):
// a host forwards them through its own endpoint, after putting in the learner as `actor`.

/** The extension key under which a statement's `result` carries the mistake codes found. */
export const DIAGNOSES_EXTENSION = 'urn:quatlab:xapi:diagnoses';
/** The interaction type of an exercise (xAPI's CMI interaction activity). */
const INTERACTION = 'http://adlnet.gov/expapi/activities/cmi.interaction';
const ASSESSMENT = 'http://adlnet.gov/expapi/activities/assessment';

export type StatementVerb = 'answered' | 'completed' | 'passed' | 'failed';

export interface XapiStatement {
  actor: { objectType: 'Agent'; account: { homePage: string; name: string } };
  verb: { id: string; display: Record<string, string> };
  object: {
    objectType: 'Activity';
    id: string;
    definition: { type: string; name: Record<string, string>; interactionType?: 'fill-in' };
  };
  result: {
    score: { scaled: number; raw: number; min: number; max: number };
    success: boolean;
    completion: boolean;
    response?: string;
    duration: string;
    extensions: Record<string, string[]>;
  };
  context: { platform: string; contextActivities?: { parent: { objectType: 'Activity'; id: string }[] } };
  timestamp: string;
}

/** What an answer statement is made from: the `quatlab-answer` detail's fields and the answer. */
export interface AnswerFacts {
  type: string;
  seed: number;
  level: number;
  correct: boolean;
  score: number;
  diagnoses: { code: string }[];
  /** The answer's parts as typed, in order. */
  response: string[];
  /** Milliseconds from the problem shown to the answer checked. */
  durationMs: number;
}

/** What a set's statement is made from: the `quatlab-set-complete` detail. */
export interface SetFacts {
  score: number;
  maxScore: number;
  scaled: number;
  passed: boolean;
  exercises: { diagnoses: ({ code: string } | string)[] }[];
}

/** The statement of one checked answer (verb `answered`), for the page at `pageUrl`. */
export function answerStatement(facts: AnswerFacts, pageUrl: string, now = new Date()): XapiStatement {
  const page = activityPage(pageUrl);
  return {
    actor: anonymousActor(page),
    verb: verb('answered'),
    object: {
      objectType: 'Activity',
      id: `${page}#quatlab-exercise/${encodeURIComponent(facts.type)}/${facts.seed}`,
      definition: { type: INTERACTION, interactionType: 'fill-in', name: { en: `${facts.type} exercise, seed ${facts.seed}, level ${facts.level}` } },
    },
    result: {
      score: { scaled: clampScaled(facts.score), raw: facts.score, min: 0, max: 1 },
      success: facts.correct,
      completion: true,
      // xAPI's fill-in response: the parts joined by [,].
      response: facts.response.join('[,]'),
      duration: isoDuration(facts.durationMs),
      extensions: { [DIAGNOSES_EXTENSION]: facts.diagnoses.map((d) => d.code) },
    },
    context: { platform: 'quatlab', contextActivities: { parent: [{ objectType: 'Activity', id: page }] } },
    timestamp: now.toISOString(),
  };
}

/** The statement of a finished set: verb `passed`/`failed`, or `completed` when asked so. */
export function setStatement(facts: SetFacts, pageUrl: string, durationMs: number, which: 'completed' | 'result' = 'result', now = new Date()): XapiStatement {
  const page = activityPage(pageUrl);
  return {
    actor: anonymousActor(page),
    verb: verb(which === 'completed' ? 'completed' : facts.passed ? 'passed' : 'failed'),
    object: { objectType: 'Activity', id: `${page}#quatlab-exercise-set`, definition: { type: ASSESSMENT, name: { en: 'quatlab exercise set' } } },
    result: {
      score: { scaled: clampScaled(facts.scaled), raw: facts.score, min: 0, max: facts.maxScore },
      success: facts.passed,
      completion: true,
      duration: isoDuration(durationMs),
      extensions: { [DIAGNOSES_EXTENSION]: [...new Set(facts.exercises.flatMap((e) => e.diagnoses.map((d) => (typeof d === 'string' ? d : d.code))))] },
    },
    context: { platform: 'quatlab' },
    timestamp: now.toISOString(),
  };
}

/** Seconds of an ISO 8601 duration as written by {@link isoDuration} (`PT12.34S`); 0 otherwise. */
export function durationSeconds(duration: string | undefined): number {
  const m = /^PT(\d+(?:\.\d+)?)S$/.exec(duration ?? '');
  return m ? Number(m[1]) : 0;
}

/** An ISO 8601 duration in seconds, to the hundredth (`PT12.34S`). */
export function isoDuration(ms: number): string {
  const seconds = Math.max(0, Math.round((Number.isFinite(ms) ? ms : 0) / 10) / 100);
  return `PT${seconds}S`;
}

const VERB_IDS: Record<StatementVerb, string> = {
  answered: 'http://adlnet.gov/expapi/verbs/answered',
  completed: 'http://adlnet.gov/expapi/verbs/completed',
  passed: 'http://adlnet.gov/expapi/verbs/passed',
  failed: 'http://adlnet.gov/expapi/verbs/failed',
};

function verb(name: StatementVerb): XapiStatement['verb'] {
  return { id: VERB_IDS[name], display: { en: name } };
}

/** The page's address without query and fragment (a learner's state must not make a new activity). */
function activityPage(pageUrl: string): string {
  try {
    const url = new URL(pageUrl);
    url.search = '';
    url.hash = '';
    if (url.protocol === 'http:' || url.protocol === 'https:' || url.protocol === 'file:') return url.href;
  } catch {
    // not a URL (about:blank, srcdoc): below
  }
  return 'urn:quatlab:page';
}

// A placeholder learner: the page does not know who it is; the host replaces it.
function anonymousActor(page: string): XapiStatement['actor'] {
  let homePage = 'urn:quatlab:page';
  try {
    const origin = new URL(page).origin;
    if (origin.startsWith('http')) homePage = origin;
  } catch {
    // keep the URN
  }
  return { objectType: 'Agent', account: { homePage, name: 'anonymous' } };
}

function clampScaled(x: number): number {
  return Number.isFinite(x) ? Math.min(1, Math.max(-1, x)) : 0;
}
