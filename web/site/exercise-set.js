// The exercise-set page's event log: each quatlab-set-progress / quatlab-set-complete, in short.
const log = document.getElementById('set-log');
for (const type of ['quatlab-set-progress', 'quatlab-set-complete']) {
  document.addEventListener(type, (event) => {
    const { score, maxScore, scaled, passed, exercises } = event.detail;
    const codes = exercises.flatMap((e) => e.diagnoses.map((d) => d.code));
    const li = document.createElement('li');
    li.textContent = `${type}: score ${score} of ${maxScore} (scaled ${Math.round(scaled * 1000) / 1000}), passed ${passed}${codes.length ? `, diagnoses ${codes.join(' ')}` : ''}`;
    log?.prepend(li);
  });
}
