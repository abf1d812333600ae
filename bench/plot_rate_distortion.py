#!/usr/bin/python3
"""The rate-distortion plot of bench/rate_distortion.sh's TSV.

Left: every output as a dot (bytes against its symmetric Hausdorff distance,
both log scales; a cross where the genus was lost), and per codec the median
over meshes of the smallest file within each distance that keeps the genus.
Right: the share of meshes on which each codec reaches that distance with the
genus kept. Needs Debian's python3-matplotlib (scripts/install-deps.sh).

    bench/plot_rate_distortion.py RATE_DISTORTION.tsv OUT.svg
"""
import csv
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "ergc"  # the same TSV gives the same SVG
import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)

COLOURS = {"ergc": "#d62728", "draco": "#1f77b4", "gltfpack": "#2ca02c"}


def load(path):
    rows = []
    for r in csv.DictReader(open(path), delimiter="\t"):
        if r["hausdorff_rel"] == "NA":
            continue
        rows.append({"mesh": r["mesh"], "codec": r["codec"], "bytes": int(r["bytes"]),
                     "h": 100 * float(r["hausdorff_rel"]), "kept": r["genus_kept"] == "yes"})
    return rows


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_rate_distortion.py RATE_DISTORTION.tsv OUT.svg")
    rows = load(sys.argv[1])
    codecs = [c for c in COLOURS if any(r["codec"] == c for r in rows)]
    meshes = sorted({r["mesh"] for r in rows})
    # Distances from 0.1 % to 20 % of the diagonal, evenly on a log scale.
    grid = [0.1 * 200 ** (i / 60) for i in range(61)]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.6),
                                      gridspec_kw={"width_ratios": [1.6, 1]})
    for c in codecs:
        mine = [r for r in rows if r["codec"] == c]
        colour = COLOURS[c]
        kept = [r for r in mine if r["kept"]]
        lost = [r for r in mine if not r["kept"]]
        left.scatter([r["h"] for r in kept], [r["bytes"] for r in kept], s=7, alpha=0.3,
                     color=colour, linewidths=0, rasterized=True)
        left.scatter([r["h"] for r in lost], [r["bytes"] for r in lost], s=10, alpha=0.35,
                     color=colour, marker="x", linewidths=0.6, rasterized=True)
        medians, shares = [], []
        for t in grid:
            best = []
            for m in meshes:
                sizes = [r["bytes"] for r in kept if r["mesh"] == m and r["h"] <= t]
                if sizes:
                    best.append(min(sizes))
            shares.append(100 * len(best) / len(meshes))
            # A median over fewer than half the meshes would speak for a few.
            medians.append(statistics.median(best) if len(best) * 2 >= len(meshes) else None)
        xs = [t for t, m in zip(grid, medians) if m is not None]
        ys = [m for m in medians if m is not None]
        left.plot(xs, ys, color=colour, linewidth=2.2, label=f"{c}: median smallest file")
        right.plot(grid, shares, color=colour, linewidth=2.2, label=c)
    for t in (1, 2, 5):
        for axis in (left, right):
            axis.axvline(t, color="0.8", linewidth=0.8, zorder=0)
    left.set_xscale("log")
    left.set_yscale("log")
    left.set_xlim(0.1, 20)
    left.set_xlabel("symmetric Hausdorff distance (% of the bounding-box diagonal)")
    left.set_ylabel("file bytes")
    left.set_title("Bytes per distance (dots: every output; x: genus lost)", fontsize=10)
    left.legend(fontsize=8, loc="upper right")
    right.set_xscale("log")
    right.set_xlim(0.1, 20)
    right.set_ylim(0, 102)
    right.set_xlabel("distance target (% of the diagonal)")
    right.set_ylabel("meshes reached with the genus kept (%)")
    right.set_title(f"Reach over {len(meshes)} closed corpus meshes", fontsize=10)
    right.legend(fontsize=8, loc="lower right")
    for axis in (left, right):
        axis.xaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}%"))
        axis.grid(True, which="major", color="0.92")
    fig.tight_layout()
    # No date in an SVG, so that the same TSV gives the same file.
    fig.savefig(sys.argv[2], dpi=110,
                metadata={"Date": None} if sys.argv[2].endswith(".svg") else None)


if __name__ == "__main__":
    main()
