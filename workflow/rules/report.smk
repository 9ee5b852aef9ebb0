# The report: figures (also marked for `snakemake --report`) and reports/report.html.
#
# Which variants get their own figures, and which study figures exist, is decided from the
# manifest alone (workflow/scripts/report_plan.py), so a new vehicle file adds its figures and
# its report sections without any change here or in the templates.

import os
import sys as _sys

_SCRIPTS = str(ROOT / "workflow" / "scripts")
if _SCRIPTS not in _sys.path:
    _sys.path.insert(0, _SCRIPTS)
import report_config as _rc  # noqa: E402
import report_plan as _rp  # noqa: E402

REPORT_CONFIG = os.path.relpath(CONFIG_FILE) if os.path.isabs(CONFIG_FILE) else CONFIG_FILE
REPORT_BANK = float((config.get("camber") or {}).get("bank_deg", 10.0))
FIGURE_VARIANTS = [v["id"] for v in _rp.figure_variants(MANIFEST, REPORT_BANK)]
STUDY_FIGURES = _rp.study_figures(MANIFEST, REPORT_BANK)
FIGURE_CODE = [
    "matplotlibrc",
    "workflow/scripts/figures.py",
    "workflow/scripts/report_data.py",
    "workflow/scripts/report_plan.py",
]
# Everything the report's code digest covers is an input, so the digest is never stale.
REPORT_CODE = sorted(str(p.relative_to(ROOT)) for p in _rc.code_files(ROOT))
VARIANT_FIGURE_FILES = [
    f"results/figures/{f}" for v in FIGURE_VARIANTS for f in _rp.variant_figures(v).values()
]
STUDY_FIGURE_FILES = [f"results/figures/{f['file']}" for f in STUDY_FIGURES]
# The diagnostic table of the thesis's own program (workflow/rules/diagnostics.smk), if enabled.
REPORT_EXTRA_TABLES = ["results/tables/limits.csv"] + (
    ["results/tables/reproduction.csv", "results/tables/reproduction.meta.json"]
    if REPRODUCTION_ACTIVE
    else []
)


rule plot_variant:
    input:
        map="results/maps/{variant}.csv",
        lines="results/lines/{variant}.json",
        code=FIGURE_CODE,
    output:
        maps=report(
            "results/figures/{variant}_maps.png",
            caption="../../reports/captions/variant_maps.rst",
            category="Contour maps",
            labels={"variant": "{variant}", "figure": "contour maps"},
        ),
        chart=report(
            "results/figures/{variant}_chart.png",
            caption="../../reports/captions/variant_chart.rst",
            category="Characteristic charts",
            labels={"variant": "{variant}", "figure": "characteristic chart"},
        ),
    params:
        label=lambda w: VARIANTS[w.variant]["label"],
    conda:
        ENV
    log:
        "results/logs/plot_variant/{variant}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/plot_variant.py"


if STUDY_FIGURES:

    rule plot_studies:
        input:
            manifest="results/manifest.json",
            tables=list(STUDY_TABLES.values()),
            validation="results/tables/validation.csv",
            maps=variant_outputs(VARIANTS, ["map", "lines"]),
            code=FIGURE_CODE,
        output:
            [
                report(
                    f,
                    caption="../../reports/captions/studies.rst",
                    category="Studies",
                    labels={"figure": Path(f).stem},
                )
                for f in STUDY_FIGURE_FILES
            ],
        params:
            outdir=lambda w, output: os.path.dirname(output[0]),
            bank_deg=REPORT_BANK,
        conda:
            ENV
        log:
            "results/logs/plot_studies.log",
        threads: 1
        resources:
            mem_mb=2000,
            runtime=20,
        script:
            "../scripts/plot_studies.py"


rule report:
    input:
        manifest="results/manifest.json",
        validation="results/tables/validation.csv",
        tables=list(STUDY_TABLES.values()) + REPORT_EXTRA_TABLES,
        regions=variant_outputs(VARIANTS, ["regions"]),
        figures=VARIANT_FIGURE_FILES + STUDY_FIGURE_FILES,
        config=REPORT_CONFIG,
        vehicles=list(VEHICLE_FILES.values()),
        code=REPORT_CODE,
        measurements=MEASUREMENT_REPORT_INPUTS,
    output:
        report("reports/report.html", caption="../../reports/captions/report.rst",
               category="Report"),
    params:
        command="snakemake --cores 2"
        + ("" if REPORT_CONFIG == "config/config.yaml" else f" --configfile {REPORT_CONFIG}"),
    conda:
        ENV
    log:
        "results/logs/report.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/render_report.py"
