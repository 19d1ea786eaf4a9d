// Writes a study.json (and study.csv beside it) with plausible, internally consistent numbers (the schema of
// docs/design.md, "Studies"), for the report page's test fixture and its benchmark:
//   node bench/synthetic_study.js OUT.json ESTIMATORS SPP_COUNT SEEDS IMAGE_DIR...
// Estimator k takes its pictures from IMAGE_DIR[k mod n] (paths relative to the study dir, each
// holding spp16.png, spp16.exr, rel_error.png, variance.png, error_spectrum.png and, where it
// has techniques, technique_light.png and technique_bsdf.png). relMSE falls as c_k / spp^a_k
// with 10 % log-normal noise per run (a fixed-seed generator: the file is the same every time).
'use strict';
const fs = require('fs');

const [out, nEstimators, nSpp, nSeeds, ...imageDirs] = process.argv.slice(2);
let state = 12345;
const uniform = () => ((state = (Math.imul(state, 1664525) + 1013904223) >>> 0) + 0.5) / 2 ** 32;
const gauss = () => Math.sqrt(-2 * Math.log(uniform())) * Math.cos(2 * Math.PI * uniform());
const round = (x) => Number(x.toPrecision(6));
const mean = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
const sd = (xs) => Math.sqrt(xs.reduce((a, x) => a + (x - mean(xs)) ** 2, 0) / (xs.length - 1));

// Least-squares slope of log y against log x.
function slopeOf(points) {
    const lx = points.map((p) => Math.log(p[0])), ly = points.map((p) => Math.log(p[1]));
    const mx = mean(lx), my = mean(ly);
    let sxy = 0, sxx = 0;
    lx.forEach((x, i) => { sxy += (x - mx) * (ly[i] - my); sxx += (x - mx) ** 2; });
    return sxy / sxx;
}

const width = 48, height = 32;
const spp = Array.from({length: Number(nSpp)}, (_, i) => 2 ** i);
const seeds = Array.from({length: Number(nSeeds)}, (_, i) => i + 1);
const variants = [
    ['bsdf', ['--strategy', 'bsdf'], 'f L cos / p_bsdf'],
    ['light', ['--strategy', 'light'], 'f L cos / p_light'],
    ['mis-power', ['--strategy', 'mis', '--heuristic', 'power'],
     'w_l f L / p_l + w_b f L / p_b, power heuristic'],
    ['mis-balance', ['--strategy', 'mis', '--heuristic', 'balance'],
     'w_l f L / p_l + w_b f L / p_b, balance heuristic'],
];
const samplers = ['independent', 'sobol', 'zsobol'];
const estimators = [];
for (let k = 0; k < Number(nEstimators); ++k) {
    const [variant, options, formula] = variants[k % variants.length];
    const sampler = samplers[Math.floor(k / variants.length) % samplers.length];
    const vary = Number(nEstimators) > variants.length ? {sampler} : {};
    const id = Object.keys(vary).length ? `${variant}__sampler-${sampler}` : variant;
    const c = [0.9, 0.6, 0.1, 0.12][k % 4] * (1 + 0.3 * Math.floor(k / 4));
    const a = sampler === 'independent' ? 1 : 1.1;
    const t0 = [0.004, 0.005, 0.007, 0.007][k % 4];
    const runs = [];
    for (const seed of seeds)
        for (const n of spp) {
            const rel = c / n ** a * Math.exp(0.1 * gauss());
            const time = t0 * n * (1 + 0.05 * Math.abs(gauss()));
            const rmse = 0.3 * Math.sqrt(rel);
            runs.push({seed, spp: n, time_s: round(time),
                       samples_per_s: round(width * height * n / time), rel_mse: round(rel),
                       rmse: round(rmse), mae: round(0.6 * rmse)});
        }
    const summary = spp.map((n) => {
        const at = runs.filter((r) => r.spp === n);
        const m = (key) => round(mean(at.map((r) => r[key])));
        const rel = m('rel_mse'), time = m('time_s');
        return {spp: n, seeds: at.length, rel_mse: rel,
                rel_mse_stderr: round(sd(at.map((r) => r.rel_mse)) / Math.sqrt(at.length)),
                rmse: m('rmse'), mae: m('mae'), time_s: time, samples_per_s: m('samples_per_s'),
                efficiency: round(1 / (rel * time))};
    });
    const fitted = spp.filter((n) => n >= 2);
    const slopes = seeds.map((s) => slopeOf(
        runs.filter((r) => r.seed === s && r.spp >= 2).map((r) => [r.spp, r.rel_mse])));
    const dir = imageDirs[k % imageDirs.length];
    const hasTechniques = variant.startsWith('mis') && fs.existsSync(
        `${require('path').dirname(out)}/${dir}/technique_light.png`);
    estimators.push({
        id, name: Object.keys(vary).length ? `${variant} · sampler=${sampler}` : variant, variant,
        vary, options: [...options, ...(Object.keys(vary).length ? ['--sampler', sampler] : [])],
        formula, progressive: sampler !== 'zsobol', runs, summary,
        slope: fitted.length < 3 ? null : {value: round(mean(slopes)),
                                           stderr: round(sd(slopes) / Math.sqrt(slopes.length)),
                                           spp_min: fitted[0], spp_max: fitted.at(-1)},
        images: {
            png: `${dir}/spp16.png`, exr: `${dir}/spp16.exr`,
            rel_error_png: `${dir}/rel_error.png`, rel_error_range: [0, round(2 * Math.sqrt(c))],
            variance_png: `${dir}/variance.png`, variance_range: [0, round(0.05 * c)],
            colormap: 'viridis',
            techniques: hasTechniques ? {light: `${dir}/technique_light.png`,
                                         bsdf: `${dir}/technique_bsdf.png`} : {},
            error_spectrum_png: `${dir}/error_spectrum.png`,
            error_spectrum_radial: Array.from({length: 16}, (_, i) => [
                round((i + 1) / width), round(c * (a > 1 ? (i + 1) / 16 : 1) *
                                              Math.exp(0.2 * gauss()))]),
        },
    });
}
const study = {
    lumis_study: 1, scene: 'builtin:veach-mis', resolution: [width, height], spp, seeds,
    comparison: 'equal-spp', exposure: 0, partial: false,
    notes: ['synthetic numbers (bench/synthetic_study.js) over tiny lumis renders',
            ...(estimators.some((e) => !e.progressive)
                    ? ['zsobol: prefixes are not sample sets; each spp rendered on its own']
                    : [])],
    reference: {exr: 'reference.exr', png: 'reference.png', source: 'rendered', spp: 256,
                options: ['--strategy', 'mis', '--heuristic', 'power'], rel_mse_estimate: 2.1e-4},
    estimators,
};
fs.writeFileSync(out, JSON.stringify(study, null, 1) + '\n');

// study.csv beside it: one row per (estimator, seed, spp), the numbers of "runs".
const varyKeys = [...new Set(estimators.flatMap((e) => Object.keys(e.vary)))];
const metrics = ['time_s', 'samples_per_s', 'rel_mse', 'rmse', 'mae'];
const csv = [['id', 'variant', ...varyKeys, 'seed', 'spp', ...metrics].join(',')];
for (const e of estimators)
    for (const r of e.runs)
        csv.push([e.id, e.variant, ...varyKeys.map((k) => e.vary[k] ?? ''), r.seed, r.spp,
                  ...metrics.map((m) => r[m])].join(','));
fs.writeFileSync(require('path').join(require('path').dirname(out), 'study.csv'),
                 csv.join('\n') + '\n');
