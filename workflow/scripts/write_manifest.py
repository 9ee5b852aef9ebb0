"""results/manifest.json: every variant (CONTRACT.md), in config order."""

import maplib as lib

sm = snakemake  # noqa: F821 (injected by Snakemake)
lib.write_json(sm.output[0], sm.params.manifest, indent=1)
lib.note(sm, f"{len(sm.params.manifest)} variants")
