#!/usr/bin/env python3
"""docs/archive.md: what each point's archive keeps, what it costs, and what it changes.

  python3 workflow/scripts/archive_fidelity.py [--runs runs] [--results results]
                                               [--build build]
                                               [--variants 12:-19 12:none 10:-19 ...]
                                               [--out docs/archive.md]

For every point whose raw series are still in RUNS (RUNS/<setup>/<point>/run.{top,energy}.txt,
or .h5: series files standing in for them, such as an earlier archive)
and whose archive is in RESULTS, analyses the raw series with `sandpile-analyze all` (and the
avalanches at the workflow's extra thresholds, as the workflow does), then archives them with
each variant of --variants (B:N, B mantissa bits of K_l and K_r and the floor step 2^N, or
B:none for no floor; the first is what results/ keeps; K: K(t) alone, a switching archive) and analyses that archive the same way,
and compares every number: the largest relative change, which number it is, and how many change
by more than 1e-6. The page also gives the sizes (raw text, the committed archive, the archive
of each variant) and the budget of all of results/. Takes about 10 s a point and variant.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import naming  # noqa: E402  (the names of setups and points)
import series as series_files  # noqa: E402  (series files read as text)
THRESHOLDS = ("0.02", "0.1")


def numbers(doc, path=""):
    """Every number of a JSON document by its path, input paths and build commits left out."""
    if path.endswith("/inputs") or path.endswith("_commit"):
        return
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from numbers(v, f"{path}/{k}")
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from numbers(v, f"{path}[{i}]")
    elif isinstance(doc, (int, float)) and not isinstance(doc, bool):
        yield path, float(doc)


def analyse(analyze, top, energy, segments, out, avalanches=True):
    """summary.json and the avalanche files of one run, as one dict of numbers."""
    subprocess.run([analyze, "all", "--top", top, "--energy", energy, "--segments", str(segments),
                    "--no-plots", "--out", out], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        found = dict(numbers(json.load(f)))
    for e in THRESHOLDS if avalanches else ():
        d = os.path.join(out, f"avalanches_E{e}")
        subprocess.run([analyze, "avalanches", energy, "--avalanche-threshold", e, "--out", d],
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(d, "avalanches.json")) as f:
            found.update(dict(numbers(json.load(f), f"/avalanches_E{e}")))
    return found


def compare(raw, kept, only_kept=False):
    """(largest relative change, its path, count above 1e-6); a number missing is a change,
    unless only_kept (a switching archive: the numbers it can give)."""
    worst, where, above = 0.0, "", 0
    for path, x in raw.items():
        y = kept.get(path)
        if y is None and only_kept:
            continue
        if y is None:
            return float("inf"), path + " (missing)", len(raw)
        rel = 0.0 if x == y else abs(y - x) / max(abs(x), abs(y))
        above += rel > 1e-6
        if rel > worst:
            worst, where = rel, path
    return worst, where, above


def carried_until(series):
    """The time up to which a text series' rows hold a carried copy's archive precision (its
    parameter series_archive_precision_until), or None."""
    if not series.endswith(".txt"):
        return None
    until = series_files.text_parameters(series).get("series_archive_precision_until")
    return float(until) if until is not None else None


def rows_of(series):
    """The rows of a series file, text or HDF5."""
    if series.endswith(".h5"):
        import h5py
        with h5py.File(series, "r") as f:
            return len(f["time"])
    with open(series) as f:
        return sum(1 for line in f if not line.startswith("#"))


def size_mb(*paths):
    return sum(os.path.getsize(p) for p in paths) / 1e6


def du_mb(path):
    total = 0
    for root, _, files in os.walk(path):
        total += sum(os.path.getsize(os.path.join(root, f)) for f in files)
    return total / 1e6


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", default="runs")
    ap.add_argument("--results", default="results")
    ap.add_argument("--build", default="build")
    ap.add_argument("--variants", nargs="+", default=["12:-19", "12:none", "12:-18", "12:-17",
                                                      "10:-19", "K"])
    ap.add_argument("--out", default="docs/archive.md")
    a = ap.parse_args()
    analyze = os.path.join(a.build, "bin", "sandpile-analyze")
    rows = []
    work = tempfile.TemporaryDirectory()
    # results/ as it would be from the raw series, and from archives at each B: each compared
    # point's summary and avalanche files replaced by that analysis
    trees = {}
    for name in ["raw"] + [v for v in a.variants if v != "K"]:
        trees[name] = os.path.join(work.name, str(name), "results")
        shutil.copytree(a.results, trees[name], ignore=shutil.ignore_patterns("archive"))
    for setup in sorted(os.listdir(a.results)):
        sdir = os.path.join(a.results, setup)
        if not os.path.isdir(sdir):
            continue
        for point in sorted(os.listdir(sdir)):
            arch = os.path.join(sdir, point, "archive")
            raw = os.path.join(a.runs, setup, point)
            # the raw series as the engine wrote them (text), or any series files standing in
            # for them (HDF5: e.g. an earlier archive, to measure what archiving it again does)
            top, energy = (next((f for f in (os.path.join(raw, f"run.{k}.{ext}")
                                              for ext in ("txt", "h5")) if os.path.isfile(f)), "")
                           for k in ("top", "energy"))
            if not (os.path.isdir(arch) and top and energy):
                continue
            segments = naming.parse_point(point, naming.SEGMENT_LENGTH)["M"]
            with tempfile.TemporaryDirectory() as tmp:
                full = analyse(analyze, top, energy, segments, os.path.join(tmp, "raw"))
                keep(os.path.join(tmp, "raw"), os.path.join(trees["raw"], setup, point))
                row = {"point": f"{setup}/{point}",
                       "rows": rows_of(energy),
                       "carried_until": carried_until(energy),
                       "raw_mb": size_mb(top, energy),
                       "kept_mb": size_mb(*(os.path.join(arch, f"run.{k}.h5")
                                            for k in ("top", "energy"))),
                       "bits": {}}
                for b in a.variants:
                    switching = b == "K"
                    bits, floor = ("12", "-19") if switching else b.split(":")
                    name = "K" if switching else f"b{bits}_{floor}"
                    prefix = os.path.join(tmp, name, "run")
                    subprocess.run([analyze, "archive", "--top", top, "--energy", energy,
                                    "--out", prefix, "--energy-bits", bits,
                                    f"--energy-floor={floor}"]
                                   + (["--energy-columns", "K"] if switching else []),
                                   check=True, stdout=subprocess.DEVNULL)
                    out = os.path.join(tmp, name, "analysis")
                    kept = analyse(analyze, prefix + ".top.h5", prefix + ".energy.h5", segments,
                                   out, avalanches=not switching)
                    if not switching:
                        keep(out, os.path.join(trees[b], setup, point))
                    row["bits"][b] = (size_mb(prefix + ".top.h5", prefix + ".energy.h5"),
                                      *compare(full, kept, only_kept=switching),
                                      len(kept) if switching else len(full))
                rows.append(row)
            print(f"archive_fidelity: {setup}/{point} done", file=sys.stderr)
    pages = {name: beyond_page(tree, os.path.join(work.name, str(name), "page"))
             for name, tree in trees.items()}
    moved = {}
    for b in [v for v in a.variants if v != "K"]:
        moved[b] = [(x, y) for x, y in zip(pages["raw"], pages[b]) if x != y]
        if len(pages["raw"]) != len(pages[b]):
            moved[b].append((f"({len(pages['raw'])} lines)", f"({len(pages[b])} lines)"))
    write_page(a, rows, moved)


def keep(analysis, point_dir):
    """Put an analysis's summary and avalanche files where a results/ point keeps them."""
    shutil.copy(os.path.join(analysis, "summary.json"), point_dir)
    for e in THRESHOLDS:
        shutil.copy(os.path.join(analysis, f"avalanches_E{e}", "avalanches.json"),
                    os.path.join(point_dir, f"avalanches_E{e}.json"))


def beyond_page(results, out_dir):
    """The lines of docs/beyond.md as beyond.py makes it from `results`."""
    out = os.path.join(out_dir, "beyond.md")
    os.makedirs(out_dir)
    subprocess.run([sys.executable, os.path.join(REPO, "workflow", "scripts", "beyond.py"),
                    "--config", os.path.join(REPO, "workflow", "beyond.yaml"),
                    "--results", results, "--out", out], check=True, stderr=subprocess.DEVNULL,
                   stdout=subprocess.DEVNULL)
    with open(out) as f:
        return f.read().splitlines()


def energies_kept(config_path):
    """point id -> whether its archive keeps K_l and K_r, by the groups of a workflow config
    (naming.expand_groups, as the Snakefile reads them: a point keeps them if any group does)."""
    import yaml
    with open(config_path) as f:
        config = yaml.safe_load(f)
    segment = naming.segment_length(config)
    return {naming.point_id(p, segment): p["energies"]
            for p in naming.expand_groups(config["groups"], segment)}


def points_without_archive(results):
    """(point, energy rows) of every point of results/ without an archive, from its summary."""
    out = []
    for setup in sorted(os.listdir(results)):
        sdir = os.path.join(results, setup)
        if not os.path.isdir(sdir):
            continue
        for point in sorted(os.listdir(sdir)):
            summary = os.path.join(sdir, point, "summary.json")
            if os.path.isfile(summary) and not os.path.isdir(os.path.join(sdir, point, "archive")):
                with open(summary) as f:
                    k = json.load(f).get("spectrum", {}).get("K", {})
                out.append((f"{setup}/{point}", int(k.get("samples_used", 0))))
    return out


def write_page(a, rows, moved):
    L = ["# Archives: what results/ keeps of every point",
         "",
         "Generated by `python3 workflow/scripts/archive_fidelity.py` (needs the points' raw "
         "series in runs/); the rules are `sandpile-analyze archive --help` and "
         "libsandpile/include/sandpile/series_archive.hpp.",
         "",
         "Every point of results/ keeps `archive/run.top.h5` and `archive/run.energy.h5`: the "
         "run's two series in the HDF5 series format every command reads (h5py reads them too: "
         "one dataset per column, the parameters as root attributes), chunked with HDF5's "
         "shuffle and deflate filters. The workflow analyses the point from its archive, so "
         "every committed number is recomputed from committed data by "
         "`sandpile-analyze all results/<setup>/<point>/archive/run --segments M`, and "
         "`ctest -R Results.` does so for every archived point, comparing each number with "
         "the committed summary.json and avalanches_E*.json (to 1e-12). "
         "`python3 workflow/scripts/beyond.py --config workflow/beyond.yaml --from-archives` "
         "(and report.py likewise) analyses every archived point again, with the workflow's own "
         "step (workflow/scripts/analyze_point.py), and builds the page and its figures from "
         "those results alone; `ctest -R BeyondPageRebuildsFromArchives` checks that the "
         "committed docs/beyond.md is what comes out.",
         "",
         "## The reductions",
         "",
         "| column | kept as | error |",
         "|---|---|---|",
         "| time | float64 | exact |",
         "| n_pile, top_id, n_removed | int32 | exact (each value checked to be an integer) |",
         "| x_top, y_top | float32 | relative <= 2^-24 = 6e-8 |",
         "| K_l, K_r | float32, to the nearest multiple of the step max(2^(E-B), F) of a value "
         "in 2^E..2^(E+1), B = 12 mantissa bits and the floor step F = 2^-19 = 1.9e-6 | "
         "relative <= 2^-13 = 1.2e-4 above 2^12 F = 0.0078 (below the lowest avalanche "
         "threshold, 0.01, where E = 0.02 ends one); absolute <= F/2 = 9.5e-7 below. In a row "
         "where the "
         "rounding would make K_l and K_r equal, the larger is raised one step (error <= 5/2 "
         "of its step), so K(t) = sign(K_r - K_l) and everything computed from it (waiting "
         "times, D, alpha_K, P(K = -1 \\| x_top)) is exact |",
         "",
         "Why a floor: an energy series spans 11 decades (1e-11 to 4 at T = 160), and a "
         "relative rounding spends as many bits on 1e-10 as on an avalanche, though nothing "
         "the analysis computes sees the difference. F = 2^-19 is the kinetic energy of a "
         "disc of mass 0.6 moving at 0.0025 (1/2500 of sqrt(2 g H)); spectra are sums "
         "of the series' values, dominated by the avalanches, and every threshold of the "
         "avalanche rule lies where the relative bound holds. The table below shows what "
         "each choice changes. The same comparison with the 9 archives of the time before the "
         "floor standing in for raw series (`--runs` a directory of links to them, 24 Dec "
         "2026) moved one printed line of docs/beyond.md at F = 2^-18 and at 2^-17 (w = 160, "
         "T = 20: 2269 avalanches against 2268) and none at 2^-19, which is why results/ keeps "
         "2^-19.",
         "",
         "## What they change",
         "",
         "Each point's raw series analysed as the workflow does (`all`, and `avalanches` at "
         "E = 0.02 and 0.1), against the same analysis of its archive with B mantissa bits of "
         "K_l and K_r and the floor step F (B = 12, F = 2^-19 is what results/ keeps; F = none: "
         "no floor, the rule results/ used before): the sizes of the two archive files, the "
         "largest relative change of any of the point's numbers, and how many change by more "
         "than 1e-6.",
         ""]
    bits = a.variants

    def label(v):
        if v == "K":
            return "K(t) alone"
        b, f = v.split(":")
        return f"B = {b}, F = " + ("none" if f == "none" else f"2^{f}")

    head = "| point | energy rows | raw text MB | " + " | ".join(
        f"{label(b)}: MB, largest change, > 1e-6" for b in bits) + " |"
    L += [head, "|" + "---|" * (3 + len(bits))]
    for r in rows:
        note = (f" (rows before t = {r['carried_until']:,.0f} at a carried copy's archive "
                "precision)" if r.get("carried_until") else "")
        cells = [f"`{r['point']}`{note}", f"{r['rows']:,}", f"{r['raw_mb']:.1f}"]
        for b in bits:
            mb, worst, where, above, n = r["bits"][b]
            cells.append(f"{mb:.2f}; {worst:.1e} (`{where}`); {above} of {n}")
        L.append("| " + " | ".join(cells) + " |")
    L += ["",
          "What the reports print: docs/beyond.md made from results/ with these points' "
          "summaries from their raw series, and made with them from their archives of each "
          "variant, "
          "compared line by line:",
          ""]
    for b in [v for v in bits if v != "K"]:
        m = moved[b]
        L.append(f"- {label(b)}: " + ("identical, not one printed digit moves." if not m else
                                   f"{len(m)} lines differ, e.g. raw `{m[0][0]}` against "
                                   f"`{m[0][1]}`."))
    if rows and "K" in bits:
        L += ["", "K(t) alone (`--energy-columns K`, a switching archive, what the workflow "
              "keeps of a group with `archive_energies: false`): its column shows the numbers "
              "it can give (switching, the spectra of x_top, K and filtered K, P(K = -1 | "
              "x_top)) and their largest change; it gives no K_l, K_r spectra and no avalanches, "
              "so docs/beyond.md cannot be made from it."]
    if rows:
        kept = bits[0]
        unfloored = [v for v in bits if v.endswith(":none")]
        text = (f"results/ keeps {label(kept)}: "
                + ("it moves no printed digit" if not moved[kept] else "it MOVES printed digits")
                + ", and its largest change of any number, printed or not, is "
                f"{max(r['bits'][kept][1] for r in rows):.1e} relative")
        if unfloored:
            ratio = (sum(r["bits"][kept][0] for r in rows)
                     / sum(r["bits"][unfloored[0]][0] for r in rows))
            text += f"; its archives take {ratio:.2f} of the size with {label(unfloored[0])}"
        L += ["", text + "."]
    L += ["",
          "## The budget",
          "",
          f"results/ holds {du_mb(a.results):.1f} MB in all, of which archives "
          f"{sum(du_mb(os.path.join(a.results, s, p, 'archive')) for s in os.listdir(a.results) if os.path.isdir(os.path.join(a.results, s)) for p in os.listdir(os.path.join(a.results, s)) if os.path.isdir(os.path.join(a.results, s, p, 'archive'))):.1f} MB. "
          "An archive costs "
          f"{min(r['kept_mb'] * 1e6 / r['rows'] for r in rows):.2f} to "
          f"{max(r['kept_mb'] * 1e6 / r['rows'] for r in rows):.2f} bytes per energy row "
          "(one row every 0.1 time units; the top series adds a row every time unit) as "
          "results/ keeps them." if rows else ""]
    missing = points_without_archive(a.results)
    if missing and rows:
        energies = energies_kept(os.path.join(REPO, "workflow", "paper.yaml"))
        full = max(r["kept_mb"] * 1e6 / r["rows"] for r in rows)
        switching = (max(r["bits"]["K"][0] * 1e6 / r["rows"] for r in rows)
                     if "K" in a.variants else full)
        need = sum(n * (full if energies.get(p, True) else switching) for p, n in missing) / 1e6
        L += ["",
              f"{len(missing)} points of results/ have no archive yet (their raw series were not "
              f"kept when they ran; an archive needs the run again): "
              f"{sum(n for _, n in missing):,} energy rows. Archived as workflow/paper.yaml "
              "says (K_l and K_r where a group keeps them, K(t) alone elsewhere), at the largest "
              f"rates above ({full:.2f} and {switching:.2f} bytes per energy row with the top "
              f"series), they need about {need:.0f} MB: results/ would then hold about "
              f"{du_mb(a.results) + need:.0f} MB. Those points:",
              ""]
        L += [f"- `{p}` ({n:,} rows; " + ("K_l, K_r" if energies.get(p, True) else "K(t) alone")
              + ")" for p, n in missing]
    text = "\n".join(L) + "\n"
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, a.out)
    print(f"archive_fidelity: {len(rows)} points -> {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
