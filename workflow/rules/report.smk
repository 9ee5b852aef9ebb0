# PLACEHOLDER (pipeline side): the report helper replaces this file with the real report rules.
# The hook the pipeline relies on: a rule producing reports/report.html from results/.


rule report:
    input:
        manifest="results/manifest.json",
        tables=list(STUDY_TABLES.values()) + ["results/tables/validation.csv"],
        maps=variant_outputs(VARIANTS, ["map", "lines", "regions"]),
    output:
        "reports/report.html",
    conda:
        ENV
    log:
        "results/logs/report.log",
    shell:
        "printf '<!doctype html><title>cornering</title><p>report placeholder</p>\\n' "
        "> {output} 2> {log}"
