// The SCORM bridge as a classic script (dist/quatlab-scorm-bridge.js, built by
// build-elements.mjs), which a SCORM package's page loads: its tag says the package's
// version and mastery, `<script src="quatlab-scorm-bridge.js" data-scorm="1.2" data-mastery="0.8">`.
import { startScormBridge } from './scorm/bridge.js';

const script = document.currentScript as HTMLScriptElement | null;
const version = script?.dataset.scorm === '1.2' ? '1.2' : '2004';
const written = script?.dataset.mastery;
const mastery = written === undefined || written.trim() === '' ? NaN : Number(written);
startScormBridge(window, { version, mastery: mastery >= 0 && mastery <= 1 ? mastery : undefined });
