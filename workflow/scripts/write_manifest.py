"""results/manifest.json: every variant (docs/CONTRACT.md), in config order."""

import maplib as lib

from solver.io import write_json


def main(inputs, outputs, params):
    """params.manifest: the plan's variant records."""
    write_json(outputs[0], params.manifest, indent=1)
    return f"{len(params.manifest)} variants"


if __name__ == "__main__":
    sm = snakemake  # noqa: F821 (injected by Snakemake)
    lib.note(sm, main(sm.input, sm.output, sm.params))
