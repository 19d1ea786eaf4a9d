// What the page tests (report_page_test.js, figures_page_test.js) share: Debian's Chromium through
// playwright-core, and a page opened from file:// as a person opens it, with everything that
// went wrong while it loaded gathered (console errors, page errors, any request not file://).
'use strict';
const path = require('path');

const CHROMIUM = process.env.LUMIS_CHROMIUM || '/usr/bin/chromium';

// The browser, or exit 77 (CTest's "skipped") where Chromium cannot start.
async function launch(nodeModules) {
    const {chromium} = require(path.join(nodeModules, 'playwright-core'));
    try {
        return await chromium.launch({executablePath: CHROMIUM, args: ['--no-sandbox']});
    } catch (error) {
        console.log(`SKIP: Chromium (${CHROMIUM}) cannot start: ${error.message.split('\n')[0]}`);
        process.exit(77);
    }
}

// Opens file://FILE; `problems` are prefixed with `label` (empty for none).
async function openFile(browser, file, label = '') {
    const page = await browser.newPage({viewport: {width: 1300, height: 900}});
    const problems = [];
    const note = (what) => problems.push(label ? `${label}: ${what}` : what);
    page.on('console', (m) => m.type() === 'error' && note(`console error: ${m.text()}`));
    page.on('pageerror', (e) => note(`page error: ${e.message}`));
    page.on('request', (r) => r.url().startsWith('file:') ||
                              note(`request other than file://: ${r.url()}`));
    await page.goto('file://' + file, {waitUntil: 'load'});
    return {page, problems};
}

module.exports = {launch, openFile};
