"""The experiment report: one static HTML page (report/index.html, no server, every image and
plot referenced relatively or, with embed=True, inlined), log-log convergence plots as PNG and
SVG (matplotlib, Agg), equal-time and equal-error tables, and per scene the images side by side
with a slider / flip comparison against the reference and relative-error heat maps."""
import base64
import html
import os
import time

import numpy as np

from .. import image_metrics, images
from . import comparison_stats
from .comparison_stats import first_crossing, loglog_interp  # noqa: F401 (the report's API)
# The numbers and the plots live beside this page's HTML; their names stay importable here.
from .convergence_data import (MAIN_METRIC, METRICS, _mean_or_none, _num, aggregate,  # noqa: F401
                               equal_error_table, equal_time_table, series)
from .convergence_plots import HEAT_RANGE, convergence_plot, heat_colorbar, heat_map  # noqa: F401
from .job_runner import atomic_write_text, load_result
from .results_table import reference_path


def _pixel_cells(g):
    """(pass fraction, seeds passing) cells of the budget table: n/a with the reason where the
    images have no variance, and then the test across the seed replicas where there is one."""
    if g["pass_fraction"] is not None:
        return "%.4f" % g["pass_fraction"], "%d/%d" % (g["passed"], g["seeds"])
    na = '<span title="%s">n/a</span>' % html.escape(g["pixel_note"] or "no variance", quote=True)
    rep = g.get("replica") or {}
    frac = _num(rep.get("pass_fraction"))
    if frac is None:
        why = rep.get("test_note") or g["pixel_note"]
        return na, '<span title="%s">n/a</span>' % html.escape(why or "", quote=True)
    verdict = "pass" if rep.get("test_passed") in (True, "True", "true") else "FAIL"
    return na + " (replicas: %.4f)" % frac, "%s across %s seed replicas" % (verdict, g.get("replicas"))


# -- HTML --------------------------------------------------------------------------------------
CSS = """
body{font-family:system-ui,sans-serif;margin:1.5em auto;max-width:1200px;padding:0 1em;color:#222}
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
table{border-collapse:collapse;margin:.6em 0;font-size:.9em}
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:right}th{background:#f3f3f3}
td.l,th.l{text-align:left}.muted{color:#777}.good{color:#070}.bad{color:#a00}.warn{color:#a60}
.verdicts{font-weight:600}
.plots{display:flex;flex-wrap:wrap;gap:8px}.plots img{width:480px;max-width:100%;border:1px solid #ddd}
.images{display:flex;flex-wrap:wrap;gap:14px}
figure{margin:0}figcaption{font-size:.8em;text-align:center;max-width:256px}
.px{image-rendering:pixelated;width:256px;display:block;border:1px solid #ddd}
.cmp{width:256px;user-select:none}.stack{position:relative;width:256px}
.cmp .top{position:absolute;left:0;top:0;overflow:hidden;height:100%;border-right:2px solid #fff}
.cmp .top img{max-width:none}
.cmp input{width:256px}
button{font-size:.8em}
code{background:#f3f3f3;padding:0 .2em}
"""

JS = """
function slide(el){var c=el.closest('.cmp');c.querySelector('.top').style.width=(el.value*2.56)+'px';}
function flip(btn){var c=btn.closest('figure');var imgs=c.querySelectorAll('img.flip');
  var on=c.dataset.showing!=='ref';c.dataset.showing=on?'ref':'test';
  imgs[0].style.display=on?'none':'block';imgs[1].style.display=on?'block':'none';
  c.querySelector('.flipname').textContent=on?c.dataset.refname:c.dataset.testname;}
window.addEventListener('load',function(){
  var imgs=Array.prototype.slice.call(document.images);
  var ok=imgs.filter(function(i){return i.complete&&i.naturalWidth>0;}).length;
  document.body.dataset.images=imgs.length;document.body.dataset.imagesLoaded=ok;
  document.body.dataset.ready='1';});
"""


class Assets:
    """Files under report/ (images/, plots/), referenced relatively or inlined."""

    def __init__(self, report_dir, embed):
        self.dir = report_dir
        self.embed = embed

    def src(self, rel):
        if not self.embed:
            return html.escape(rel)
        ext = rel.rsplit(".", 1)[-1]
        mime = {"png": "image/png", "svg": "image/svg+xml"}[ext]
        with open(os.path.join(self.dir, rel), "rb") as f:
            return "data:%s;base64,%s" % (mime, base64.b64encode(f.read()).decode())


def _fmt(v, digits=3):
    if v is None:
        return "&ndash;"
    if v == 0:
        return "0"
    a = abs(v)
    return ("%.*e" % (digits - 1, v)) if (a < 1e-3 or a >= 1e5) else ("%.*g" % (digits, v))


def _ratio_cell(base, val, prefix="", interval=None):
    """The ratio base / val; with the seeds' interval (comparison_stats) under it, coloured
    only where the interval excludes 1 (with one seed, where the ratio is 5% off 1)."""
    if base is None or val is None or val == 0 or base == 0:
        return "<td>&ndash;</td>"
    r = base / val
    if interval is not None and interval["low"] is not None:
        cls = "good" if interval["low"] > 1.0 else "bad" if interval["high"] < 1.0 else ""
        return '<td class="%s">%s%.2fx<br><small>%.2f&ndash;%.2fx</small></td>' % (
            cls, prefix, r, interval["low"], interval["high"])
    cls = "good" if r > 1.05 else "bad" if r < 0.95 else ""
    return '<td class="%s">%s%.2fx</td>' % (cls, prefix, r)


def _seconds_cell(seconds):
    if seconds is not None and seconds < comparison_stats.TIMER_NOISE_SECONDS:
        return '%s <span class="warn" title="under %g s: timer noise">(timer noise)</span>' % (
            _fmt(seconds), comparison_stats.TIMER_NOISE_SECONDS)
    return _fmt(seconds)


def _verdicts_html(experiment, rows, scene, variants, baseline):
    """One line per variant against the baseline (comparison_stats.verdict), and the jobs too
    short to time."""
    agg = aggregate(rows)
    et = equal_time_table(agg, scene, variants, baseline, time_budgets=experiment.seconds)
    ee = equal_error_table(agg, scene, variants, baseline)
    noisy = comparison_stats.timer_noise_jobs(rows, scene)
    lines = []
    for v in variants:
        if v == baseline:
            continue
        t_iv = next((iv for iv in (comparison_stats.equal_time_interval(
            rows, scene, baseline, v, t, MAIN_METRIC, time_budget=bool(experiment.seconds))
            for t, _, _ in reversed(et)) if iv is not None), None)
        e_iv = next((iv for iv in (comparison_stats.equal_error_interval(
            rows, scene, baseline, v, target, MAIN_METRIC) for target, _ in reversed(ee))
            if iv is not None), None)
        n = sum(1 for r in noisy if r.get("variant") in (v, baseline))
        lines.append("<li>%s</li>" % html.escape(comparison_stats.verdict(v, baseline, t_iv, e_iv, n)))
    out = '<ul class="verdicts">%s</ul>' % "".join(lines) if lines else ""
    if noisy:
        out += ('<p class="warn">%d job(s) rendered in under %g s (%s): their times are timer '
                'noise, so the time plot and the equal-time and equal-error ratios resting on them '
                'are not measurements; give them larger budgets.</p>' % (
                    len(noisy), comparison_stats.TIMER_NOISE_SECONDS,
                    html.escape(", ".join(sorted({"%s %s %s" % (r["variant"], r["budget"], r["budget_kind"])
                                                  for r in noisy})))))
    return out


def _bound(crossing):
    """A first_crossing() result: '&le; x' when x is an upper bound."""
    if crossing is None:
        return "&ndash;"
    return ("" if crossing[1] else "&le; ") + _fmt(crossing[0])


def _pick_image_job(experiment, layout, scene, variant):
    """The job shown in the image row: the largest spp budget (else the longest time budget)
    of the first seed that has finished."""
    cands = [j for j in experiment.jobs_list() if j.scene.name == scene.name and j.variant == variant]
    cands.sort(key=lambda j: (j.budget_kind == "spp", j.spp or 0, j.seconds or 0, -experiment.seeds.index(j.seed)))
    for j in reversed(cands):
        if load_result(layout, j) is not None:
            return j
    return None


def scene_images(experiment, layout, scene, assets, exposure):
    """HTML of a scene's image row, writing the PNGs it needs."""
    img_dir = os.path.join(layout.report, "images")
    os.makedirs(img_dir, exist_ok=True)
    parts = []
    ref_written = {}

    def ref_png(variant):
        path, label = reference_path(experiment, layout, scene, variant)
        if path is None:
            return None, None, label
        if path not in ref_written:
            ref = images.read_exr(path)
            rel = "images/%s__reference%s.png" % (scene.name, "__" + variant if scene.reference.per_variant else "")
            images.write_png(os.path.join(layout.report, rel), images.srgb8(ref.rgb, exposure))
            ref_written[path] = (rel, ref)
        rel, ref = ref_written[path]
        return rel, ref, label

    if scene.reference is not None and not scene.reference.per_variant:
        rel, _, label = ref_png(None)
        if rel:
            parts.append('<figure><img class="px" src="%s" alt="reference"><figcaption>reference: %s'
                         '</figcaption></figure>' % (assets.src(rel), html.escape(label)))
    for v in experiment.variants:
        job = _pick_image_job(experiment, layout, scene, v)
        if job is None:
            continue
        img = images.read_exr(layout.image_path(job))
        rel = "images/%s.png" % job.name
        images.write_png(os.path.join(layout.report, rel), images.srgb8(img.rgb, exposure))
        st = load_result(layout, job)["stats"]
        caption = "%s, %s spp, %.2f s" % (v, st.get("spp"), st.get("seconds", 0.0))
        ref_rel, ref, label = ref_png(v) if scene.reference is not None else (None, None, "")
        if ref_rel is None or ref.rgb.shape != img.rgb.shape:
            parts.append('<figure><img class="px" src="%s" alt="%s"><figcaption>%s</figcaption></figure>' % (
                assets.src(rel), html.escape(v), html.escape(caption)))
            continue
        heat_rel = "images/%s__relse.png" % job.name
        images.write_png(os.path.join(layout.report, heat_rel), heat_map(img.rgb, ref.rgb))
        m = image_metrics.error_metrics(img.rgb, ref.rgb)
        # Slider: the render over the reference, clipped at the slider; flip: one or the other.
        parts.append(
            '<figure class="cmpfig"><div class="cmp"><div class="stack"><img class="px" src="%(ref)s" '
            'alt="reference"><div class="top" style="width:128px"><img class="px" src="%(test)s" alt="%(v)s">'
            '</div></div><input type="range" min="0" max="100" value="50" oninput="slide(this)" '
            'aria-label="slider"></div>'
            '<figcaption>slider: %(v)s (left) | reference (right)<br>%(cap)s</figcaption></figure>'
            '<figure class="flipfig" data-testname="%(v)s" data-refname="reference" data-showing="test">'
            '<img class="px flip" src="%(test)s" alt="%(v)s"><img class="px flip" src="%(ref)s" alt="reference" '
            'style="display:none"><figcaption><button type="button" onclick="flip(this)">flip</button> '
            'showing <span class="flipname">%(v)s</span></figcaption></figure>'
            '<figure><img class="px" src="%(heat)s" alt="error of %(v)s"><figcaption>relative squared error of '
            '%(v)s<br>relMSE %(rel)s, SMAPE %(smape)s</figcaption></figure>' % {
                "ref": assets.src(ref_rel), "test": assets.src(rel), "heat": assets.src(heat_rel),
                "v": html.escape(v), "cap": html.escape(caption), "rel": _fmt(m["rel_mse"]),
                "smape": _fmt(m["smape"])})
    return '<div class="images">%s</div>' % "".join(parts)


def write_report(experiment, layout, rows, embed=False, exposure=1.0):
    """Writes report/index.html, report/plots/*.{png,svg}, report/images/*.png. Returns the
    HTML path."""
    os.makedirs(os.path.join(layout.report, "plots"), exist_ok=True)
    os.makedirs(os.path.join(layout.report, "images"), exist_ok=True)
    assets = Assets(layout.report, embed)
    agg = aggregate(rows)
    variants = list(experiment.variants)
    baseline = experiment.baseline
    heat_colorbar(os.path.join(layout.report, "images", "relse_colorbar.png"))

    counts = {}
    for r in rows:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    devices = sorted({str(r["device"]) for r in rows if r.get("device")})
    concurrency = sorted({str(r["concurrency"]) for r in rows if r.get("concurrency") not in ("", None)})
    out = ["<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">",
           "<title>Aperture experiment: %s</title>" % html.escape(experiment.name),
           "<style>%s</style></head><body>" % CSS,
           "<h1>Aperture experiment: %s</h1>" % html.escape(experiment.name)]
    if experiment.description:
        out.append("<p>%s</p>" % html.escape(experiment.description))
    out.append("<p class=\"muted\">%d jobs: %s. Device: %s. Jobs at once: %s. Variants: %s (baseline <b>%s</b>). "
               "Seeds: %s. Errors are means over seeds against each scene's reference; relMSE uses "
               "eps = %g, SMAPE eps = %g. Written %s. Data: <a href=\"../results.csv\">results.csv</a>, "
               "<a href=\"../results.json\">results.json</a>.</p>" % (
                   len(rows), ", ".join("%d %s" % (n, s) for s, n in sorted(counts.items())),
                   html.escape(", ".join(devices) or "?"), html.escape(", ".join(concurrency) or "?"),
                   html.escape(", ".join(variants)), html.escape(baseline),
                   html.escape(", ".join(str(s) for s in experiment.seeds)), image_metrics.REL_MSE_EPSILON,
                   image_metrics.PERCENTAGE_EPSILON, time.strftime("%Y-%m-%d %H:%M")))
    out.append("<table><tr><th class=\"l\">variant</th><th class=\"l\">flags</th></tr>%s</table>" % "".join(
        "<tr><td class=\"l\">%s</td><td class=\"l\"><code>%s</code></td></tr>" % (
            html.escape(v), html.escape(" ".join(
                "--%s%s" % (f, "" if val is None else " " + val) for f, val in experiment.variants[v]) or "(none)"))
        for v in variants))

    for scene in experiment.scenes:
        out.append("<h2 id=\"scene-%s\">Scene %s</h2>" % (html.escape(scene.name), html.escape(scene.name)))
        ref_label = scene.reference.label if scene.reference else "none"
        noise = [g["reference_rel_mse"] for g in agg if g["scene"] == scene.name and g.get("reference_rel_mse")]
        if noise:
            ref_label += " (its own noise adds relMSE %.3g to every point: the dotted line)" % float(np.median(noise))
        out.append("<p class=\"muted\"><code>%s</code>; reference: %s</p>" % (
            html.escape(os.path.relpath(scene.file, experiment.base_dir)), html.escape(ref_label)))
        out.append(_verdicts_html(experiment, rows, scene.name, variants, baseline))
        # Plots.
        plot_html = []
        for x in ("spp", "seconds"):
            for metric, label in METRICS:
                base = "plots/%s_%s_vs_%s" % (scene.name, metric, x)
                if convergence_plot(agg, scene.name, variants, metric, label, x, os.path.join(layout.report, base)):
                    plot_html.append((metric, '<a href="%s.png"><img src="%s" alt="%s against %s"></a>' % (
                        html.escape(base), assets.src(base + ".svg"), label, x)))
        main = [h for m, h in plot_html if m == MAIN_METRIC]
        other = [h for m, h in plot_html if m != MAIN_METRIC]
        if main:
            out.append('<div class="plots">%s</div>' % "".join(main))
        if other:
            out.append('<details><summary>MSE and SMAPE plots</summary><div class="plots">%s</div></details>'
                       % "".join(other))
        if not plot_html:
            out.append("<p class=\"muted\">No finished jobs with a reference yet.</p>")

        # Equal-time table.
        et = equal_time_table(agg, scene.name, variants, baseline, time_budgets=experiment.seconds)
        if et:
            out.append("<h3>Equal time</h3><p class=\"muted\">relMSE at the same render time (%s); "
                       "the ratio is the baseline's error over the variant's (above 1: the variant is "
                       "better; under it the %d%% interval from the seeds' own ratios).</p>" % (
                           "time-budget jobs" if experiment.seconds else
                           "log-log interpolated between the spp budgets", round(comparison_stats.LEVEL * 100)))
            head = "".join("<th>%s relMSE</th><th>spp</th><th>vs %s</th>" % (html.escape(v), html.escape(baseline))
                           for v in variants)
            body = []
            for t, cells, _ in et:
                tds = []
                for v in variants:
                    e, spp = cells[v]
                    iv = comparison_stats.equal_time_interval(
                        rows, scene.name, baseline, v, t, MAIN_METRIC, time_budget=bool(experiment.seconds))
                    tds.append("<td>%s</td><td>%s</td>%s" % (_fmt(e), _fmt(spp) if spp else "&ndash;",
                                                              _ratio_cell(cells[baseline][0], e, interval=iv)))
                body.append("<tr><td>%.3g s</td>%s</tr>" % (t, "".join(tds)))
            out.append("<table class=\"et\"><tr><th>seconds</th>%s</tr>%s</table>" % (head, "".join(body)))

        # Equal-error table.
        ee = equal_error_table(agg, scene.name, variants, baseline)
        if ee:
            out.append("<h3>Equal error</h3><p class=\"muted\">Render time and spp each variant needs to reach "
                       "the relMSE the baseline reaches at its spp budgets (log-log interpolated; &le;: reached "
                       "at the variant's smallest budget already; &ndash;: not reached within the measured "
                       "budgets); the ratio is the baseline's time over the "
                       "variant's (the speed-up), under it the %d%% interval from the seeds' own "
                       "speed-ups.</p>" % round(comparison_stats.LEVEL * 100))
            head = "".join("<th>%s seconds</th><th>spp</th><th>speed-up</th>" % html.escape(v) for v in variants)
            body = []
            for target, cells in ee:
                tds = []
                for v in variants:
                    sec, spp = cells[v]
                    base = cells[baseline][0]
                    tds.append("<td>%s</td><td>%s</td>%s" % (
                        _bound(sec), _bound(spp),
                        _ratio_cell(base[0] if base else None, sec[0] if sec else None,
                                    prefix="" if (sec is None or sec[1]) else "&ge;",
                                    interval=comparison_stats.equal_error_interval(
                                        rows, scene.name, baseline, v, target, MAIN_METRIC))))
                body.append("<tr><td>%s</td>%s</tr>" % (_fmt(target), "".join(tds)))
            out.append("<table class=\"ee\"><tr><th>relMSE</th>%s</tr>%s</table>" % (head, "".join(body)))

        # Per-budget summary.
        sg = [g for g in agg if g["scene"] == scene.name]
        if sg:
            out.append("<details><summary>All budgets (means over seeds)</summary><table><tr>"
                       "<th class=\"l\">variant</th><th>budget</th><th>spp</th><th>seconds</th><th>relMSE</th>"
                       "<th>MSE</th><th>SMAPE</th><th>pixel test pass fraction</th><th>seeds passing</th>"
                       "<th>non-finite samples</th></tr>%s</table></details>" % "".join(
                           "<tr><td class=\"l\">%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td>"
                           "<td>%s</td><td>%s</td><td>%s</td><td>%d</td></tr>" % (
                               html.escape(g["variant"]),
                               ("%d spp" % g["budget"]) if g["budget_kind"] == "spp" else ("%g s" % g["budget"]),
                               _fmt(g["spp"]), _seconds_cell(g["seconds"]), _fmt(g["rel_mse"]), _fmt(g["mse"]),
                               _fmt(g["smape"]), *_pixel_cells(g), g["non_finite"])
                           for g in sg))
            # Why a pixel test is n/a, in words (the cells carry it as a tooltip too).
            notes = sorted({g["pixel_note"] for g in sg if g["pass_fraction"] is None and g["pixel_note"]})
            for note in notes:
                out.append('<p class="muted">pixel test n/a: %s</p>' % html.escape(note))
        out.append("<h3>Images</h3>")
        out.append(scene_images(experiment, layout, scene, assets, exposure))
        out.append('<p><img src="%s" alt="heat-map colour scale" style="width:320px"></p>'
                   % assets.src("images/relse_colorbar.png"))
    out.append("<p class=\"muted\">Generated by <code>aperture experiment report</code> "
               "(python/aperture_tools/experiments).</p>")
    out.append("<script>%s</script></body></html>" % JS)
    path = os.path.join(layout.report, "index.html")
    atomic_write_text(path, "\n".join(out) + "\n")
    return path
