/** One step of a worked solution: its id (the core's diagnoses point at it), title, TeX and note. */
export interface SolutionStep {
  id: string;
  title: string;
  tex: string;
  note?: string;
}
