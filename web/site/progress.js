// Counts the page's exercises solved: in this visit, or before in this browser (each
// <quatlab-exercise storage-key="…"> keeps its progress in localStorage, under "quatlab:" + the key).
const solved = new Set();
function solvedBefore(exercise) {
  try {
    const item = JSON.parse(localStorage.getItem('quatlab:' + exercise.getAttribute('storage-key')));
    const problem = [exercise.getAttribute('type') || 'rotate-vector', exercise.getAttribute('level') || '1', exercise.getAttribute('mode') || 'final'];
    const entry = item.entries[problem.join(':')];
    return entry.correct === true && (!exercise.hasAttribute('seed') || entry.seed === Number(exercise.getAttribute('seed')));
  } catch {
    return false; // no storage-key, nothing kept yet, or storage blocked
  }
}
function showProgress() {
  const exercises = [...document.querySelectorAll('quatlab-exercise')];
  const count = exercises.filter((exercise) => solved.has(exercise) || solvedBefore(exercise)).length;
  const line = document.getElementById('progress'); // a page may have no progress line
  if (line) line.textContent = `${count} of ${exercises.length}`;
}
document.addEventListener('quatlab-answer', (event) => {
  if (event.detail.correct) solved.add(event.target);
  showProgress();
});
showProgress();
