#!/usr/bin/env python3
"""The tables of the speed chapter (book/src/speed.md), written from the summary.json of `bench` runs.

Each table sits in the page between `<!-- table:NAME -->` and `<!-- /table -->`; this script
rewrites what is between them from the run's data, which is kept in book/bench-data/NAME.json
(a copy of the run's summary.json):

    scaling  cargo run --release --bin bench -- --n-max 1000000 --out out/bench-million
    soft     cargo run --release --bin bench -- --soft --out out/bench-soft
    sweep    cargo run --release --bin bench -- --sweep --out out/bench-sweep

Usage:
    python3 book/speed-tables.py                      # rewrite the page from book/bench-data
    python3 book/speed-tables.py scaling=out/bench-million/summary.json   # take a new run first
    python3 book/speed-tables.py --check              # fail if the page and the data disagree
"""
import json
import re
import shutil
import sys
from pathlib import Path

BOOK = Path(__file__).resolve().parent
PAGE = BOOK / "src" / "speed.md"
DATA = BOOK / "bench-data"
QUEUES = ["cbt4", "cbt", "heap", "calendar", "scan"]
POW = {10**k: f"10{'⁰¹²³⁴⁵⁶⁷'[k]}" for k in range(2, 8)}


def load(name):
    return json.load(open(DATA / f"{name}.json"))


def rate(x):
    """Million collisions per second, three significant digits."""
    if x is None:
        return ""
    m = x / 1e6
    if m < 0.1:
        return f"{m:.2g}"
    return f"{m:.3f}" if m < 1 else f"{m:.2f}"


def scaling(run):
    points = run["run"]["points"]
    at = {(p["queue"], p["n"], p["density"]): p for p in points}
    cells = sorted({(p["density"], p["n"]) for p in points if p["queue"] == "cbt4"})
    rows = ["| ρ_A | N | cbt4 (default) | cbt (notes) | heap | calendar | scan | crossings / collision | stale / collision | bytes / disk |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for d, n in cells:
        q = [rate(at[(name, n, d)]["collisions_per_second"]) if (name, n, d) in at else "" for name in QUEUES]
        p = at[("cbt4", n, d)]
        rows.append(f"| {d} | {POW[n]} | " + " | ".join(q)
                    + f" | {p['crossings_per_collision']:.2f} | {p['stale_per_collision']:.2f} | {p['bytes_per_particle']:.0f} |")
    o = [p for p in points if p["queue"] == "o(n2)"]
    growth = run["run"].get("cost_growth_over_log_n_growth_rho0.3")
    rows.append("")
    rows.append(f"*Million collisions per second, one run of {run['run']['wall_seconds']:.0f} s on one core"
                " (`run.machine` in `book/bench-data/scaling.json` names the processor).*")
    if o:
        slowest = min(p["collisions_per_second"] for p in o)
        fastest = max(p["collisions_per_second"] for p in o)
        engine = [at[("cbt4", 100, p["density"])]["collisions_per_second"] for p in o]
        rows.append(f"*The O(N²) program of Problem 1.4 at N = 10²: {rate(slowest)}–{rate(fastest)} M/s,"
                    f" {min(engine) / fastest:.0f}–{max(engine) / slowest:.0f} times slower than the engine."
                    f" Cost growth over log-N growth, 10³ to {POW[max(n for _, n in cells)]} at ρ_A = 0.3:"
                    f" {growth:.2f}.*")
    return rows


def soft(run):
    runs = run["run"]["runs"]
    rows = ["| ρ_A | engine: Z | engine: s per unit time | n = 12 | n = 24 | n = 48 | n = 96 | soft: s per unit time | cheapest soft run within 2 % |",
            "|---|---|---|---|---|---|---|---|---|"]
    for d in sorted({r["density"] for r in runs}):
        ref = next(r for r in runs if r["density"] == d and r["steepness"] == 0)
        soft_runs = [r for r in runs if r["density"] == d and r["steepness"] > 0]

        def bias(n):
            r = next(r for r in soft_runs if r["steepness"] == n and abs(r["dt"] - 0.002) < 1e-12)
            return f"{100 * (r['Z'] / ref['Z'] - 1):+.1f} %" if r["stable"] else "unstable"

        costs = [r["seconds_per_unit_time"] for r in soft_runs if abs(r["dt"] - 0.002) < 1e-12]
        good = [r for r in soft_runs if r["stable"] and abs(r["Z"] / ref["Z"] - 1) < 0.02]
        if good:
            c = min(good, key=lambda r: r["seconds_per_unit_time"])
            cheapest = (f"n = {c['steepness']:.0f}, dt = {c['dt']}: "
                        f"{c['seconds_per_unit_time'] / ref['seconds_per_unit_time']:.0f} × the engine's cost")
        else:
            cheapest = "none"
        rows.append(f"| {d} | {ref['Z']:.4f} ± {ref['Z_hard_stderr']:.4f} | {ref['seconds_per_unit_time']:.1e} | "
                    + " | ".join(bias(n) for n in (12, 24, 48, 96))
                    + f" | {min(costs):.1e}–{max(costs):.1e} | {cheapest} |")
    unstable = {}
    for r in runs:
        if not r["stable"]:
            unstable.setdefault((r["steepness"], r["dt"]), []).append(r["density"])
    blew = "; ".join(f"n = {n:.0f}, dt = {dt} at ρ_A = {', '.join(f'{d:g}' for d in sorted(ds))}"
                     for (n, dt), ds in sorted(unstable.items())) or "none"
    rows.append("")
    rows.append(f"*Soft columns: the bias of Z at dt = 0.002. One run of {run['run']['wall_seconds']:.0f} s;"
                f" N = {run['inputs']['n']}. Blew up (energy drift of order one): {blew}.*")
    return rows


def sweep(run):
    pts = run["run"]["points"]
    dens = sorted({p["density"] for p in pts})
    rows = ["| slots per disk | " + " | ".join(f"ρ_A = {d}: M/s, bytes, overflows / collision" for d in dens) + " |",
            "|---|" + "---|" * len(dens)]
    for s in sorted({p["value"] for p in pts if p["parameter"] == 0}):
        cells = []
        for d in dens:
            p = next(p for p in pts if p["parameter"] == 0 and p["value"] == s and p["density"] == d)
            cells.append(f"{rate(p['collisions_per_second'])}, {p['bytes_per_particle']:.0f}, {p['overflows_per_collision']:.1e}")
        rows.append(f"| {s:.0f} | " + " | ".join(cells) + " |")
    rows += ["", "| cell side asked | " + " | ".join(f"ρ_A = {d}: cells built, M/s" for d in dens) + " |",
             "|---|" + "---|" * len(dens)]
    sides = sorted({p["value"] for p in pts if p["parameter"] == 1})
    for side in sides + ["default"]:
        cells = []
        for d in dens:
            p = next(p for p in pts if p["density"] == d and (
                p["parameter"] == 2 if side == "default" else p["parameter"] == 1 and p["value"] == side))
            cells.append(f"{p['cell_x']:.2f}σ × {p['cell_y']:.2f}σ, {rate(p['collisions_per_second'])}")
        label = "the default" if side == "default" else f"{side:g}σ"
        rows.append(f"| {label} | " + " | ".join(cells) + " |")
    rows.append("")
    rows.append(f"*N = {run['inputs']['n']}, {run['inputs']['collisions'] / 1e6:g}·10⁶ collisions per point, one run of "
                f"{run['run']['wall_seconds']:.0f} s.*")
    return rows


TABLES = {"scaling": scaling, "soft": soft, "sweep": sweep}


def render(page):
    def fill(m):
        name = m.group(1)
        return f"<!-- table:{name} -->\n" + "\n".join(TABLES[name](load(name))) + "\n<!-- /table -->"
    return re.sub(r"<!-- table:(\w+) -->.*?<!-- /table -->", fill, page, flags=re.S)


def main(args):
    for a in args:
        if "=" in a:
            name, path = a.split("=", 1)
            if name not in TABLES:
                sys.exit(f"unknown table {name}: one of {', '.join(TABLES)}")
            DATA.mkdir(exist_ok=True)
            shutil.copy(path, DATA / f"{name}.json")
    page = PAGE.read_text()
    new = render(page)
    if "--check" in args:
        if new != page:
            sys.exit(f"{PAGE}: its tables differ from book/bench-data; run python3 book/speed-tables.py")
        print("speed tables agree with book/bench-data")
        return
    PAGE.write_text(new)
    print(f"wrote the tables of {PAGE}")


if __name__ == "__main__":
    main(sys.argv[1:])
