// The study report page (apps/lumis/study_report.h writes it): builds every section from the
// study.json embedded in the page, so the numbers shown are the file's. Plots are Vega-Lite
// specs run by Vega's View API, whose data the page's test reads back (window.lumisReport).
// No fetch, no network: the page works from file://.
(function () {
    'use strict';

    const study = JSON.parse(document.getElementById('study').textContent);
    const root = document.getElementById('report');
    const estimators = study.estimators || [];
    const report = {study, views: {}, ready: null};
    window.lumisReport = report;

    // ---- Small DOM and number helpers -------------------------------------------------------

    function el(tag, attrs, ...children) {
        const node = document.createElement(tag);
        for (const [k, v] of Object.entries(attrs || {})) {
            if (v === undefined || v === null) continue;
            if (k === 'class') node.className = v;
            else if (k.startsWith('on')) node.addEventListener(k.slice(2), v);
            else node.setAttribute(k, v);
        }
        for (const c of children.flat()) {
            if (c === null || c === undefined || c === false) continue;
            node.append(c instanceof Node ? c : document.createTextNode(String(c)));
        }
        return node;
    }

    const SUPERSCRIPT = {'-': '⁻', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶',
                         7: '⁷', 8: '⁸', 9: '⁹'};
    const isNumber = (x) => typeof x === 'number' && Number.isFinite(x);

    // Three significant digits; scientific as "1.23 × 10⁻⁵" outside [0.001, 10000).
    function num(x, digits = 3) {
        if (!isNumber(x)) return '—';
        const a = Math.abs(x);
        if (a !== 0 && (a < 1e-3 || a >= 1e4)) {
            const [m, e] = x.toExponential(digits - 1).split('e');
            const exp = String(Number(e)).replace(/./g, (c) => SUPERSCRIPT[c]);
            return `${Number(m)} × 10${exp}`.replace('-', '−');
        }
        return String(Number(x.toPrecision(digits))).replace('-', '−');
    }

    function seconds(s) {
        if (!isNumber(s)) return '—';
        if (s < 1e-3) return `${num(s * 1e6)} µs`;
        if (s < 1) return `${num(s * 1e3)} ms`;
        if (s < 120) return `${num(s)} s`;
        return `${Math.floor(s / 60)} min ${Math.round(s % 60)} s`;
    }

    function rate(x) {
        if (!isNumber(x)) return '—';
        for (const [scale, prefix] of [[1e9, 'G'], [1e6, 'M'], [1e3, 'k']])
            if (Math.abs(x) >= scale) return `${num(x / scale)} ${prefix}/s`;
        return `${num(x)} /s`;
    }

    const plusMinus = (value, stderr) =>
        isNumber(stderr) ? `${num(value)} ± ${num(stderr, 2)}` : num(value);
    // Slopes in two decimals, the precision a rate is read at (−1.00 ± 0.01).
    const fixed = (x) => (isNumber(x) ? x.toFixed(2).replace('-', '−') : '—');
    const slopeText = (slope) => (slope && isNumber(slope.value)
        ? (isNumber(slope.stderr) ? `${fixed(slope.value)} ± ${fixed(slope.stderr)}`
                                  : fixed(slope.value))
        : '—');

    // The summary row at an estimator's largest sample count (its own: a partial study's
    // estimators may stop at different counts).
    function lastSummary(e) {
        const rows = (e.summary || []).filter((s) => isNumber(s.spp));
        return rows.length ? rows.reduce((a, b) => (b.spp > a.spp ? b : a)) : null;
    }

    const imageOf = (e) => (e.images && e.images.png) || null;
    const sources = [
        ...(study.reference && study.reference.png
                ? [{id: 'reference', name: 'reference', png: study.reference.png}]
                : []),
        ...estimators.filter(imageOf).map((e) => ({id: e.id, name: e.name, png: imageOf(e)})),
    ];

    function section(id, title, intro, ...content) {
        return el('section', {id, class: 'section'}, el('h2', {}, title),
                  intro ? el('p', {class: 'intro'}, intro) : null, ...content);
    }

    // ---- Header, banner, notes -------------------------------------------------------------

    function header() {
        const [w, h] = study.resolution || [];
        const spp = study.spp || [];
        const seeds = study.seeds || [];
        const ref = study.reference || {};
        const comparison = study.comparison === 'equal-time'
            ? `equal time (${seconds(study.time_budget_s)} each)` : 'equal samples per pixel';
        const facts = [
            isNumber(w) ? `${w} × ${h} pixels` : null,
            spp.length ? `${spp[0]} to ${spp[spp.length - 1]} spp` : null,
            `${seeds.length} seed${seeds.length === 1 ? '' : 's'}`,
            comparison,
            `${estimators.length} estimator${estimators.length === 1 ? '' : 's'}`,
            `exposure ${num(study.exposure ?? 0)} stops`,
        ].filter(Boolean);
        const refText = ref.png || ref.exr
            ? [`Reference: ${ref.source === 'given' ? 'given' : 'rendered'}`,
               isNumber(ref.spp) ? `, ${ref.spp} spp` : '',
               ref.options && ref.options.length ? ' with ' : '',
               ref.options && ref.options.length ? el('code', {}, ref.options.join(' ')) : '',
               isNumber(ref.rel_mse_estimate)
                   ? `; its own estimated relMSE ${num(ref.rel_mse_estimate)}` : '']
            : ['No reference image.'];
        return el('header', {class: 'top'},
                  el('h1', {}, 'lumis study ', el('span', {class: 'scene'}, study.scene || '')),
                  el('p', {class: 'facts'}, facts.join(' · ')), el('p', {class: 'ref'}, refText));
    }

    function banner() {
        if (!study.partial) return null;
        const expected = estimators.length * (study.seeds || []).length * (study.spp || []).length;
        const done = estimators.reduce((n, e) => n + (e.runs || []).length, 0);
        return el('div', {class: 'banner', role: 'status'},
                  el('strong', {}, 'Partial study. '),
                  study.comparison === 'equal-time' || !expected
                      ? `${done} runs finished; the study was interrupted. `
                      : `${done} of ${expected} runs finished. `,
                  'The numbers below are those of the finished runs; run the same ',
                  el('code', {}, 'lumis study'), ' again to complete it.');
    }

    function notes() {
        const list = study.notes || [];
        if (!list.length) return null;
        return el('aside', {class: 'notes'}, el('h3', {}, 'Notes'),
                  el('ul', {}, list.map((n) => el('li', {}, n))));
    }

    function nav() {
        const links = [['table', 'Table'], ['images', 'Images'], ['compare', 'A/B'],
                       ['maps', 'Error maps'], ['techniques', 'Techniques'],
                       ['convergence', 'Convergence'], ['efficiency', 'Efficiency'],
                       ['spectra', 'Spectra']];
        return el('nav', {class: 'nav'},
                  links.map(([id, text]) => el('a', {href: `#${id}`}, text)));
    }

    // ---- The table ---------------------------------------------------------------------------

    // Each column: its key in the summary (or the slope), how it shows, and which way is best.
    const COLUMNS = [
        {key: 'rel_mse', title: 'relMSE', best: 'min',
         show: (s) => plusMinus(s.rel_mse, s.rel_mse_stderr)},
        {key: 'rmse', title: 'RMSE', best: 'min', show: (s) => num(s.rmse)},
        {key: 'mae', title: 'MAE', best: 'min', show: (s) => num(s.mae)},
        {key: 'time_s', title: 'time', best: 'min', show: (s) => seconds(s.time_s)},
        {key: 'samples_per_s', title: 'samples/s', best: 'max', show: (s) => rate(s.samples_per_s)},
        {key: 'efficiency', title: 'efficiency', best: 'max', show: (s) => num(s.efficiency),
         help: '1 / (relMSE · time)'},
        {key: 'slope', title: 'slope', best: 'min', from: 'slope',
         show: (_, slope) => slopeText(slope),
         help: 'log–log slope of relMSE against spp, ± its standard error over seeds'},
    ];

    function columnValue(column, e) {
        if (column.from === 'slope') return e.slope ? e.slope.value : null;
        const s = lastSummary(e);
        return s ? s[column.key] : null;
    }

    function table() {
        const best = {};
        for (const c of COLUMNS) {
            const values = estimators.map((e) => columnValue(c, e)).filter(isNumber);
            if (values.length)
                best[c.key] = c.best === 'min' ? Math.min(...values) : Math.max(...values);
        }
        const head = el('tr', {}, el('th', {}, 'estimator'), el('th', {class: 'n'}, 'spp'),
                        COLUMNS.map((c) => el('th', {class: 'n', title: c.help}, c.title)));
        const rows = estimators.map((e) => {
            const s = lastSummary(e) || {};
            return el('tr', {'data-id': e.id},
                      el('td', {class: 'name'}, el('div', {}, e.name,
                                                    lastSummary(e) ? null
                                                        : el('span', {class: 'muted'}, ' (no runs yet)')),
                         e.options && e.options.length
                             ? el('code', {class: 'options'}, e.options.join(' ')) : null),
                      el('td', {class: 'n', 'data-key': 'spp', 'data-value': s.spp}, num(s.spp, 6)),
                      COLUMNS.map((c) => {
                          const v = columnValue(c, e);
                          const isBest = isNumber(v) && v === best[c.key];
                          const fit = c.from === 'slope' && e.slope
                              ? `fitted over ${e.slope.spp_min}–${e.slope.spp_max} spp` : null;
                          const title = [isBest ? `best ${c.title}` : null, fit]
                              .filter(Boolean).join('; ');
                          return el('td', {class: isBest ? 'n best' : 'n', 'data-key': c.key,
                                           'data-value': isNumber(v) ? String(v) : '',
                                           title: title || null},
                                    c.show(s, e.slope));
                      }));
        });
        return section('table', 'Table',
                       'Each estimator at its largest sample count, mean over seeds. ' +
                           'The best of each column is marked ★.',
                       el('div', {class: 'scroll'},
                          el('table', {class: 'summary'}, el('thead', {}, head),
                             el('tbody', {}, rows))));
    }

    // ---- Images and crops --------------------------------------------------------------------

    const [W, H] = study.resolution || [0, 0];
    const crop = {x: Math.floor(W / 2), y: Math.floor(H / 2), size: Math.max(4, Math.min(32, W, H))};
    const cropViews = [];

    function updateCrops() {
        const s = Math.min(crop.size, W, H);
        const x0 = Math.min(Math.max(0, crop.x - Math.floor(s / 2)), W - s);
        const y0 = Math.min(Math.max(0, crop.y - Math.floor(s / 2)), H - s);
        const side = 192, zoom = side / s;
        for (const {box, marker} of cropViews) {
            box.style.backgroundSize = `${W * zoom}px ${H * zoom}px`;
            box.style.backgroundPosition = `${-x0 * zoom}px ${-y0 * zoom}px`;
            box.dataset.crop = `${x0},${y0},${s}`;
            Object.assign(marker.style, {left: `${(100 * x0) / W}%`, top: `${(100 * y0) / H}%`,
                                         width: `${(100 * s) / W}%`, height: `${(100 * s) / H}%`});
        }
    }

    function pickCrop(event) {
        const r = event.currentTarget.getBoundingClientRect();
        crop.x = Math.floor(((event.clientX - r.left) / r.width) * W);
        crop.y = Math.floor(((event.clientY - r.top) / r.height) * H);
        updateCrops();
    }

    function images() {
        const exposure = num(study.exposure ?? 0);
        const cards = sources.map((src) => {
            const marker = el('div', {class: 'marker'});
            const frame = el('div', {class: 'frame', onclick: pickCrop, title: 'click: crop here'},
                             el('img', {src: src.png, alt: src.name, width: W, height: H}), marker);
            const box = el('div', {class: 'crop', 'data-id': src.id,
                                   style: `background-image: url("${encodeURI(src.png)}")`});
            cropViews.push({box, marker});
            const e = estimators.find((x) => x.id === src.id);
            const s = e && lastSummary(e);
            return {
                image: el('figure', {class: 'card', 'data-id': src.id}, frame,
                          el('figcaption', {}, src.name,
                             s ? el('span', {class: 'muted'}, ` · ${s.spp} spp · relMSE ${num(s.rel_mse)}`)
                               : null)),
                crop: el('figure', {class: 'crop-card'}, box, el('figcaption', {}, src.name)),
            };
        });
        const sizes = [8, 16, 32, 64].filter((s) => s <= Math.max(W, H));
        const select = el('select', {'aria-label': 'crop size',
                                     onchange: (ev) => { crop.size = Number(ev.target.value); updateCrops(); }},
                          sizes.map((s) => el('option', {value: s}, `${s} px`)));
        select.value = String(crop.size);
        const view = section('images', 'Images',
                             `Every image at exposure ${exposure} stops (PNGs in the study folder). ` +
                                 'Click a point on any image: all show the same crop, enlarged.',
                             el('div', {class: 'grid images'}, cards.map((c) => c.image)),
                             el('div', {class: 'crop-bar'}, 'crop ', select),
                             el('div', {class: 'grid crops'}, cards.map((c) => c.crop)));
        updateCrops();
        return view;
    }

    // ---- A/B slider and flip -----------------------------------------------------------------

    function compare() {
        if (sources.length < 2) return null;
        const options = () => sources.map((s) => el('option', {value: s.id}, s.name));
        const a = el('select', {'aria-label': 'image A'}, options());
        const b = el('select', {'aria-label': 'image B'}, options());
        a.value = sources[sources.length > 1 ? 1 : 0].id;
        b.value = sources[0].id;
        const imgA = el('img', {class: 'a', alt: 'A', width: W, height: H});
        const imgB = el('img', {class: 'b', alt: 'B', width: W, height: H});
        const slider = el('input', {type: 'range', min: 0, max: 100, value: 50,
                                    'aria-label': 'A/B split'});
        const line = el('div', {class: 'split'});
        const stage = el('div', {class: 'stage'}, imgB, imgA, line);
        const show = () => {
            imgA.src = sources.find((s) => s.id === a.value).png;
            imgB.src = sources.find((s) => s.id === b.value).png;
            imgA.style.clipPath = `inset(0 ${100 - slider.value}% 0 0)`;
            line.style.left = `${slider.value}%`;
        };
        const flip = el('button', {type: 'button', onclick: () => {
                            slider.value = slider.value > 50 ? 0 : 100;
                            show();
                        }}, 'flip');
        for (const c of [a, b]) c.addEventListener('change', show);
        slider.addEventListener('input', show);
        show();
        return section('compare', 'A/B',
                       'A on the left of the split, B on the right; drag the slider, or flip ' +
                           'between the two whole images.',
                       el('div', {class: 'ab-bar'}, el('label', {}, 'A ', a),
                          el('label', {}, 'B ', b), flip),
                       stage, slider);
    }

    // ---- False-colour maps with their colour bars --------------------------------------------

    // The bar is drawn with Vega's copy of the named colormap (d3's viridis etc., the same
    // matplotlib tables the study writes its maps with), so bar and map agree.
    function colourBar(name, range) {
        const scheme = vega.scheme(name);
        if (typeof scheme !== 'function')
            return el('div', {class: 'error'}, `unknown colormap "${name}": no colour bar`);
        const stops = Array.from({length: 17}, (_, i) => scheme(i / 16));
        const [lo, hi] = range || [];
        return el('div', {class: 'colourbar'},
                  el('div', {class: 'ramp', 'data-colormap': name,
                             style: `background: linear-gradient(to right, ${stops.join(', ')})`}),
                  el('div', {class: 'ticks'}, el('span', {}, num(lo)),
                     el('span', {}, isNumber(lo) && isNumber(hi) ? num((lo + hi) / 2) : ''),
                     el('span', {}, num(hi))));
    }

    function maps() {
        const cards = estimators.filter((e) => e.images && (e.images.rel_error_png ||
                                                            e.images.variance_png))
            .map((e) => {
                const im = e.images;
                const map = (src, title, range) => src
                    ? el('figure', {class: 'map'},
                         el('img', {src, alt: `${title}: ${e.name}`, width: W, height: H}),
                         colourBar(im.colormap || 'viridis', range), el('figcaption', {}, title))
                    : null;
                return el('div', {class: 'card', 'data-id': e.id}, el('h3', {}, e.name),
                          el('div', {class: 'pair'},
                             map(im.rel_error_png, 'relative error', im.rel_error_range),
                             map(im.variance_png, 'per-pixel variance', im.variance_range)));
            });
        return section('maps', 'Error maps',
                       'Each pixel\'s relative error against the reference and the variance of ' +
                           'its mean, at the largest spp, first seed, in false colour.',
                       el('div', {class: 'grid maps'}, cards));
    }

    // ---- Technique layers ----------------------------------------------------------------------

    function techniques() {
        const withLayers = estimators.filter((e) => e.images && e.images.techniques &&
                                                    Object.keys(e.images.techniques).length);
        if (!withLayers.length) return null;
        const rows = withLayers.map((e) => el('div', {class: 'card', 'data-id': e.id},
            el('h3', {}, e.name),
            e.formula ? el('p', {class: 'formula'}, e.formula) : null,
            el('div', {class: 'layers'},
               Object.entries(e.images.techniques).map(([name, src]) =>
                   el('figure', {}, el('img', {src, alt: `${name}: ${e.name}`, width: W, height: H}),
                      el('figcaption', {}, name))),
               el('figure', {}, el('img', {src: e.images.png, alt: e.name, width: W, height: H}),
                  el('figcaption', {}, 'sum')))));
        return section('techniques', 'Techniques',
                       'What each sampling technique carries: its MIS-weighted contribution ' +
                           '(Veach 1997, ch. 9, the weight figures). The layers add up to the image.',
                       rows);
    }

    // ---- Plots (Vega-Lite) ---------------------------------------------------------------------

    const legendLabel = (e) => (e.slope && isNumber(e.slope.value)
        ? `${e.name}   slope ${slopeText(e.slope)}`
        : e.name);
    // One colour per estimator, in the study's order; `label` names it in the legend.
    const colourBy = (label) => ({
        field: 'estimator', type: 'nominal', title: null, sort: estimators.map(label),
        scale: {scheme: estimators.length > 10 ? 'tableau20' : 'tableau10'},
        legend: {orient: 'bottom', columns: estimators.length > 6 ? 1 : 2, labelLimit: 440,
                 symbolType: 'stroke'},
    });
    const colour = colourBy(legendLabel);
    const summaryRows = estimators.flatMap((e) => (e.summary || []).map((s) => ({
        id: e.id, estimator: legendLabel(e), spp: s.spp, time_s: s.time_s, rel_mse: s.rel_mse,
        rel_mse_stderr: s.rel_mse_stderr ?? null, efficiency: s.efficiency ?? null,
        lo: isNumber(s.rel_mse_stderr) && s.rel_mse - s.rel_mse_stderr > 0
                ? s.rel_mse - s.rel_mse_stderr : s.rel_mse,
        hi: isNumber(s.rel_mse_stderr) ? s.rel_mse + s.rel_mse_stderr : s.rel_mse,
    })));
    // Two points per fitted estimator (older study files have no intercept: no line).
    const fitRows = estimators.flatMap((e) => (e.slope && isNumber(e.slope.intercept)
        ? [e.slope.spp_min, e.slope.spp_max].map((spp) => ({
            id: e.id, estimator: legendLabel(e), spp,
            rel_mse: e.slope.intercept * Math.pow(spp, e.slope.value)}))
        : []));
    const refError = study.reference && isNumber(study.reference.rel_mse_estimate)
        ? study.reference.rel_mse_estimate : null;

    // Log scales label 1, 2 and 5 times a power of ten (the grid keeps every tick): a range
    // narrower than a decade still gets a label, three decades do not crowd.
    const MANTISSA = 'datum.value / pow(10, floor(log(datum.value) / LN10 + 1e-9))';
    const LABELLED = [1, 2, 5].map((m) => `abs(${MANTISSA} - ${m}) < 1e-6`).join(' || ');
    function logAxis(field, title, format) {
        return {field, type: 'quantitative', title,
                scale: {type: 'log', nice: false, padding: 12},
                axis: {grid: true, format: format || '~g',
                       labelExpr: `${LABELLED} ? datum.label : ''`}};
    }

    function convergenceSpec(xField, xTitle) {
        const x = logAxis(xField, xTitle);
        const y = logAxis('rel_mse', 'relMSE', '.0e');
        const layers = [
            {mark: {type: 'rule', opacity: 0.6},
             encoding: {x, y: {...y, field: 'lo'}, y2: {field: 'hi'}, color: colour}},
            {mark: {type: 'line', point: true, strokeWidth: 1.8},
             encoding: {x, y, color: colour,
                        tooltip: [{field: 'estimator'}, {field: 'spp'},
                                  {field: 'time_s', title: 'time (s)', format: '.3g'},
                                  {field: 'rel_mse', title: 'relMSE', format: '.3g'}]}},
        ];
        // The fitted line relMSE = C · spp^slope over the counts it was fitted on, dashed.
        if (xField === 'spp')
            layers.push({data: {name: 'fit'}, mark: {type: 'line', strokeDash: [4, 3],
                                                      strokeWidth: 1.2, opacity: 0.8},
                         encoding: {x, y, color: colour, detail: {field: 'id'}}});
        if (refError !== null)
            layers.push({data: {name: 'reference'},
                         layer: [{mark: {type: 'rule', strokeDash: [6, 4], color: '#555'},
                                  encoding: {y: {field: 'rel_mse', type: 'quantitative'}}},
                                 {mark: {type: 'text', align: 'right', baseline: 'bottom',
                                         dx: -4, dy: -3, color: '#555', x: 'width'},
                                  encoding: {y: {field: 'rel_mse', type: 'quantitative'},
                                             text: {field: 'label'}}}]});
        return {
            $schema: 'https://vega.github.io/schema/vega-lite/v6.json',
            width: 440, height: 300, data: {name: 'summary'},
            datasets: {summary: summaryRows, fit: fitRows,
                       reference: refError === null ? [] : [{
                           rel_mse: refError,
                           label: `reference's own error ${num(refError)}`}]},
            layer: layers,
        };
    }

    function efficiencySpec() {
        return {
            $schema: 'https://vega.github.io/schema/vega-lite/v6.json',
            width: 440, height: 300, data: {name: 'summary'},
            datasets: {summary: summaryRows.filter((r) => isNumber(r.efficiency))},
            mark: {type: 'line', point: true, strokeWidth: 1.8},
            encoding: {x: logAxis('spp', 'samples per pixel'),
                       y: logAxis('efficiency', 'efficiency 1 / (relMSE · time)', '.0e'),
                       color: colour,
                       tooltip: [{field: 'estimator'}, {field: 'spp'},
                                 {field: 'efficiency', format: '.3g'}]},
        };
    }

    function spectrumSpec() {
        const rows = estimators.flatMap((e) => ((e.images && e.images.error_spectrum_radial) || [])
            .map(([frequency, power]) => ({id: e.id, estimator: e.name, frequency, power})));
        return {
            $schema: 'https://vega.github.io/schema/vega-lite/v6.json',
            width: 440, height: 300, data: {name: 'spectra'}, datasets: {spectra: rows},
            mark: {type: 'line', strokeWidth: 1.5},
            encoding: {x: {field: 'frequency', type: 'quantitative',
                           title: 'frequency (cycles per pixel)'},
                       y: logAxis('power', 'power of the pixel error', '.0e'),
                       color: colourBy((e) => e.name)},
        };
    }

    function plot(name, spec) {
        const holder = el('div', {class: 'plot', id: `plot-${name}`});
        const vgSpec = vegaLite.compile(spec).spec;
        const view = new vega.View(vega.parse(vgSpec), {renderer: 'svg', container: holder,
                                                        hover: true});
        report.views[name] = view;
        pending.push(view.runAsync());
        return holder;
    }

    const pending = [];

    function convergence() {
        return section('convergence', 'Convergence',
                       'relMSE against samples per pixel and against render time (log–log), ' +
                           'mean over seeds with ± one standard error. The legend gives each ' +
                           'fitted slope (−1 is the Monte Carlo rate) with its standard error ' +
                           'over seeds; the dashed line is the reference\'s own estimated error, ' +
                           'below which the curves cannot be trusted.',
                       el('div', {class: 'grid plots'},
                          plot('convergence_spp', convergenceSpec('spp', 'samples per pixel')),
                          plot('convergence_time', convergenceSpec('time_s', 'time (s)'))));
    }

    function efficiency() {
        return section('efficiency', 'Efficiency',
                       'Efficiency 1 / (relMSE · time): higher is better; the estimator that ' +
                           'reaches a given error first.',
                       el('div', {class: 'grid plots'}, plot('efficiency', efficiencySpec())));
    }

    function spectra() {
        const withImages = estimators.filter((e) => e.images && e.images.error_spectrum_png);
        return section('spectra', 'Error spectra',
                       'Power spectrum of the pixel error (DC at the centre of each image): ' +
                           'white noise is flat, blue noise is dark at low frequencies.',
                       el('div', {class: 'grid plots'}, plot('spectra', spectrumSpec())),
                       el('div', {class: 'grid spectra'}, withImages.map((e) =>
                           el('figure', {class: 'card', 'data-id': e.id},
                              el('img', {src: e.images.error_spectrum_png, alt: e.name}),
                              el('figcaption', {}, e.name)))));
    }

    function footer() {
        return el('footer', {}, 'Every number on this page is read from ',
                  el('a', {href: 'study.json'}, 'study.json'), ' (also ',
                  el('a', {href: 'study.csv'}, 'study.csv'), '); rebuild the page with ',
                  el('code', {}, 'lumis report DIR'), '.');
    }

    // ---- Assembly ------------------------------------------------------------------------------

    try {
        root.append(header(), ...[banner(), notes()].filter(Boolean), nav(), table(), images(),
                    ...[compare(), maps(), techniques()].filter(Boolean), convergence(),
                    efficiency(), spectra(), footer());
        report.ready = Promise.all(pending).then(() => true);
    } catch (error) {
        root.append(el('div', {class: 'banner error'}, `This page could not be built: ${error}`));
        report.ready = Promise.reject(error);
        throw error;
    }
})();
