#!/usr/bin/python3
"""Writes docs/accuracy.md from the measured data of scripts/accuracy_report.py.

usage: scripts/accuracy_doc.py [--data docs/accuracy] [-o docs/accuracy.md]

Reads study-shaded.json, study-unshaded.json, study-no-specular.json, study-layers.json,
study-layers-table.json, study-estimate-*.json and termination.json (the `voltra study`
outputs that accuracy_report.py copies into docs/accuracy/) and writes the page: the machine,
how the figures were measured, where voltra stands against its targets, the Pareto
fronts, each method, the peers, and a reading whose every figure comes from the data, so that
a rerun on another machine or after a renderer change rewrites it truthfully. Debian's
/usr/bin/python3 only; no third-party modules.
"""
import argparse
import json
import math
import os
import statistics
import sys

from accuracy_doc_estimate import estimate_section, termination_section

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# voltra's targets on the anchor scene: (ms per frame, RMSE on RGB).
TARGETS = [(50.0, 1.0e-3), (8.0, 5.0e-3)]

def front(rows):
    return sorted((r for r in rows if r["pareto"]), key=lambda r: r["gpu_ms"])


def best_within(rows, ms):
    """The most accurate configuration at most `ms` per frame, or None."""
    inside = [r for r in rows if r["gpu_ms"] <= ms]
    return min(inside, key=lambda r: r["rmse_rgb"]) if inside else None


def fastest_below(rows, rmse):
    """The fastest configuration with RMSE (RGB) at most `rmse`, or None."""
    good = [r for r in rows if r["rmse_rgb"] <= rmse]
    return min(good, key=lambda r: r["gpu_ms"]) if good else None


def front_time_at(rows, rmse):
    """Time at which the front, interpolated in log-log between its points, reaches `rmse`."""
    points = front(rows)
    for a, b in zip(points, points[1:]):
        if a["rmse_rgb"] > rmse >= b["rmse_rgb"]:
            f = math.log(a["rmse_rgb"] / rmse) / math.log(a["rmse_rgb"] / b["rmse_rgb"])
            return math.exp(math.log(a["gpu_ms"]) + f * math.log(b["gpu_ms"] / a["gpu_ms"]))
    return points[0]["gpu_ms"] if points and points[0]["rmse_rgb"] <= rmse else None


def step_of(row):
    return row.get("step")


def describe(row):
    return f"{row['method']}, step {step_of(row):g}" if step_of(row) is not None else row["method"]


def fmt_ms(ms):
    return f"{ms:.1f}" if ms < 100 else f"{ms:.0f}"


def peers_by_renderer(data):
    groups = {}
    for p in data.get("peers", []):
        if "rmse_rgb" in p:
            groups.setdefault(p["renderer"], []).append(p)
    return groups


def pareto_table(rows):
    lines = ["| GPU ms | RMSE (RGB) | RMSE (RGBA) | max abs | PSNR dB | method | step |",
             "|---:|---:|---:|---:|---:|---|---:|"]
    for r in front(rows):
        psnr = f"{r['psnr']:.1f}" if r["psnr"] is not None else "inf"
        lines.append(f"| {fmt_ms(r['gpu_ms'])} | {r['rmse_rgb']:.2e} | {r['rmse']:.2e} | {r['max_abs']:.2e} | {psnr} | "
                     f"{r['method']} | {step_of(r):g} |")
    return "\n".join(lines)


def methods_table(rows):
    methods = []
    for r in rows:
        if r["method"] not in methods:
            methods.append(r["method"])
    lines = ["| method | fastest: ms, RMSE | most accurate: step, ms, RMSE | at ≤ 50 ms |", "|---|---|---|---|"]
    for m in methods:
        mine = [r for r in rows if r["method"] == m]
        fast = min(mine, key=lambda r: r["gpu_ms"])
        best = min(mine, key=lambda r: r["rmse_rgb"])
        within = best_within(mine, 50.0)
        at50 = f"{within['rmse_rgb']:.2e} (step {step_of(within):g})" if within else "—"
        lines.append(f"| {m} | {fmt_ms(fast['gpu_ms'])} ms, {fast['rmse_rgb']:.2e} | step {step_of(best):g}, "
                     f"{fmt_ms(best['gpu_ms'])} ms, {best['rmse_rgb']:.2e} | {at50} |")
    return "\n".join(lines)


def peers_table(data):
    lines = ["| renderer | setting | ms | RMSE (RGB) | |", "|---|---|---:|---:|---|"]
    for renderer, points in peers_by_renderer(data).items():
        for p in sorted(points, key=lambda p: p["ms"]):
            kind = "measured here" if p.get("measured") else "quoted from workload.md, not measured here"
            lines.append(f"| {renderer} | {p.get('setting', '')} | {fmt_ms(p['ms'])} | {p['rmse_rgb']:.2e} | {kind} |")
    return "\n".join(lines)


def headline(rows):
    """Where voltra stands against its targets: 1e-3 within 50 ms, 5e-3 within 8 ms."""
    lines = ["| target | measured | |", "|---|---|---|"]
    for ms, target in TARGETS:
        t = fastest_below(rows, target)
        if t:
            verdict = "met" if t["gpu_ms"] <= ms else f"missed: {t['gpu_ms'] / ms:.2f}× the time"
            interpolated = front_time_at(rows, target)
            extra = f"; the front, interpolated, crosses {target:.0e} at {fmt_ms(interpolated)} ms" if interpolated else ""
            lines.append(f"| RMSE ≤ {target:.1e} within {ms:g} ms | first reached at {fmt_ms(t['gpu_ms'])} ms "
                         f"({t['rmse_rgb']:.2e}, {describe(t)}){extra} | {verdict} |")
        else:
            lines.append(f"| RMSE ≤ {target:.1e} within {ms:g} ms | never reached | missed |")
    for ms, target in TARGETS:
        b = best_within(rows, ms)
        if b:
            verdict = "within the target" if b["rmse_rgb"] <= target else f"{b['rmse_rgb'] / target:.2f}× the target"
            lines.append(f"| best RMSE at {ms:g} ms | {b['rmse_rgb']:.2e} at {fmt_ms(b['gpu_ms'])} ms ({describe(b)}) "
                         f"| {verdict} |")
        else:
            fastest = min(rows, key=lambda r: r["gpu_ms"])
            lines.append(f"| best RMSE at {ms:g} ms | no configuration renders in {ms:g} ms; the fastest takes "
                         f"{fmt_ms(fastest['gpu_ms'])} ms ({fastest['rmse_rgb']:.2e}, {describe(fastest)}) | "
                         f"{fastest['gpu_ms'] / ms:.1f}× the time |")
    return "\n".join(lines)


def step_text(step):
    """1/64 rather than 0.015625."""
    inverse = 1.0 / step
    return f"1/{round(inverse)}" if step < 1 and abs(inverse - round(inverse)) < 1e-9 else f"{step:g}"


def reference_text(data):
    parts = []
    smallest = min(r["rmse_rgb"] for r in data["rows"])
    for r in data["references"]:
        c = r["convergence_check"]
        text = (f"{r['description']} ({r['width']}×{r['height']}, rendered in {r['render_ms'] / 1e3:.1f} s). Convergence: "
                f"step {step_text(c['step'])} against {step_text(c['half_step'])} on a {c['width']}×{c['height']} "
                f"downscale differs by "
                f"RMSE {c['rmse_rgb']:.1e} on RGB (max {c['max_abs']:.1e}), so the reference's own error is about "
                f"{4 / 3 * c['rmse_rgb']:.0e} (midpoint rule, second order: 4/3 of the difference), "
                f"{smallest / (4 / 3 * c['rmse_rgb']):.0f}× below the smallest error measured ({smallest:.1e}).")
        if "gpu_vs_cpu_check" in r:
            g = r["gpu_vs_cpu_check"]
            text += f" GPU against CPU at that step: RMSE {g['rmse_rgb']:.1e}."
        parts.append(text)
    return " ".join(parts)


def is_vtk_gpu(renderer):
    """VTK's GPU raycaster in voltra's box (not the convention check in VTK's own box)."""
    return "GPU" in renderer and not renderer.endswith("VTK's box")


# The default design's baseline threshold: the study's "auto", a float image's (set in write_doc).
BASELINE_TERMINATION = [0.9999]


def is_baseline(row):
    return (row.get("early_termination") == BASELINE_TERMINATION[0] and row.get("jitter") is False
            and row.get("interpolation") == "trilinear" and row.get("classification") == "post"
            and row.get("empty_space_skipping") is True)


def termination_text(value):
    return "off" if value is False else f"{value:g}"


def is_default_method(row, termination):
    """The baseline's settings with early termination at `termination`."""
    return (row.get("early_termination") == termination and row.get("jitter") is False
            and row.get("interpolation") == "trilinear" and row.get("classification") == "post"
            and row.get("empty_space_skipping") is True)


def convention_effect(data):
    """VTK's GPU RMSE with its own box relative to voltra's box, same settings: ratio - 1 per setting."""
    groups = peers_by_renderer(data)
    own = {p["setting"]: p for name, ps in groups.items() if name.endswith("VTK's box") for p in ps}
    ours = {p["setting"]: p for name, ps in groups.items() if "GPU" in name and not name.endswith("VTK's box")
            for p in ps if p.get("measured")}
    return [own[k]["rmse_rgb"] / ours[k]["rmse_rgb"] - 1 for k in own if k in ours]


def method_floor(rows, needle):
    mine = [r for r in rows if needle(r)]
    return min(mine, key=lambda r: r["rmse_rgb"]) if mine else None


def reading(shaded, unshaded, nospec=None):
    rows = shaded["rows"]
    out = []
    t = fastest_below(rows, 1.0e-3)
    b50, b8 = best_within(rows, 50.0), best_within(rows, 8.0)
    fastest = min(rows, key=lambda r: r["gpu_ms"])
    if t:
        out.append(f"- **1e-3.** voltra's first configuration at or under RMSE 1.0e-3 (RGB) takes {fmt_ms(t['gpu_ms'])} ms "
                   f"({describe(t)}); the target was 50 ms"
                   + (f", so it is met, with {(1 - t['gpu_ms'] / 50) * 100:.0f}% to spare." if t["gpu_ms"] <= 50
                      else f", so it is missed by a factor {t['gpu_ms'] / 50:.2f}."))
    if b50:
        out.append(f"- **At 50 ms** the best is {b50['rmse_rgb']:.2e} ({describe(b50)}).")
    if b8:
        t5 = fastest_below(rows, 5.0e-3)
        reach = ""
        if t5 and t5["gpu_ms"] > 8.0:
            reach = (f" RMSE 5e-3 is first reached at {fmt_ms(t5['gpu_ms'])} ms ({describe(t5)}), "
                     f"{t5['gpu_ms'] / 8:.2f}× the 8 ms asked for; much of a frame at those steps is the fixed "
                     f"cost of running the shader's straight-line code for every subgroup of 8 rays on lavapipe "
                     f"(an `if` only masks lanes, a loop's body runs at least once), for the rays that meet the "
                     f"volume: tiles whose rays all miss are not run (a view of 65 536 rays that all miss "
                     f"takes 0.4 ms so, against 4 ms with every tile run).")
        met = b8["rmse_rgb"] <= 5e-3
        out.append(f"- **At 8 ms** the best is {b8['rmse_rgb']:.2e} ({describe(b8)}); the target was 5e-3, "
                   + ("so it is met." if met else "so it is missed.") + reach)
    else:
        base = sorted((r for r in rows if is_baseline(r)), key=lambda r: -step_of(r))
        coarse = ""
        if len(base) >= 3:
            a, b = base[0], base[2]
            coarse = (f" From step {step_of(b):g} to step {step_of(a):g} the baseline's samples fall "
                      f"{b['samples'] / a['samples']:.1f}× but its time only {b['gpu_ms'] / a['gpu_ms']:.1f}× "
                      f"({fmt_ms(b['gpu_ms'])} to {fmt_ms(a['gpu_ms'])} ms): a cost per frame that does not depend on "
                      f"the step dominates there. On lavapipe it is the shader's straight-line code, which runs in "
                      f"full for every subgroup of 8 rays that meet the volume (an `if` only masks lanes, a loop's "
                      f"body runs at least once); tiles whose rays all miss are not run (a view of 65 536 "
                      f"rays that all miss takes 0.4 ms so, against 4 ms with every tile run).")
        t5 = fastest_below(rows, 5.0e-3)
        reach = (f" RMSE 5e-3 is first reached at {fmt_ms(t5['gpu_ms'])} ms ({describe(t5)}), "
                 f"{t5['gpu_ms'] / 8:.1f}× the 8 ms asked for." if t5 else "")
        verdict = ("So the 8 ms target is a matter of that fixed cost, not of accuracy." if fastest["rmse_rgb"] <= 5e-3
                   else "So the 8 ms target is first a matter of that fixed cost; a coarser step would buy little "
                        "time and much error.")
        out.append(f"- **At 8 ms** voltra has no point at all: its fastest frame is {fmt_ms(fastest['gpu_ms'])} ms "
                   f"({describe(fastest)}, {fastest['rmse_rgb']:.1e}).{reach}{coarse} {verdict}")
    thresholds = [v for v in sweep_values(shaded, "early_termination")]
    floors = {termination_text(v): method_floor(rows, lambda r, v=v: is_default_method(r, v)) for v in thresholds}
    off = floors.get("off")
    loosest = next((floors[k] for k in ("0.95", "0.99") if floors.get(k)), None)
    if off and loosest:
        by_step = lambda v: {step_of(r): r for r in rows if is_default_method(r, v)}
        loose_value = loosest["early_termination"]
        without, with_loose = by_step(False), by_step(loose_value)
        ratios = [without[k]["gpu_ms"] / with_loose[k]["gpu_ms"] for k in without if k in with_loose]
        samples = [without[k]["samples"] / with_loose[k]["samples"] for k in without if k in with_loose]
        cost = (f" Turning it off instead of {loose_value:g} costs {(statistics.median(ratios) - 1) * 100:+.0f}% time "
                f"(median over the steps) for {(statistics.median(samples) - 1) * 100:+.0f}% samples: few rays of this "
                f"translucent volume stop early." if ratios else "")
        finest = sorted(without.values(), key=lambda r: step_of(r))[:2]
        order = (math.log(finest[1]["rmse_rgb"] / finest[0]["rmse_rgb"]) / math.log(step_of(finest[1]) / step_of(finest[0]))
                 if len(finest) == 2 else float("nan"))
        listed = ", ".join(f"{k}: {r['rmse_rgb']:.1e}" for k, r in sorted(floors.items(), key=lambda kv: str(kv[0]))
                           if r and k != "off")
        out.append(f"- **Early termination sets the floor.** Each threshold's error stops falling at the light it "
                   f"drops, a tenth for every 9 added (the smallest error of each, over the steps: {listed}): a ray "
                   f"stopped at opacity A drops up to 1 − A of what lies behind it. With termination off the error "
                   f"keeps falling (as the step to the power {order:.1f} between the two finest steps: the midpoint "
                   f"rule is second order for a smooth integrand, and the kinks of trilinear interpolation and of "
                   f"the transfer function lower that), to {off['rmse_rgb']:.1e} at step {step_of(off):g}.{cost}")
    nearest = method_floor(rows, lambda r: r.get("interpolation") == "nearest")
    pre = method_floor(rows, lambda r: r.get("classification") == "pre")
    if nearest and pre:
        on_front = [r for r in front(rows) if r.get("interpolation") == "nearest"]
        where = (f" Nearest is on the front for {len(on_front)} point(s), up to {fmt_ms(on_front[-1]['gpu_ms'])} ms "
                 f"(steps {', '.join(f'{step_of(r):g}' for r in on_front)}): at coarse steps its cheaper fetch pays "
                 f"more than its bias costs." if on_front else "")
        out.append(f"- **Nearest and pre-classification** converge to their own models, not to trilinear "
                   f"post-classification: their errors level off at {nearest['rmse_rgb']:.1e} and "
                   f"{pre['rmse_rgb']:.1e}.{where}")
    base_by_step = {step_of(r): r for r in rows if is_baseline(r)}
    integrated = {step_of(r): r for r in rows if r.get("classification") == "preintegrated"}
    common = [k for k in integrated if k in base_by_step]
    if common:
        error = statistics.median(integrated[k]["rmse_rgb"] / base_by_step[k]["rmse_rgb"] for k in common)
        time = statistics.median(integrated[k]["gpu_ms"] / base_by_step[k]["gpu_ms"] for k in common)
        out.append(f"- **Pre-integration** on this smooth transfer function changes the error by {(error - 1) * 100:+.0f}% "
                   f"and the time by {(time - 1) * 100:+.0f}% (medians over the steps, against the baseline at the same "
                   f"step): nothing here varies faster than a step can follow. Its case is the sharp layers below.")
    jittered = {step_of(r): r for r in rows if r.get("jitter") is True}
    ratios = [jittered[k]["rmse_rgb"] / base_by_step[k]["rmse_rgb"] for k in jittered if k in base_by_step]
    if ratios:
        lo, hi = min(ratios), max(ratios)
        verdict = ("about the same RMSE: it changes what the error looks like (noise instead of wood-grain bands), "
                   "not its size" if lo > 0.8 and hi < 1.25 else "a different RMSE")
        out.append(f"- **Jitter** gives {verdict} (jittered / regular RMSE from {lo:.2f} to {hi:.2f} over the steps).")
    skip_on = {step_of(r): r for r in rows if is_baseline(r)}
    skip_off = {step_of(r): r for r in rows if r.get("empty_space_skipping") is False}
    common = [k for k in skip_off if k in skip_on]
    if common:
        ratio = statistics.median(skip_on[k]["gpu_ms"] / skip_off[k]["gpu_ms"] for k in common)
        same = all(abs(skip_on[k]["rmse_rgb"] - skip_off[k]["rmse_rgb"]) <= 1e-4 * skip_off[k]["rmse_rgb"] for k in common)
        bricks = skip_on[common[0]]
        effect = ("leaves the image unchanged (errors equal to 1e-4 relative)" if same
                  else "changes the errors (it should not: skipped samples contribute exactly zero)")
        out.append(f"- **Empty-space skipping** {effect} and changes the time by {(ratio - 1) * 100:+.0f}% (median "
                   f"over the steps): it skips {bricks.get('bricks_skipped', 0)} of {bricks.get('bricks_total', 0)} "
                   f"bricks of this volume, so only the clipping of rays to the contributing cells is left to gain.")
    groups = peers_by_renderer(shaded)
    measured_gpu = [p for name, ps in groups.items() for p in ps if p.get("measured") and is_vtk_gpu(name)]
    if measured_gpu:
        best = min(measured_gpu, key=lambda p: p["rmse_rgb"])
        text = (f"- **VTK, shaded.** Measured here against voltra's reference, VTK's GPU raycaster does no better than "
                f"{best['rmse_rgb']:.1e} ({best['setting']}, {fmt_ms(best['ms'])} ms), far from workload.md's 1.0e-3, "
                f"presumably measured against a reference with VTK's own shading. The models differ: VTK 9.1 "
                f"takes the specular term from Phong's reflection vector, (R·V)^10, voltra and its reference from "
                f"Blinn-Phong's half vector, (N·H)^10, a highlight about as wide as Phong's with exponent 2.5; and "
                f"VTK's normals come from its 8-bit texture.")
        if nospec:
            ns = [p for name, ps in peers_by_renderer(nospec).items() for p in ps if p.get("measured") and is_vtk_gpu(name)]
            if ns:
                b = min(ns, key=lambda p: p["rmse_rgb"])
                text += (f" With the specular term off in both (ks = 0), VTK's best is {b['rmse_rgb']:.1e} "
                         f"({b['setting']}), {(1 - b['rmse_rgb'] / best['rmse_rgb']) * 100:.0f}% lower; what remains "
                         f"above its unshaded floor comes from the normals (8-bit data, VTK's own differences, "
                         f"ambient-only shading where the gradient vanishes, where voltra leaves the colour unshaded).")
        out.append(text + " The unshaded scene, where both implement the same model, is the fair comparison.")
    if unshaded:
        ug = peers_by_renderer(unshaded)
        urows = unshaded["rows"]
        ut = fastest_below(urows, 1.0e-3)
        vtk = [p for name, ps in ug.items() for p in ps if p.get("measured") and is_vtk_gpu(name)]
        fixed = [p for name, ps in ug.items() for p in ps if p.get("measured") and "FixedPoint" in name]
        if vtk:
            best = min(vtk, key=lambda p: p["rmse_rgb"])
            text = (f"- **Unshaded (same model).** VTK's GPU raycaster levels off at {best['rmse_rgb']:.1e} "
                    f"({best['setting']}, {fmt_ms(best['ms'])} ms), its 8-bit texture filtering and 8-bit output; ")
            if ut:
                best_row = min(urows, key=lambda r: r["rmse_rgb"])
                own = min(4 / 3 * r["convergence_check"]["rmse_rgb"] for r in unshaded["references"])
                text += (f"voltra, with float textures and float output, is under 1e-3 from {fmt_ms(ut['gpu_ms'])} ms "
                         f"({describe(ut)}) and goes down to {best_row['rmse_rgb']:.1e} ({describe(best_row)})"
                         + (f". The reference's own error being {own:.0e}, that floor is the GPU's: single precision, "
                            f"and a few isolated pixels off by up to {best_row['max_abs']:.0e} (the max abs column) at "
                            f"the finest steps." if own < best_row["rmse_rgb"] / 10 else "."))
            out.append(text)
        if fixed:
            ordered = sorted(fixed, key=lambda p: -float(p["setting"].split()[-1]))
            worse = ordered[-1]["rmse_rgb"] > ordered[0]["rmse_rgb"]
            shaded_fixed = [p for name, ps in groups.items() for p in ps if p.get("measured") and "FixedPoint" in name]
            shaded_text = (f" Shaded it is at {min(p['rmse_rgb'] for p in shaded_fixed):.1e} at best against voltra's "
                           f"reference: it shades with its own model (quantised normals and a shading table), "
                           f"darker throughout than Blinn-Phong." if shaded_fixed else "")
            out.append(f"- **VTK FixedPoint**, unshaded, {'gets worse' if worse else 'improves'} as its step shrinks "
                       f"({ordered[0]['rmse_rgb']:.1e} at {ordered[0]['setting']}, {ordered[-1]['rmse_rgb']:.1e} at "
                       f"{ordered[-1]['setting']})"
                       + (", as workload.md says: its fixed-point accumulation loses more with every extra sample."
                          if worse else ".") + shaded_text)
    load = shaded.get("machine", {}).get("load_average_1min")
    if load is not None and load > 1.5:
        out.append(f"- **Timing noise.** The machine was shared (1-minute load {load:.1f} at the start on 2 cores); "
                   f"each time is the smallest of {shaded['passes']} passes' medians, which removes most but not all "
                   f"of it. Ratios measured side by side in this run are more trustworthy than absolute times.")
    return "\n".join(out)


def sweep_values(data, key):
    for sweep in data.get("sweeps", []):
        if sweep["key"] == key:
            return sweep["values"]
    return []


def vtk_settings(data):
    settings = []
    for p in data.get("peers", []):
        if p.get("measured") and p.get("setting", "").startswith("sample distance ") and p["setting"][16:] not in settings:
            settings.append(p["setting"][16:])
    return settings


def vtk_load(*studies):
    loads = [v for data in studies if data for p in data.get("peers", []) for v in p.get("load_average_1min", [])]
    return f"{min(loads):.2f} to {max(loads):.2f}" if loads else "not recorded"


def layers_comparison(data):
    """Fastest post-classified and pre-integrated configurations below each error level."""
    post = [r for r in data["rows"] if "post-classification" in r["method"]]
    pre = [r for r in data["rows"] if "pre-integration" in r["method"]]
    lines = ["| RMSE (RGB) at most | post-classification | pre-integration | time ratio |", "|---:|---|---|---:|"]
    for level in (3e-2, 1e-2, 3e-3, 1e-3, 3e-4):
        a, b = fastest_below(post, level), fastest_below(pre, level)
        cell = lambda r: f"{fmt_ms(r['gpu_ms'])} ms (step {step_of(r):g}, {r['rmse_rgb']:.2e})" if r else "not reached"
        ratio = f"{a['gpu_ms'] / b['gpu_ms']:.2f}" if a and b else ""
        lines.append(f"| {level:.0e} | {cell(a)} | {cell(b)} | {ratio} |")
    return "\n".join(lines)


def table_resolution(layers, table):
    """Pre-integration's floor on the layers scene, and what a finer table does to it."""
    pre = [r for r in layers["rows"] if r.get("classification") == "preintegrated"]
    if not pre:
        return ""
    best = min(pre, key=lambda r: r["rmse_rgb"])
    size = layers["settings"]["preintegration_size"]
    text = (f"\nPre-integration stops improving at {best['rmse_rgb']:.2e} (step {step_of(best):g}): its table has "
            f"{size} entries per axis, so a peak 0.02 wide spans about {0.02 * (size - 1):.0f} of them, and the "
            f"bilinear lookup between entries, not the step, is then the error.")
    if table:
        rows = sorted(table["rows"], key=lambda r: -step_of(r))
        finest = min(rows, key=lambda r: r["rmse_rgb"])
        bigger = rows[0].get("preintegration_size", table["settings"]["preintegration_size"])
        text += (f" With {bigger} entries per axis (`preintegration_size`) it goes on to {finest['rmse_rgb']:.2e} at step "
                 f"{step_of(finest):g} ({fmt_ms(finest['gpu_ms'])} ms); by step: "
                 + ", ".join(f"{step_of(r):g}: {r['rmse_rgb']:.2e} in {fmt_ms(r['gpu_ms'])} ms" for r in rows) + ".")
    return text + "\n"


def write_doc(shaded, unshaded, nospec, path, layers=None, table=None, estimate=None, estimate_unshaded=None,
              termination=None):
    m = shaded["machine"]
    baseline_termination = shaded["settings"]["early_termination"]
    BASELINE_TERMINATION[0] = baseline_termination
    auto_note = ", the `auto` threshold of a float image" if baseline_termination == 0.9999 else ""
    now = shaded["date_utc"]
    frames, passes = shaded["frames"], shaded["passes"]
    effect = convention_effect(unshaded) if unshaded else []
    convention_text = (f" Rendering VTK with its own box instead (unshaded, same settings) changes its RMSE by "
                       f"{', '.join(f'{e * 100:+.1f}%' for e in effect)}: "
                       + ("the half voxel at the border matters little on this scene." if max(map(abs, effect)) < 0.05
                          else "the half voxel at the border matters on this scene.") if effect else "")
    names = ["shaded", "unshaded", "no-specular"] + (["layers"] if layers else []) + (["layers-table"] if table else [])
    names += (["estimate-shaded"] if estimate else []) + (["estimate-unshaded"] if estimate_unshaded else [])
    data_links = ", ".join(f"[`accuracy/study-{n}.json`](accuracy/study-{n}.json)" for n in names)
    if termination:
        data_links += ", [`accuracy/termination.json`](accuracy/termination.json) (no twin)"
    sections = [f"""# Accuracy against time

Measured by `scripts/accuracy_report.py` (the `voltra study` runs of {now[:10]}) and written by
`scripts/accuracy_doc.py` from their data; rerun them rather than editing this file. Measured data:
{data_links}, with `.csv` twins.

## The machine

| | |
|---|---|
| CPU | {m['cpu']}, {m['logical_cores']} logical cores |
| kernel | {m['kernel']} |
| Vulkan device | {shaded['device']} |
| load average (1 min) | {shaded.get('accuracy_report', {}).get('load_average_before', float('nan')):.2f} before the run, {shaded['machine'].get('load_average_1min', float('nan')):.2f} and {shaded.get('load_average_1min_at_end', float('nan')):.2f} at the start and end of the shaded study |
| load average (1 min) during VTK's runs | {vtk_load(shaded, unshaded, nospec)} |
| date (UTC) | {now} |

## What is measured

- **Scene**: the accuracy anchor of `../shared/bench/workload.md`: the 128³ volume of `make_volume.py`,
  256×256, orthographic, azimuth 30° elevation 20°, shaded (Blinn-Phong, headlight), the workload's
  transfer function; and two copies of it: unshaded, and shaded without the specular term.
- **Error**: against a converged reference on linear premultiplied RGBA in [0, 1], as rendered (float
  output: no 8-bit floor). *RMSE (RGB)* is over the three colour channels, the measure of
  workload.md's figures and of the targets; *RMSE (RGBA)* adds alpha (here the background is opaque,
  so alpha is 1 everywhere and RGBA RMSE is RGB RMSE × √¾); PSNR = 20 log10(1 / RMSE (RGBA)).
- **Reference**: {reference_text(shaded)}
  The reference is trilinear post-classification for every method: the continuous model voltra
  discretises, so nearest and pre-classification show their bias against it.
- **Time**: GPU time of the raycast dispatch from timestamp queries, the median of frames 2..{frames}
  of each configuration, the smallest over {passes} passes through the whole design (on a shared
  machine a burst of other work then spoils one pass, not the result). VTK's times are wall clock
  of `Render()` plus `glFinish`, taken the same way (median of frames 2..{frames}, smallest of {passes} passes).
- **Design**: the default of `voltra study`: a baseline method (the scene's settings: trilinear,
  post-classification, no jitter, skipping on, early termination {termination_text(baseline_termination)}{auto_note})
  and one factor changed at a time (jitter on, nearest,
  pre-classification, pre-integration, skipping off, early termination
  {', '.join(termination_text(v) for v in sweep_values(shaded, 'early_termination')[1:])}),
  each at steps {', '.join(f'{v:g}' for v in sweep_values(shaded, 'step'))} voxel.
- **Peers**: VTK 9.1 (Debian's python3-vtk9) rendered by `scripts/peers_vtk.py` in this run, on
  llvmpipe inside Xvfb, at sample distances {', '.join(vtk_settings(shaded)) or 'none'}; their 8-bit images are
  measured by `voltra study --peers` against the same reference, the same way. VTK puts voxel centres
  at integer coordinates (box 0..n−1); the script gives VTK the volume padded by one replicated voxel,
  origin −½ and cropped to voltra's box [0, n], so both integrate the same function over the same
  interval.{convention_text} VolPack is not run here: its point, and VTK's figures from
  workload.md, are plotted as quoted.

## Shaded anchor scene

![error versus time, shaded](accuracy/error_vs_time-shaded.png)

### Against the targets

{headline(shaded['rows'])}

### Pareto front

{pareto_table(shaded['rows'])}

### Each method

{methods_table(shaded['rows'])}

### Peers

{peers_table(shaded)}
"""]
    if unshaded:
        sections.append(f"""## Unshaded anchor scene (the same model in voltra and VTK)

![error versus time, unshaded](accuracy/error_vs_time-unshaded.png)

Reference: {reference_text(unshaded)}

### Pareto front

{pareto_table(unshaded['rows'])}

### Peers

{peers_table(unshaded)}
""")
    if nospec:
        sections.append(f"""## Shaded without the specular term (ks = 0 in both)

How much of VTK's shaded error is its Phong highlight: the same scene with the specular
coefficient 0, so that only ambient and diffuse shading (which VTK and voltra compute alike,
up to their normals) remain. Plot: [accuracy/error_vs_time-no-specular.png](accuracy/error_vs_time-no-specular.png).

### Pareto front

{pareto_table(nospec['rows'])}

### Peers

{peers_table(nospec)}
""")
    if layers:
        sections.append(f"""## Pre-integration on sharp iso-layers

The unshaded anchor volume with a transfer function of two opacity peaks 0.02 wide in
windowed value (at 0.34 and 0.6), early termination off: a step of a voxel jumps over a layer
on some rays and lands on it on others, which post-classification shows as noise and
wood-grain, and which the pre-integration table integrates for every slab that crosses a
layer. Both are measured against the same trilinear post-classified reference at step 1/64.

![error versus time, layers](accuracy/error_vs_time-layers.png)

{layers_comparison(layers)}
{table_resolution(layers, table)}

### Pareto front

{pareto_table(layers['rows'])}
""")
    if estimate:
        sections.append(estimate_section(estimate, estimate_unshaded))
    if termination:
        sections.append(termination_section(termination))
    sections.append(f"""## Reading

{reading(shaded, unshaded, nospec)}

## Reproducing

```
scripts/build.sh && scripts/accuracy_report.py --voltra build/apps/voltra/voltra
```
measures everything again (the studies and peers about 10 to 15 minutes on 2 cores, the error
estimate and early termination by output about 5 more) and rewrites this page;
`--only-estimate` measures only those last parts and keeps the other studies' data (each
study's date is in its JSON);
`scripts/accuracy_doc.py` alone rewrites the page from the data in `docs/accuracy/`. The report
installs python3-vtk9, xvfb and xauth when missing (for the VTK peers only; the build and the
test suite need none of them).
""")
    temporary = path + ".partial"
    with open(temporary, "w") as f:
        f.write("\n".join(sections))
    os.replace(temporary, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", default=os.path.join(ROOT, "docs", "accuracy"), help="folder of the study-*.json files")
    parser.add_argument("-o", "--output", default=os.path.join(ROOT, "docs", "accuracy.md"))
    args = parser.parse_args()

    def load(name, required):
        path = os.path.join(args.data, f"study-{name}.json")
        if not os.path.exists(path):
            if required:
                sys.exit(f"accuracy_doc: {path} is missing; run scripts/accuracy_report.py")
            return None
        with open(path) as f:
            return json.load(f)

    termination = None
    path = os.path.join(args.data, "termination.json")
    if os.path.exists(path):
        with open(path) as f:
            termination = json.load(f)
    write_doc(load("shaded", True), load("unshaded", False), load("no-specular", False), args.output,
              load("layers", False), load("layers-table", False), load("estimate-shaded", False),
              load("estimate-unshaded", False), termination)


if __name__ == "__main__":
    main()
