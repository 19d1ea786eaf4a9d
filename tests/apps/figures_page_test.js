// The figures page (`lumis figures`) in headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core from the build's npm install), as a person opens it: from file://.
//   node figures_page_test.js FIGURES_DIR NODE_MODULES
// Checks that it loads with no console error and no request but file://, that it shows six
// figures, each with its panel (loaded), a caption, a formula and a link to its report, and
// that every linked report opens with no console error either.
// Exit 0: passed; 1: failed (each failure printed); 77: Chromium cannot start (skipped).
'use strict';
const path = require('path');

const [dir, nodeModules] = process.argv.slice(2);
const {launch, openFile} = require('./page_browser.js');

const failures = [];
function check(ok, what) {
    if (!ok) failures.push(what);
}

async function checkFigures(page) {
    const figures = await page.$$eval('section.figure', (sections) => sections.map((s) => {
        const img = s.querySelector('figure.panel img');
        const link = s.querySelector('a.report');
        return {
            id: s.id,
            title: (s.querySelector('h2') || {}).textContent || '',
            caption: (s.querySelector('figcaption.caption') || {}).textContent || '',
            formula: (s.querySelector('p.formula') || {}).textContent || '',
            panel: img ? img.complete && img.naturalWidth > 0 : false,
            report: link ? link.getAttribute('href') : '',
            rows: s.querySelectorAll('table.numbers tbody tr').length,
        };
    }));
    check(figures.length === 6, `expected 6 figures, found ${figures.length}`);
    for (const f of figures) {
        check(f.title.length > 5, `${f.id}: no title`);
        check(f.caption.length > 40, `${f.id}: no caption`);
        check(f.formula.includes('/') || f.formula.includes('⁄'), `${f.id}: no formula`);
        check(f.panel, `${f.id}: the panel did not load`);
        check(f.report === `${f.id}/index.html`, `${f.id}: report link "${f.report}"`);
        check(f.rows >= 2, `${f.id}: the numbers table has ${f.rows} rows`);
    }
    return figures;
}

(async () => {
    const browser = await launch(nodeModules);
    try {
        const {page, problems} = await openFile(browser, path.join(dir, 'index.html'), 'index.html');
        failures.push(...problems);
        const figures = await checkFigures(page);
        for (const f of figures) {
            const report = await openFile(browser, path.join(dir, f.report), f.report);
            await report.page.evaluate(() => window.lumisReport.ready);
            failures.push(...report.problems);
        }
    } finally {
        await browser.close();
    }
    for (const f of failures) console.log(`FAIL: ${f}`);
    console.log(failures.length ? `${failures.length} failures` : 'figures page: all checks passed');
    process.exit(failures.length ? 1 : 0);
})().catch((error) => {
    console.log(`FAIL: ${error.stack}`);
    process.exit(1);
});
