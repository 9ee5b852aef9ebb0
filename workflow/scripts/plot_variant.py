"""Figures of one variant: the four contour maps (2 x 2) and the characteristic chart.

Snakemake script (input: map, lines; output: maps, chart; params: label) or CLI:
    python workflow/scripts/plot_variant.py RESULTS VARIANT_ID LABEL
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # snakemake adds the real script dir

import figures  # noqa: E402
import report_data as rd  # noqa: E402
import report_plan as rp  # noqa: E402


def plot(results: Path, vid: str, label: str, out_maps: Path, out_chart: Path) -> None:
    df = rd.load_map(results, vid)
    lines = rd.load_lines(results, vid)
    figures.save(figures.maps_figure(df, label), out_maps)
    figures.save(figures.chart_figure(df, lines, label), out_chart)


def main(results: Path, vid: str, label: str) -> None:
    figs = rp.variant_figures(vid)
    plot(results, vid, label, results / "figures" / figs["maps"],
         results / "figures" / figs["chart"])


if "snakemake" in globals():
    sm = snakemake  # noqa: F821
    plot(Path(sm.input.map).parent.parent, sm.wildcards.variant, sm.params.label,
         Path(sm.output.maps), Path(sm.output.chart))
    Path(sm.log[0]).parent.mkdir(parents=True, exist_ok=True)
    Path(sm.log[0]).write_text(f"{sm.output.maps}, {sm.output.chart}\n")
elif __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2], sys.argv[3])
