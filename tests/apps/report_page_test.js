// The study report page in headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core from the build's npm install), as a person opens it: from file://.
//   node report_page_test.js LUMIS NODE_MODULES FIXTURE_DIR WORK_DIR
// Builds the page with `lumis report` from a copy of the fixture study, then checks that it
// loads with no console error and no request but file://, that the table and the plots show
// the numbers of study.json (read back from the DOM and from the Vega views' data), that a
// click sets the same crop on every image, that the partial banner shows for a partial study,
// and that a screenshot is not blank and has its regions where the page puts them; a study
// stopped during its reference ("reference": null, no runs) loads without an error too.
// Exit 0: passed; 1: failed (each failure printed); 77: Chromium cannot start (skipped).
'use strict';
const fs = require('fs');
const path = require('path');
const {execFileSync} = require('child_process');

const [lumis, nodeModules, fixture, work] = process.argv.slice(2);
const {launch, openFile} = require('./page_browser.js');

const failures = [];
function check(ok, what) {
    if (!ok) failures.push(what);
}

// Writes the page for `study` (the fixture's, edited by `edit`) into WORK_DIR/name.
function buildPage(name, edit) {
    const dir = path.join(work, name);
    fs.cpSync(fixture, dir, {recursive: true});
    const study = JSON.parse(fs.readFileSync(path.join(dir, 'study.json'), 'utf8'));
    if (edit) {
        edit(study);
        fs.writeFileSync(path.join(dir, 'study.json'), JSON.stringify(study));
    }
    execFileSync(lumis, ['report', dir], {stdio: 'pipe'});
    return {dir, study};
}

// The number a table cell shows, parsed back: "2.6 × 10⁻⁴", "66.9 ms", "367 k/s", "−0.98".
function parseShown(text) {
    const sup = {'⁻': '-', '⁰': 0, '¹': 1, '²': 2, '³': 3, '⁴': 4, '⁵': 5, '⁶': 6, '⁷': 7,
                 '⁸': 8, '⁹': 9};
    let t = text.replace(/★/g, '').replace(/−/g, '-').trim().split(' ± ')[0];
    t = t.replace(/ × 10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)/, (_, e) => 'e' + [...e].map((c) => sup[c]).join(''));
    const units = {' µs': 1e-6, ' ms': 1e-3, ' s': 1, ' G/s': 1e9, ' M/s': 1e6, ' k/s': 1e3,
                   ' /s': 1};
    for (const [unit, scale] of Object.entries(units))
        if (t.endsWith(unit)) return Number(t.slice(0, -unit.length)) * scale;
    return Number(t);
}

const lastSummary = (e) => e.summary.reduce((a, b) => (b.spp > a.spp ? b : a));
const near = (a, b, rel) => Math.abs(a - b) <= rel * Math.abs(b);

async function checkTable(page, study) {
    const cells = await page.$$eval('table.summary tbody td[data-key]', (tds) => tds.map((td) => ({
        id: td.closest('tr').dataset.id, key: td.dataset.key, value: td.dataset.value,
        text: td.textContent, best: td.classList.contains('best')})));
    const columns = {rel_mse: 'min', rmse: 'min', mae: 'min', time_s: 'min',
                     samples_per_s: 'max', efficiency: 'max', slope: 'min'};
    const valueOf = (e, key) => (key === 'slope' ? e.slope && e.slope.value
                                 : lastSummary(e)[key]);
    for (const [key, way] of Object.entries(columns)) {
        const values = study.estimators.map((e) => valueOf(e, key));
        const best = way === 'min' ? Math.min(...values) : Math.max(...values);
        for (const e of study.estimators) {
            const cell = cells.find((c) => c.id === e.id && c.key === key);
            check(cell, `table: no cell ${key} for ${e.id}`);
            if (!cell) continue;
            const want = valueOf(e, key);
            check(Number(cell.value) === want, `table: ${e.id} ${key} data ${cell.value} != ${want}`);
            // Three significant digits (slopes: two decimals): within 0.5 % of the number.
            check(near(parseShown(cell.text), want, 0.005),
                  `table: ${e.id} ${key} shows "${cell.text}" for ${want}`);
            check(cell.best === (want === best), `table: ${e.id} ${key} best mark wrong`);
        }
    }
}

async function checkPlots(page, study) {
    const data = await page.evaluate(() => {
        const v = window.lumisReport.views;
        return {spp: v.convergence_spp.data('summary'), time: v.convergence_time.data('summary'),
                reference: v.convergence_spp.data('reference'), fit: v.convergence_spp.data('fit'),
                efficiency: v.efficiency.data('summary'), spectra: v.spectra.data('spectra'),
                legend: document.querySelector('#plot-convergence_spp svg').textContent};
    });
    for (const e of study.estimators) {
        for (const s of e.summary)
            for (const [plot, rows] of [['spp', data.spp], ['time', data.time],
                                        ['efficiency', data.efficiency]]) {
                const row = rows.find((r) => r.id === e.id && r.spp === s.spp);
                check(row && row.rel_mse === s.rel_mse && row.time_s === s.time_s &&
                          row.efficiency === s.efficiency,
                      `plot ${plot}: ${e.id} at ${s.spp} spp is not study.json's`);
            }
        check(data.spp.filter((r) => r.id === e.id).length === e.summary.length,
              `plot spp: ${e.id} has other points than its summary`);
        const spectrum = data.spectra.filter((r) => r.id === e.id).map((r) => [r.frequency, r.power]);
        check(JSON.stringify(spectrum) === JSON.stringify(e.images.error_spectrum_radial),
              `spectra: ${e.id} is not study.json's error_spectrum_radial`);
        check(data.legend.includes(e.name), `convergence legend lacks ${e.name}`);
        if (e.slope)
            check(data.legend.includes(e.slope.value.toFixed(2).replace('-', '−')),
                  `convergence legend lacks ${e.id}'s slope ${e.slope.value}`);
    }
    // The fitted lines: C · spp^slope at both ends of each estimator's fitted range.
    for (const e of study.estimators) {
        const rows = data.fit.filter((r) => r.id === e.id);
        if (!e.slope || typeof e.slope.intercept !== 'number') {
            check(rows.length === 0, `fit: ${e.id} has a line without an intercept`);
            continue;
        }
        const ends = [e.slope.spp_min, e.slope.spp_max];
        check(rows.length === 2 && rows.every((r, k) => r.spp === ends[k] &&
                  near(r.rel_mse, e.slope.intercept * Math.pow(ends[k], e.slope.value), 1e-12)),
              `fit: ${e.id}'s line is not intercept · spp^slope`);
    }
    check(data.reference.length === 1 &&
              data.reference[0].rel_mse === study.reference.rel_mse_estimate,
          'convergence: the reference rule is not rel_mse_estimate');
}

// The A/B view shows the two picked images, A clipped at the slider.
async function checkSlider(page, study) {
    const [a, b] = [study.estimators[0], study.estimators[2]];
    await page.selectOption('select[aria-label="image A"]', a.id);
    await page.selectOption('select[aria-label="image B"]', b.id);
    await page.fill('input[aria-label="A/B split"]', '30');
    const shown = await page.evaluate(() => ({
        a: document.querySelector('.stage img.a').getAttribute('src'),
        b: document.querySelector('.stage img.b').getAttribute('src'),
        clip: document.querySelector('.stage img.a').style.clipPath}));
    check(shown.a === a.images.png && shown.b === b.images.png,
          `A/B shows ${shown.a} and ${shown.b}`);
    check(shown.clip === 'inset(0px 70% 0px 0px)', `A/B clip is ${shown.clip}`);
}

async function checkCrops(page) {
    const before = await page.$$eval('.crop', (c) => c.map((x) => x.dataset.crop));
    const frame = await page.$('figure.card[data-id="light"] .frame');
    const box = await frame.boundingBox();
    await page.mouse.click(box.x + box.width * 0.2, box.y + box.height * 0.3);
    const after = await page.$$eval('.crop', (c) => c.map((x) => x.dataset.crop));
    check(after.length >= 2 && after.every((c) => c === after[0]), `crops differ: ${after}`);
    check(after[0] !== before[0], 'a click did not move the crop');
    const rendering = await page.$eval('.crop', (c) => getComputedStyle(c).imageRendering);
    check(rendering === 'pixelated', `crops are drawn ${rendering}, not pixelated`);
}

// Each map's colour bar: the estimator's colormap, its ends the ranges of study.json.
async function checkColourBars(page, study) {
    const bars = await page.$$eval('#maps .card', (cards) => cards.map((c) => ({
        id: c.dataset.id,
        maps: [...c.querySelectorAll('.colourbar')].map((b) => ({
            colormap: b.querySelector('.ramp').dataset.colormap,
            ticks: [...b.querySelectorAll('.ticks span')].map((t) => t.textContent)}))})));
    for (const e of study.estimators) {
        const bar = bars.find((b) => b.id === e.id);
        check(bar && bar.maps.length === 2, `maps: ${e.id} lacks its two colour bars`);
        if (!bar) continue;
        [e.images.rel_error_range, e.images.variance_range].forEach((range, i) => {
            const m = bar.maps[i];
            check(m.colormap === e.images.colormap, `maps: ${e.id} bar ${i} is ${m.colormap}`);
            check(near(parseShown(m.ticks[0]), range[0], 0.005) &&
                      near(parseShown(m.ticks[2]), range[1], 0.005),
                  `maps: ${e.id} bar ${i} reads ${m.ticks} for ${range}`);
        });
    }
}

// The screenshot, decoded by the browser itself (a canvas in a blank page): its luminance
// varies, and each region the page reports holds something (not one flat colour).
async function checkScreenshot(browser, page) {
    const regions = await page.evaluate(() => {
        const box = (sel) => {
            const r = document.querySelector(sel).getBoundingClientRect();
            // 2 px inside: a border alone is no content.
            return {sel, x: r.left + scrollX + 2, y: r.top + scrollY + 2, w: r.width - 4,
                    h: r.height - 4};
        };
        return ['table.summary', '.grid.images', '.crop', '#plot-convergence_spp',
                '#plot-efficiency', '.colourbar .ramp', '.stage'].map(box);
    });
    const shot = (await page.screenshot({fullPage: true})).toString('base64');
    const blank = await browser.newPage();
    const stats = await blank.evaluate(async ({shot, regions}) => {
        const img = new Image();
        img.src = `data:image/png;base64,${shot}`;
        await img.decode();
        const canvas = document.createElement('canvas');
        canvas.width = img.width;
        canvas.height = img.height;
        const g = canvas.getContext('2d');
        g.drawImage(img, 0, 0);
        const sd = (x, y, w, h) => {
            const d = g.getImageData(Math.round(x), Math.round(y), Math.max(1, Math.round(w)),
                                     Math.max(1, Math.round(h))).data;
            let s = 0, s2 = 0;
            for (let i = 0; i < d.length; i += 4) {
                const l = 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
                s += l;
                s2 += l * l;
            }
            const n = d.length / 4;
            return Math.sqrt(Math.max(0, s2 / n - (s / n) ** 2));
        };
        return {size: [img.width, img.height], all: sd(0, 0, img.width, img.height),
                regions: regions.map((r) => ({sel: r.sel, w: r.w, h: r.h,
                                              sd: sd(r.x, r.y, r.w, r.h)}))};
    }, {shot, regions});
    await blank.close();
    check(stats.all > 10, `screenshot looks blank (luminance sd ${stats.all})`);
    for (const r of stats.regions)
        check(r.w > 20 && r.h > 4 && r.sd > 5,
              `screenshot: region ${r.sel} is empty (${r.w}×${r.h}, sd ${r.sd})`);
}

// Opens a page and gathers what went wrong while it loaded.
async function open(browser, dir) {
    const {page, problems} = await openFile(browser, path.join(dir, 'index.html'));
    await page.evaluate(() => window.lumisReport.ready);
    // Every image the page links loaded (a wrong relative path shows as a broken image).
    const broken = await page.$$eval('img', (imgs) =>
        imgs.filter((i) => i.getAttribute('src') && !(i.complete && i.naturalWidth > 0))
            .map((i) => i.getAttribute('src')));
    problems.push(...broken.map((src) => `image did not load: ${src}`));
    return {page, problems};
}

(async () => {
    const browser = await launch(nodeModules);
    try {
        // The fixture's slopes with an intercept (the fitted line), but for the last estimator's
        // (a study file of an older lumis: no line).
        const full = buildPage('full', (s) => s.estimators.forEach((e, k) => {
            if (e.slope && k + 1 < s.estimators.length)
                e.slope.intercept = lastSummary(e).rel_mse / Math.pow(lastSummary(e).spp, e.slope.value);
        }));
        const {page, problems} = await open(browser, full.dir);
        failures.push(...problems);
        check(!(await page.$('.banner')), 'a complete study shows a banner');
        await checkTable(page, full.study);
        await checkPlots(page, full.study);
        await checkCrops(page);
        await checkSlider(page, full.study);
        await checkColourBars(page, full.study);
        await checkScreenshot(browser, page);

        // Interrupted: a run missing, and an estimator that has nothing yet.
        const partial = buildPage('partial', (s) => {
            s.partial = true;
            s.estimators[0].runs.pop();
            s.estimators.push({...s.estimators[1], id: 'late', name: 'late', runs: [],
                               summary: [], slope: null, images: null});
        });
        const p = await open(browser, partial.dir);
        failures.push(...p.problems);
        const banner = await p.page.$eval('.banner', (b) => b.textContent).catch(() => '');
        const runs = partial.study.estimators.reduce((n, e) => n + e.runs.length, 0);
        const expected = partial.study.estimators.length * partial.study.seeds.length *
                         partial.study.spp.length;
        check(banner.includes('Partial study') && banner.includes(`${runs} of ${expected}`),
              `partial banner: "${banner}"`);
        check(await p.page.$('tr[data-id="late"]'), 'partial: the estimator with no runs is not listed');

        // Ctrl-C during the reference's render: "reference": null and no run yet.
        const early = buildPage('no-reference', (s) => {
            s.partial = true;
            s.reference = null;
            s.estimators = s.estimators.map((e) => ({...e, runs: [], summary: [], slope: null,
                                                     images: null}));
        });
        const q = await open(browser, early.dir);
        failures.push(...q.problems.map((m) => `no reference: ${m}`));
        const noRef = await q.page.$eval('.banner', (b) => b.textContent).catch(() => '');
        check(noRef.includes('Partial study'), `no reference: partial banner: "${noRef}"`);
    } finally {
        await browser.close();
    }
    for (const f of failures) console.log(`FAIL: ${f}`);
    console.log(failures.length ? `${failures.length} failures` : 'report page: all checks passed');
    process.exit(failures.length ? 1 : 0);
})().catch((error) => {
    console.log(`FAIL: ${error.stack}`);
    process.exit(1);
});
