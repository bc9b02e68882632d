"""The sections of docs/accuracy.md on the error estimate, --target-rmse and early termination by output.

Written from study-estimate-*.json (`voltra study --error-estimate --target-rmse`) and termination.json
(`voltra render --error-estimate` at each threshold), as scripts/accuracy_report.py measures them;
scripts/accuracy_doc.py puts them on the page. Every figure comes from that data.
"""
import statistics


def fmt_ms(ms):
    return f"{ms:.1f}" if ms < 100 else f"{ms:.0f}"


def termination_text(value):
    return "off" if value is False else f"{value:g}"


def thresholds_of(data):
    for sweep in data.get("sweeps", []):
        if sweep["key"] == "early_termination":
            return sweep["values"]
    return []


def estimate_rows(data):
    return [r for r in data["rows"] if r.get("error_estimate")]


def ratio_range(rows):
    ratios = [r["error_estimate"]["rmse_rgb"] / r["rmse_rgb"] for r in rows]
    return (min(ratios), max(ratios)) if ratios else (float("nan"), float("nan"))


def estimate_table(data):
    lines = ["| early termination | step | GPU ms | measured RMSE (RGB) | estimated | estimated / measured | "
             "step term | termination term |", "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for threshold in thresholds_of(data):
        mine = sorted((r for r in estimate_rows(data) if r["early_termination"] == threshold), key=lambda r: -r["step"])
        for r in mine:
            e = r["error_estimate"]
            terms = e["by_source_rmse_rgb"]
            lines.append(f"| {termination_text(threshold)} | {r['step']:g} | {fmt_ms(r['gpu_ms'])} | {r['rmse_rgb']:.2e} | "
                         f"{e['rmse_rgb']:.2e} | {e['rmse_rgb'] / r['rmse_rgb']:.2f} | {terms.get('step', 0):.1e} | "
                         + (f"{terms['early_termination']:.1e}" if "early_termination" in terms else "—") + " |")
    return "\n".join(lines)


def picks_table(data):
    rows = data["rows"]
    lines = ["| target | picked: step, early termination | estimated | measured | measured / target | GPU ms | "
             "samples | the study's fastest row that meets it | time ratio | its row of fewest samples that meets it | "
             "samples ratio |", "|---:|---|---:|---:|---:|---:|---:|---|---:|---|---:|"]
    for p in data.get("target_picks", []):
        fast = rows[p["fastest_row_meeting_target"]] if p.get("fastest_row_meeting_target") is not None else None
        few = rows[p["fewest_samples_row_meeting_target"]] if p.get("fewest_samples_row_meeting_target") is not None else None
        describe = lambda r: (f"step {r['step']:g}, {termination_text(r['early_termination'])}: {fmt_ms(r['gpu_ms'])} ms, "
                              f"{r['samples']} samples, {r['rmse_rgb']:.2e}")
        lines.append(f"| {p['target_rmse']:.0e} | {p['step']:.3g}, {termination_text(p['early_termination'])} | "
                     f"{p['estimate_rmse_rgb']:.2e} | {p['rmse_rgb']:.2e} | {p['rmse_rgb'] / p['target_rmse']:.2f} | "
                     f"{fmt_ms(p['gpu_ms'])} | {p['samples']} | "
                     + (f"{describe(fast)} | {p['gpu_ms'] / fast['gpu_ms']:.2f}" if fast else "none | ") + " | "
                     + (f"{describe(few)} | {p['samples'] / few['samples']:.2f}" if few else "none | ") + " |")
    return "\n".join(lines)


def estimate_summary(data):
    parts = []
    for threshold in thresholds_of(data):
        lo, hi = ratio_range([r for r in estimate_rows(data) if r["early_termination"] == threshold])
        parts.append(f"{termination_text(threshold)}: {lo:.2f} to {hi:.2f}")
    return "; ".join(parts)


def same_settings_spread(data):
    """The largest time ratio between a pick and the study's row of the same samples: the timing noise."""
    rows, spread = data["rows"], 1.0
    for p in data.get("target_picks", []):
        i = p.get("fewest_samples_row_meeting_target")
        if i is not None and rows[i]["samples"] == p["samples"]:
            ratio = p["gpu_ms"] / rows[i]["gpu_ms"]
            spread = max(spread, ratio, 1 / ratio)
    return spread


def estimate_section(shaded, unshaded=None):
    picks = shaded.get("target_picks", [])
    worst = max((p["rmse_rgb"] / p["target_rmse"] for p in picks + (unshaded or {}).get("target_picks", [])),
                default=float("nan"))
    spread = max(same_settings_spread(shaded), same_settings_spread(unshaded) if unshaded else 1.0)
    text = f"""## The error estimate

`voltra render --error-estimate` estimates a frame's error from the frame itself, source by source
([cli.md](cli.md#render)). Measured by `voltra study --error-estimate --target-rmse` on {shaded['date_utc'][:10]}
({shaded['frames']} frames, {shaded['passes']} pass(es); reference: {shaded['references'][0]['description']}); here each configuration of the shaded anchor scene carries its own estimate
(dashed, the same colour) beside its error measured against the reference (solid), with early
termination at 0.99, at the `auto` thresholds of an 8-bit PNG (0.999) and of a float image (0.9999),
and off. The black triangles are what `voltra render --target-rmse` picks for targets
{', '.join(f"{p['target_rmse']:.0e}" for p in picks)}, at their measured error and time.

![error and its estimate versus time, shaded](accuracy/error_vs_time-estimate-shaded.png)

Estimated / measured, over steps {', '.join(f'{r:g}' for r in sorted({r['step'] for r in estimate_rows(shaded)}, reverse=True))}:
{estimate_summary(shaded)}.""" + (f""" Unshaded ([plot](accuracy/error_vs_time-estimate-unshaded.png)):
{estimate_summary(unshaded)}.""" if unshaded else "") + f"""

{estimate_table(shaded)}

### What --target-rmse picks

The search's picks, timed from a fresh renderer like a row, measured against the same reference;
the measured error is at most {worst:.2f} × the target, shaded and unshaded. Beside each, the fastest row
of the study above and the row of fewest samples whose measured error meets the target (the study's rows
are the ground truth the search does not have). Samples are the deterministic cost; the times come from a
shared machine, where a pick and a row of the same settings (the same samples) differ by up to
{spread:.1f}× in time, so the time ratios say little.

{picks_table(shaded)}
"""
    if unshaded and unshaded.get("target_picks"):
        text += f"""
Unshaded:

{picks_table(unshaded)}
"""
    return text


def termination_table(data):
    lines = ["| scene | early termination | samples | vs 0.99 | GPU ms | termination term | step term | "
             "8-bit rounding | term / rounding | term / step term |", "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for scene in data["scenes"]:
        base = next(r for r in scene["rows"] if r["early_termination"] == 0.99)
        for r in scene["rows"]:
            lines.append(f"| {scene['name']} | {termination_text(r['early_termination'])} | {r['samples']} | "
                         f"{(r['samples'] / base['samples'] - 1) * 100:+.0f}% | {fmt_ms(r['median_gpu_ms'])} | "
                         f"{r['early_termination_rmse']:.1e} | {r['step_rmse']:.1e} | {r['output_rounding_rmse']:.1e} | "
                         f"{r['early_termination_rmse'] / r['output_rounding_rmse']:.2f} | "
                         f"{r['early_termination_rmse'] / r['step_rmse']:.2f} |")
    return "\n".join(lines)


def termination_section(data):
    scenes = data["scenes"]

    def at(scene, threshold):
        return next(r for r in scene["rows"] if r["early_termination"] == threshold)

    def over_rounding(threshold):
        return [s["name"] for s in scenes if at(s, threshold)["early_termination_rmse"] > at(s, threshold)["output_rounding_rmse"]]

    def cost(threshold):
        c = [at(s, threshold)["samples"] / at(s, 0.99)["samples"] - 1 for s in scenes]
        return f"{min(c) * 100:+.0f}% to {max(c) * 100:+.0f}%"

    def of_step(threshold):
        return max(at(s, threshold)["early_termination_rmse"] / at(s, threshold)["step_rmse"] for s in scenes)

    over99, over999 = over_rounding(0.99), over_rounding(0.999)
    n = len(scenes)
    return f"""## Early termination by output

A threshold drops the light behind the rays it stops; what that costs an image depends on what the
image can show. Measured {data.get('date_utc', '')[:10]}: each scene rendered at each threshold by `voltra render --error-estimate` into an 8-bit
PNG ({data['image'][0]}×{data['image'][1]}, the scene's step; GPU ms the median of frames 2..{data['frames']},
on a shared machine, so noisy: samples are the deterministic cost): the samples taken, the estimate's
early-termination term (the frame against the same rays continued), its step term, and the PNG's
rounding (exact: the written values minus the rendered ones).

{termination_table(data)}

- **8-bit.** The light 0.99 drops is more than the PNG's rounding on {len(over99)} of the {n} scenes
  ({', '.join(over99) or 'none'}); 0.999's is more on {len(over999)} ({', '.join(over999) or 'none'}), for
  {cost(0.999)} samples against 0.99. So `auto` is 0.999 for an 8-bit image.
- **16-bit and float.** There the step's error is what remains: 0.999's term reaches {of_step(0.999):.2f} of
  the step term at the scene's step, 0.9999's {of_step(0.9999):.2f}, for {cost(0.9999)} samples against 0.99
  (off: {cost(False)}). So `auto` is 0.9999 for a 16-bit TIFF or a float EXR, and in `voltra study`.
- **A requested error.** `voltra render --target-rmse` loosens or tightens the threshold from the output's
  as the target allows (its picks above).
"""
